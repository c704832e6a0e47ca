import type { GLContext } from '../gl/context.ts';
import { Framebuffer } from '../gl/framebuffer.ts';
import type { FullscreenTriangle } from '../gl/fullscreen.ts';
import { Program } from '../gl/program.ts';
import { AsyncReadback, readFloatPixels } from '../gl/readback.ts';
import type { PassState } from '../gl/state.ts';
import { Texture2D } from '../gl/texture.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';
import type { DrawnWakeView } from './surface.ts';

/** Points one probe draws at most (shaders/sim-probe.frag's uPoints). */
export const PROBE_MAX = 16;

/**
 * The water's height and vertical velocity at a few points, as the sea draws them (the state
 * sampled bilinearly and faded over the absorbing band): one row of PROBE_MAX texels drawn by
 * shaders/sim-probe.frag, then read back. `read()` waits for the GPU (`seaHeightAt`, where an
 * answer is wanted now); `start()`/`poll()` go through a pixel-pack buffer and a fence and never
 * read pixels synchronously (the wake under the hull, sampled after each batch of steps).
 */
export class WaterProbe {
  /** Height, velocity, 0, 0 per point, from the last read or poll. */
  readonly values = new Float32Array(PROBE_MAX * 4);
  private readonly ctx: GLContext;
  private readonly tri: FullscreenTriangle;
  private readonly texture: Texture2D;
  private readonly fb: Framebuffer;
  private readonly pass: PassState;
  private readonly program: Program;
  /** The same samples from the drawn wake (DRAWN 1). */
  private readonly drawnProgram: Program;
  private readonly readback: AsyncReadback;
  private readonly points = new Float32Array(PROBE_MAX * 2);
  private readonly scratch = new Float32Array(PROBE_MAX * 4);

  constructor(ctx: GLContext, tri: FullscreenTriangle, private readonly edgeCells: number) {
    this.ctx = ctx;
    this.tri = tri;
    const { gl } = ctx;
    const f32 = ctx.caps.simFormat === 'rgba32f';
    this.texture = new Texture2D(ctx, {
      width: PROBE_MAX,
      height: 1,
      internalFormat: f32 ? gl.RGBA32F : gl.RGBA16F,
      format: gl.RGBA,
      type: f32 ? gl.FLOAT : gl.HALF_FLOAT,
      filter: gl.NEAREST,
    });
    this.fb = new Framebuffer(ctx, 'water probe', [this.texture]);
    this.pass = { target: this.fb, depth: false };
    this.program = new Program(ctx, { vert: SHADERS.fullscreenVert, frag: SHADERS.simProbeFrag, chunks: CHUNKS, defines: { DRAWN: 0 } });
    this.drawnProgram = new Program(ctx, { vert: SHADERS.fullscreenVert, frag: SHADERS.simProbeFrag, chunks: CHUNKS, defines: { DRAWN: 1 } });
    this.drawnProgram.use().float('uEdgeCells', edgeCells);
    this.readback = new AsyncReadback(ctx, PROBE_MAX, 1);
  }

  /** Whether a `start()`ed read is still on its way. */
  get pending(): boolean {
    return this.readback.pending;
  }

  /** Sets the points (texel coordinates of `state`, at most PROBE_MAX) and draws their samples. */
  private draw(state: WebGLTexture | null, xs: ArrayLike<number>, zs: ArrayLike<number>, count: number, drawn: { view: DrawnWakeView; cells: number } | null = null, edgeCells = this.edgeCells): void {
    const { gl } = this.ctx;
    const n = Math.min(count, PROBE_MAX);
    for (let i = 0; i < PROBE_MAX; i++) {
      this.points[i * 2] = i < n ? xs[i]! : 0;
      this.points[i * 2 + 1] = i < n ? zs[i]! : 0;
    }
    this.ctx.state.apply(this.pass);
    if (!drawn) this.program.use().texture('uState', gl.TEXTURE_2D, state).vec2v('uPoints', this.points).float('uEdgeCells', edgeCells);
    else {
      this.drawnProgram
        .use()
        .texture('uState', gl.TEXTURE_2D, drawn.view.fine)
        .texture('uCoarse', gl.TEXTURE_2D, drawn.view.coarse)
        .float('uBlend', drawn.view.blend)
        .float('uCells', drawn.cells)
        .vec2v('uPoints', this.points);
    }
    this.tri.draw();
  }

  /**
   * Samples now and waits for the answer (into `values`); `edgeCells`: the band `state`'s domain
   * fades over, if not the one this probe was made for (the far field's).
   */
  read(state: WebGLTexture | null, xs: ArrayLike<number>, zs: ArrayLike<number>, count: number, edgeCells = this.edgeCells): Float32Array {
    this.draw(state, xs, zs, count, null, edgeCells);
    return readFloatPixels(this.ctx, this.fb, PROBE_MAX, 1, this.values);
  }

  /** Samples the drawn wake of a `cells`-wide domain, as the sea's vertices sample it, and waits. */
  readDrawn(view: DrawnWakeView, cells: number, xs: ArrayLike<number>, zs: ArrayLike<number>, count: number): Float32Array {
    return this.readNow(null, xs, zs, count, { view, cells });
  }

  private readNow(texture: WebGLTexture | null, xs: ArrayLike<number>, zs: ArrayLike<number>, count: number, drawn: { view: DrawnWakeView; cells: number } | null): Float32Array {
    this.draw(texture, xs, zs, count, drawn);
    return readFloatPixels(this.ctx, this.fb, PROBE_MAX, 1, this.values);
  }

  /** Samples without waiting; false (and nothing drawn) while the last one is on its way. */
  start(state: WebGLTexture | null, xs: ArrayLike<number>, zs: ArrayLike<number>, count: number): boolean {
    if (this.readback.pending) return false;
    this.draw(state, xs, zs, count);
    return this.readback.start(this.fb);
  }

  /**
   * Takes a started sample into `values` once the GPU has made it; whether it did. `wait`: take
   * it now whatever the fence says (the buffer read then waits for the copy).
   */
  poll(wait = false): boolean {
    return this.readback.poll(this.values, wait);
  }

  /**
   * Forgets a sample on its way (the water it sampled was replaced). Its 256 bytes are read and
   * dropped rather than left: a pixel-pack buffer written twice without a read between makes
   * the browser warn on the console.
   */
  cancel(): void {
    if (this.readback.pending) this.readback.poll(this.scratch, true);
  }

  dispose(): void {
    this.readback.dispose();
    this.program.dispose();
    this.drawnProgram.dispose();
    this.fb.dispose();
    this.texture.dispose();
  }
}
