/** A set of listeners: `on()` returns the function that stops listening. */
export class Listeners<T> {
  private readonly set = new Set<(value: T) => void>();

  on(listener: (value: T) => void): () => void {
    this.set.add(listener);
    return () => this.set.delete(listener);
  }

  emit(value: T): void {
    for (const l of this.set) l(value);
  }

  clear(): void {
    this.set.clear();
  }
}

/** How long a notice about something past (the wake was reset) stays up. */
export const NOTICE_FADE_MS = 6000;

/**
 * Passing news for the user (the context was lost; the wake was reset). `show(null)` clears
 * it; with `clearAfterMs`, a notice about something past clears itself.
 */
export class Notices {
  private readonly listeners = new Listeners<string | null>();
  private timer: ReturnType<typeof setTimeout> | undefined;
  private shown = false;

  on(listener: (message: string | null) => void): () => void {
    return this.listeners.on(listener);
  }

  show(message: string | null, clearAfterMs?: number): void {
    clearTimeout(this.timer);
    this.timer = undefined;
    this.shown = message !== null;
    this.listeners.emit(message);
    if (message && clearAfterMs !== undefined) this.timer = setTimeout(() => this.show(null), clearAfterMs);
  }

  /** Clears a notice still up (its listeners may own the element showing it) and forgets them. */
  dispose(): void {
    if (this.shown) this.show(null);
    clearTimeout(this.timer);
    this.listeners.clear();
  }
}
