import type { GLContext } from '../gl/context.ts';
import { Framebuffer } from '../gl/framebuffer.ts';
import type { FullscreenTriangle } from '../gl/fullscreen.ts';
import { Program } from '../gl/program.ts';
import type { PassState } from '../gl/state.ts';
import { Texture2D } from '../gl/texture.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';
import type { SimParams } from './params.ts';
import type { StepFrame, StepTarget, WaveStepper } from './stepper.ts';
import { fftSize, shortWaveK, stockhamSpans } from './spectral-grid.ts';

/** A packed complex texture (M × M/2, two complex numbers a texel) and its framebuffer. */
class Work {
  readonly texture: Texture2D;
  readonly fb: Framebuffer;
  readonly pass: PassState;
  readonly forcingPass: PassState;
  constructor(ctx: GLContext, m: number, label: string, box: readonly [number, number, number, number]) {
    const { gl } = ctx;
    const f32 = ctx.caps.simFormat === 'rgba32f';
    this.texture = new Texture2D(ctx, {
      width: m,
      height: m / 2,
      internalFormat: f32 ? gl.RGBA32F : gl.RGBA16F,
      format: gl.RGBA,
      type: f32 ? gl.FLOAT : gl.HALF_FLOAT,
      filter: gl.NEAREST,
    });
    this.fb = new Framebuffer(ctx, label, [this.texture]);
    this.pass = { target: this.fb, depth: false };
    this.forcingPass = { target: this.fb, depth: false, scissor: box };
  }
  dispose(): void {
    this.fb.dispose();
    this.texture.dispose();
  }
}

/**
 * Deep water, ω² = g·k, integrated exactly per Fourier mode (docs/physics.md, "The dispersive
 * step"; the choice against iWave and eWave is in docs/architecture.md). Each step:
 *   1. real space in (shaders/spectral-pre.frag): scroll, absorbing band, the hull's forcing,
 *      (height, velocity) packed as one complex number per cell, two rows per texel;
 *   2. forward FFT: log2 M row stages, then log2(M/2) column stages over the even and the odd
 *      rows at once (shaders/fft.frag);
 *   3. every mode turns at its own ω for one step (shaders/spectral-rotate.frag), which also
 *      finishes the column transform and starts the inverse one;
 *   4. inverse FFT, the same stages with the opposite sign, and real space out with the spray
 *      (shaders/spectral-post.frag).
 * Everything outside the FFT (forcing, band, spray, the state's layout) is what the springs'
 * step has, so readWater/writeWater, the copies and the renderer do not know which one runs.
 */
export class SpectralStepper implements WaveStepper {
  readonly fftSize: number;
  private readonly ctx: GLContext;
  private readonly tri: FullscreenTriangle;
  private readonly a: Work;
  private readonly b: Work;
  private readonly pre: Program;
  private readonly preForcing: Program;
  private readonly fft: Program;
  private readonly rotate: Program;
  private readonly post: Program;
  private readonly postForcing: Program;
  private readonly rowSpans: number[];
  private readonly colSpans: number[];
  /** The forcing draw's scissor box in packed texels, reused. */
  private readonly box: [number, number, number, number] = [0, 0, 0, 0];

  constructor(ctx: GLContext, p: SimParams, tri: FullscreenTriangle, bounds: Readonly<Record<string, string>>) {
    this.ctx = ctx;
    this.tri = tri;
    const m = (this.fftSize = fftSize(p.size));
    this.a = new Work(ctx, m, 'spectral A', this.box);
    this.b = new Work(ctx, m, 'spectral B', this.box);
    const vert = SHADERS.fullscreenVert;
    this.pre = new Program(ctx, { vert, frag: SHADERS.spectralPreFrag, chunks: CHUNKS, defines: { FORCING: 0, ...bounds } });
    this.preForcing = new Program(ctx, { vert, frag: SHADERS.spectralPreFrag, chunks: CHUNKS, defines: { FORCING: 1, ...bounds } });
    this.fft = new Program(ctx, { vert, frag: SHADERS.fftFrag, chunks: CHUNKS });
    this.rotate = new Program(ctx, { vert, frag: SHADERS.spectralRotateFrag, chunks: CHUNKS });
    this.post = new Program(ctx, { vert, frag: SHADERS.spectralPostFrag, chunks: CHUNKS, defines: { FORCING: 0, ...bounds } });
    this.postForcing = new Program(ctx, { vert, frag: SHADERS.spectralPostFrag, chunks: CHUNKS, defines: { FORCING: 1, ...bounds } });
    this.rowSpans = stockhamSpans(m);
    this.colSpans = stockhamSpans(m / 2);
    for (const prog of [this.pre, this.preForcing]) {
      prog
        .use()
        .int('uSize', p.size)
        .float('uDt', p.dtS)
        .float('uCellSize', p.cellSizeM)
        .float('uSpongeCells', p.spongeCells)
        .float('uSpongeRate', p.spongeRatePerS);
    }
    this.rotate
      .use()
      .int('uM', m)
      .float('uDt', p.dtS)
      .float('uCellSize', p.cellSizeM)
      .float('uGravity', p.gravityMps2)
      .float('uDamping', p.dampingPerS)
      .vec2('uShortWaves', p.shortWaveDampingPerS, shortWaveK(p));
    for (const prog of [this.post, this.postForcing]) {
      prog
        .use()
        .float('uDt', p.dtS)
        .float('uCellSize', p.cellSizeM)
        .vec4('uSpray', p.sprayThresholdMps, p.sprayGrowthPerS, p.sprayDecayPerS, p.sprayDiffusion)
        .vec4('uWhite', p.foamSlope, p.foamGrowthPerS, p.trailGrowthPerS, p.bowSprayGrowth);
    }
  }

  step(read: StepTarget, write: StepTarget, f: StepFrame): void {
    const { gl } = this.ctx;
    const state = this.ctx.state;
    const tri = this.tri;
    const readTex = read.texture.handle;
    // 1. Real space in.
    state.apply(this.a.pass);
    this.pre.use().ivec2('uShift', f.shiftX, f.shiftZ).texture('uState', gl.TEXTURE_2D, readTex);
    tri.draw();
    if (f.box) {
      const [x0, z0, w, h] = f.box;
      this.box[0] = x0;
      this.box[1] = Math.floor(z0 / 2);
      this.box[2] = w;
      this.box[3] = Math.ceil((z0 + h) / 2) - this.box[1];
      this.preForcing
        .use()
        .ivec2('uShift', f.shiftX, f.shiftZ)
        .vec4('uPoseNow', f.now[0], f.now[1], f.now[2], f.now[3])
        .vec4('uPosePrev', f.prev[0], f.prev[1], f.prev[2], f.prev[3])
        .vec3('uHull', f.hull.halfLengthM, f.hull.halfBeamM, f.hull.draftM)
        .texture('uState', gl.TEXTURE_2D, readTex);
      state.apply(this.a.forcingPass);
      tri.draw();
    }
    // 2. Forward transform: rows, then the even and odd rows' columns.
    let src = this.a;
    let dst = this.b;
    const stage = (axis: number, half: number, ns: number, sign: number): void => {
      state.apply(dst.pass);
      this.fft.use().int('uAxis', axis).int('uHalf', half).int('uNs', ns).float('uSign', sign).texture('uIn', gl.TEXTURE_2D, src.texture.handle);
      tri.draw();
      const t = src;
      src = dst;
      dst = t;
    };
    const m = this.fftSize;
    for (const ns of this.rowSpans) stage(0, m / 2, ns, -1);
    for (const ns of this.colSpans) stage(1, m / 4, ns, -1);
    // 3. Every mode turns at its own frequency.
    state.apply(dst.pass);
    this.rotate.use().float('uVolume', f.volume).texture('uIn', gl.TEXTURE_2D, src.texture.handle);
    tri.draw();
    [src, dst] = [dst, src];
    // 4. Inverse transform, columns first, then real space out.
    for (const ns of this.colSpans) stage(1, m / 4, ns, 1);
    for (const ns of this.rowSpans) stage(0, m / 2, ns, 1);
    state.apply(write.pass);
    this.post
      .use()
      .ivec2('uShift', f.shiftX, f.shiftZ)
      .texture('uPacked', gl.TEXTURE_2D, src.texture.handle)
      .texture('uState', gl.TEXTURE_2D, readTex);
    tri.draw();
    if (f.box) {
      this.postForcing
        .use()
        .ivec2('uShift', f.shiftX, f.shiftZ)
        .vec4('uPoseNow', f.now[0], f.now[1], f.now[2], f.now[3])
        .vec4('uPosePrev', f.prev[0], f.prev[1], f.prev[2], f.prev[3])
        .vec3('uHull', f.hull.halfLengthM, f.hull.halfBeamM, f.hull.draftM)
        .texture('uPacked', gl.TEXTURE_2D, src.texture.handle)
        .texture('uState', gl.TEXTURE_2D, readTex);
      state.apply(write.forcingPass);
      tri.draw();
    }
  }

  /** Passes a step draws (for the stats and the docs' cost table). */
  get passes(): number {
    return 5 + 2 * (this.rowSpans.length + this.colSpans.length);
  }

  dispose(): void {
    this.a.dispose();
    this.b.dispose();
    for (const prog of [this.pre, this.preForcing, this.fft, this.rotate, this.post, this.postForcing]) prog.dispose();
  }
}
