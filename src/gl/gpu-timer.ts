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
  private readonly pending: { label: string; query: WebGLQuery }[] = [];
  private readonly free: WebGLQuery[] = [];
  private readonly averages = new Map<string, number>();
  private active = false;

  constructor(ctx: GLContext) {
    this.ctx = ctx;
    this.ext = ctx.caps.timerQuery;
  }

  get available(): boolean {
    return this.ext !== null;
  }

  begin(label: string): void {
    if (!this.ext || this.active) return;
    // Bounded: if results never come back (a stalled driver), stop issuing new queries.
    if (this.pending.length > 32) return;
    const { gl } = this.ctx;
    let q = this.free.pop();
    if (!q) {
      q = gl.createQuery();
      this.ctx.resources.add('query');
    }
    gl.beginQuery(this.ext.TIME_ELAPSED_EXT, q);
    this.pending.push({ label, query: q });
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
    const disjoint = gl.getParameter(this.ext.GPU_DISJOINT_EXT) as boolean;
    while (this.pending.length > 0) {
      const head = this.pending[0];
      if (this.active && head === this.pending[this.pending.length - 1]) break;
      if (!gl.getQueryParameter(head.query, gl.QUERY_RESULT_AVAILABLE)) break;
      const ns = gl.getQueryParameter(head.query, gl.QUERY_RESULT) as number;
      this.pending.shift();
      this.free.push(head.query);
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
    for (const p of this.pending) this.free.push(p.query);
    this.pending.length = 0;
    for (const q of this.free) {
      gl.deleteQuery(q);
      this.ctx.resources.remove('query');
    }
    this.free.length = 0;
  }
}
