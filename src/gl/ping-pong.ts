/**
 * Two render targets used alternately (docs/conventions.md, 9): a pass samples `read` and draws into
 * `write`, then `swap()` makes what was written the state the next pass reads.
 */
export class PingPong<T extends { dispose(): void }> {
  read: T;
  write: T;

  constructor(a: T, b: T) {
    this.read = a;
    this.write = b;
  }

  swap(): void {
    const t = this.read;
    this.read = this.write;
    this.write = t;
  }

  dispose(): void {
    this.read.dispose();
    this.write.dispose();
  }
}
