import type { GLContext, TimerQueryExt } from './context.ts';

/**
 * GPU time of labelled spans, from EXT_disjoint_timer_query_webgl2 where the browser has it.
 * Results arrive a few frames late; `ms(label)` is the latest finished measurement (an
 * exponential average, so a read-out is steady). WebGL2 allows one TIME_ELAPSED query at a
 * time, so spans must not nest.
 */
export class GpuTimer {
  private readonly ctx: GLContext;
  private readonly ext: TimerQueryExt | null;
  // Entries are recycled with their queries, so timing a pass allocates nothing per frame.
  private readonly pending: { label: string; query: WebGLQuery }[] = [];
  private readonly free: { label: string; query: WebGLQuery }[] = [];
  private readonly averages = new Map<string, number>();
  private active = false;

  /**
   * `enabled` false makes every call a no-op: under a software renderer the figures are not
   * usable and the queries cost the frame (docs/performance.md).
   */
  constructor(ctx: GLContext, enabled = true) {
    this.ctx = ctx;
    this.ext = enabled ? ctx.caps.timerQuery : null;
  }

  get available(): boolean {
    return this.ext !== null;
  }

  begin(label: string): void {
    if (!this.ext || this.active) return;
    // Bounded: if results never come back (a stalled driver), stop issuing new queries.
    if (this.pending.length > 32) return;
    const { gl } = this.ctx;
    let entry = this.free.pop();
    if (!entry) {
      entry = { label, query: gl.createQuery() };
      this.ctx.resources.add('query');
    }
    entry.label = label;
    gl.beginQuery(this.ext.TIME_ELAPSED_EXT, entry.query);
    this.pending.push(entry);
    this.active = true;
  }

  end(): void {
    if (!this.ext || !this.active) return;
    this.ctx.gl.endQuery(this.ext.TIME_ELAPSED_EXT);
    this.active = false;
  }

  /** Collects finished results; call once a frame. */
  poll(): void {
    if (!this.ext) return;
    const { gl } = this.ctx;
    // Asked only once a result is there: a getParameter waits for the GPU to catch up with
    // every command sent (a query's availability does not), so asking every frame would take
    // away the overlap of the page's next frame with the GPU's work on this one.
    let disjoint: boolean | null = null;
    while (this.pending.length > 0) {
      const head = this.pending[0];
      if (this.active && head === this.pending[this.pending.length - 1]) break;
      if (!gl.getQueryParameter(head.query, gl.QUERY_RESULT_AVAILABLE)) break;
      disjoint ??= gl.getParameter(this.ext.GPU_DISJOINT_EXT) as boolean;
      const ns = gl.getQueryParameter(head.query, gl.QUERY_RESULT) as number;
      this.pending.shift();
      this.free.push(head);
      if (disjoint) continue;
      const ms = ns / 1e6;
      const prev = this.averages.get(head.label);
      this.averages.set(head.label, prev === undefined ? ms : prev * 0.8 + ms * 0.2);
    }
  }

  /** Latest averaged GPU milliseconds of a label, or null when unmeasured. */
  ms(label: string): number | null {
    return this.averages.get(label) ?? null;
  }

  all(): Record<string, number> {
    return Object.fromEntries(this.averages);
  }

  dispose(): void {
    const { gl } = this.ctx;
    if (this.active && this.ext) gl.endQuery(this.ext.TIME_ELAPSED_EXT);
    this.active = false;
    for (const p of this.pending) this.free.push(p);
    this.pending.length = 0;
    for (const { query } of this.free) {
      gl.deleteQuery(query);
      this.ctx.resources.remove('query');
    }
    this.free.length = 0;
  }
}
