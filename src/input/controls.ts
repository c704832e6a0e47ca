import { GamepadReader } from './gamepad.ts';
import { createInputState, releaseAll, type InputState } from './input-state.ts';

/**
 * The one Controls on the page a gamepad drives: the last whose canvas had the focus (a pad
 * has no focus of its own, and two boats on a page must not both answer it).
 */
let padOwner: Controls | null = null;

/**
 * Keyboard, pointer and touch → InputState. Keys are read from KeyboardEvent.code (the key's
 * place, whatever the layout) and only while the canvas has focus, so typing elsewhere on a
 * host page never moves the boat. A gamepad (src/input/gamepad.ts) is read by `poll()`, before
 * each batch of fixed steps. Every listener is removed by dispose().
 */
export class Controls {
  readonly state: InputState = createInputState();
  private readonly canvas: HTMLCanvasElement;
  private readonly off: (() => void)[] = [];
  private dragId: number | null = null;
  private lastX = 0;
  private lastY = 0;
  private firstPerson: () => boolean;
  /** Called on the first touch, so the on-screen controls appear only on touch screens. */
  onTouch: (() => void) | null = null;
  private readonly pad: GamepadReader;

  constructor(canvas: HTMLCanvasElement, firstPerson: () => boolean) {
    this.canvas = canvas;
    this.firstPerson = firstPerson;
    this.pad = new GamepadReader(canvas.ownerDocument.defaultView);
    const on = <K extends keyof HTMLElementEventMap>(t: EventTarget, type: K, fn: (e: HTMLElementEventMap[K]) => void, opts?: AddEventListenerOptions) => {
      t.addEventListener(type, fn as EventListener, opts);
      this.off.push(() => t.removeEventListener(type, fn as EventListener, opts));
    };
    on(canvas, 'keydown', (e) => this.key(e, true));
    on(canvas, 'keyup', (e) => this.key(e, false));
    on(canvas, 'blur', () => releaseAll(this.state));
    on(canvas, 'focus', () => (padOwner = this));
    on(canvas, 'pointerdown', (e) => this.down(e));
    on(canvas, 'pointermove', (e) => this.move(e));
    on(canvas, 'pointerup', (e) => this.up(e));
    on(canvas, 'pointercancel', (e) => this.up(e));
    on(canvas, 'wheel', (e) => {
      e.preventDefault();
      this.state.wheel += e.deltaMode === 1 ? e.deltaY * 16 : e.deltaY;
    }, { passive: false });
    on(canvas, 'contextmenu', (e) => e.preventDefault());
  }

  /** Reads the gamepad into the state; true while one drives this boat. */
  poll(nowMs: number): boolean {
    // Until a canvas is focused, the first to ask (its owner may be gone: destroyed).
    if ((padOwner ??= this) !== this) return false;
    return this.pad.poll(this.state, nowMs);
  }

  private key(e: KeyboardEvent, down: boolean): void {
    const s = this.state;
    let handled = true;
    switch (e.code) {
      case 'KeyW': case 'ArrowUp': s.throttleUp = down; break;
      case 'KeyS': case 'ArrowDown': s.throttleDown = down; break;
      case 'KeyA': case 'ArrowLeft': s.left = down; break;
      case 'KeyD': case 'ArrowRight': s.right = down; break;
      case 'Space': if (down && !e.repeat) s.cutPresses++; break;
      case 'KeyC': if (down && !e.repeat) s.cameraPresses++; break;
      case 'KeyH': if (down && !e.repeat) s.helpPresses++; break;
      default: handled = false;
    }
    // Arrows and Space would scroll the host page.
    if (handled) e.preventDefault();
  }

  private down(e: PointerEvent): void {
    this.canvas.focus({ preventScroll: true });
    if (e.pointerType === 'touch') this.onTouch?.();
    if (e.pointerType === 'mouse' && this.firstPerson() && document.pointerLockElement !== this.canvas) {
      // First person: a click locks the pointer so the view turns freely; Esc releases it.
      const req = this.canvas.requestPointerLock?.() as unknown;
      if (req instanceof Promise) req.catch(() => undefined);
    }
    if (this.dragId !== null) return;
    this.dragId = e.pointerId;
    this.lastX = e.clientX;
    this.lastY = e.clientY;
    this.state.looking = true;
    this.canvas.setPointerCapture?.(e.pointerId);
  }

  private move(e: PointerEvent): void {
    if (document.pointerLockElement === this.canvas) {
      this.state.lookDX += e.movementX;
      this.state.lookDY += e.movementY;
      return;
    }
    if (e.pointerId !== this.dragId) return;
    this.state.lookDX += e.clientX - this.lastX;
    this.state.lookDY += e.clientY - this.lastY;
    this.lastX = e.clientX;
    this.lastY = e.clientY;
  }

  private up(e: PointerEvent): void {
    if (e.pointerId !== this.dragId) return;
    this.dragId = null;
    this.state.looking = false;
    if (this.canvas.hasPointerCapture?.(e.pointerId)) this.canvas.releasePointerCapture(e.pointerId);
  }

  dispose(): void {
    if (padOwner === this) padOwner = null;
    this.pad.dispose();
    for (const f of this.off) f();
    this.off.length = 0;
    if (document.pointerLockElement === this.canvas) document.exitPointerLock();
  }
}
