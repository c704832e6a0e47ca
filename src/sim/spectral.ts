import type { GLContext } from '../gl/context.ts';
import { Framebuffer } from '../gl/framebuffer.ts';
import type { FullscreenTriangle } from '../gl/fullscreen.ts';
import { Program } from '../gl/program.ts';
import type { PassState } from '../gl/state.ts';
import { TextureArray } from '../gl/texture-array.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';
import type { SimParams } from './params.ts';
import { hullUniforms, type StepFrame, type StepTarget, type WaveStepper } from './stepper.ts';
import { fftSize, shortWaveK } from './spectral-grid.ts';

/** A two-layer complex texture array and the framebuffer that writes both layers at once. */
class Work {
  readonly texture: TextureArray;
  readonly fb: Framebuffer;
  readonly pass: PassState;
  readonly forcingPass: PassState;
  constructor(ctx: GLContext, width: number, height: number, label: string, box: readonly [number, number, number, number]) {
    const { gl } = ctx;
    const f32 = ctx.caps.simFormat === 'rgba32f';
    this.texture = new TextureArray(ctx, {
      width,
      height,
      layers: 2,
      internalFormat: f32 ? gl.RGBA32F : gl.RGBA16F,
      format: gl.RGBA,
      type: f32 ? gl.FLOAT : gl.HALF_FLOAT,
    });
    this.fb = new Framebuffer(ctx, label);
    this.fb.attachLayers(this.texture);
    this.pass = { target: this.fb, depth: false };
    this.forcingPass = { target: this.fb, depth: false, scissor: box };
  }
  dispose(): void {
    this.fb.dispose();
    this.texture.dispose();
  }
}

/** shaders/fft.frag's STAGE_KIND. */
const enum Kind {
  ForwardRow = 0,
  ForwardColumn = 1,
  InverseColumn = 2,
  InverseRow = 3,
}

/**
 * Deep water, ω² = g·k, integrated exactly per Fourier mode (docs/physics.md, "The dispersive
 * step"; the choice against iWave and eWave is in docs/architecture.md). Each step:
 *   1. real space in (shaders/spectral-pre.frag): scroll, absorbing band, the hull's forcing,
 *      (height, velocity) packed as one complex number per cell, two rows per texel;
 *   2. forward FFT, constant geometry (shaders/fft.frag): log2 M row stages on the R textures,
 *      then log2(M/2) column stages over the even and the odd rows at once on the C textures;
 *   3. every mode turns at its own ω for one step (shaders/spectral-rotate.frag), which also
 *      finishes the column transform and starts the inverse one;
 *   4. the inverse FFT, the same stages undone in reverse order, and real space out with the
 *      spray (shaders/spectral-post.frag).
 * Every FFT stage reads two texels a fragment and writes two (one into each layer), so each
 * texel is read once a stage. Everything outside the FFT (forcing, band, spray, the state's
 * layout) is what the springs' step has, so readWater/writeWater, the copies and the renderer
 * do not know which one runs.
 */
export class SpectralStepper implements WaveStepper {
  readonly fftSize: number;
  private readonly ctx: GLContext;
  private readonly tri: FullscreenTriangle;
  /** Rows: M/2 × M/2 (row pairs) × 2 layers. Columns: M × M/4 × 2. Two of each, ping-pong. */
  private readonly rows: [Work, Work];
  private readonly cols: [Work, Work];
  private readonly pre: Program;
  private readonly preForcing: Program;
  /** shaders/fft.frag's variants, at STAGE_KIND·2 + FIRST (no inverse-column FIRST). */
  private readonly stages: (Program | undefined)[] = [];
  private readonly rotate: Program;
  private readonly post: Program;
  private readonly postForcing: Program;
  private readonly bits: number;
  /** The forcing draw's scissor box in R texels, reused. */
  private readonly box: [number, number, number, number] = [0, 0, 0, 0];

  constructor(ctx: GLContext, p: SimParams, tri: FullscreenTriangle, bounds: Readonly<Record<string, string>>) {
    this.ctx = ctx;
    this.tri = tri;
    const m = (this.fftSize = fftSize(p.size));
    this.bits = Math.round(Math.log2(m));
    this.rows = [new Work(ctx, m / 2, m / 2, 'spectral rows A', this.box), new Work(ctx, m / 2, m / 2, 'spectral rows B', this.box)];
    this.cols = [new Work(ctx, m, m / 4, 'spectral columns A', this.box), new Work(ctx, m, m / 4, 'spectral columns B', this.box)];
    const vert = SHADERS.fullscreenVert;
    this.pre = new Program(ctx, { vert, frag: SHADERS.spectralPreFrag, chunks: CHUNKS, defines: { FORCING: 0, ...bounds } });
    this.preForcing = new Program(ctx, { vert, frag: SHADERS.spectralPreFrag, chunks: CHUNKS, defines: { FORCING: 1, ...bounds } });
    for (const kind of [Kind.ForwardRow, Kind.ForwardColumn, Kind.InverseColumn, Kind.InverseRow]) {
      for (const first of kind === Kind.InverseColumn ? [0] : [0, 1]) {
        const prog = new Program(ctx, { vert, frag: SHADERS.fftFrag, chunks: CHUNKS, defines: { STAGE_KIND: kind, FIRST: first } });
        prog.use().int('uM', m);
        this.stages[kind * 2 + first] = prog;
      }
    }
    this.rotate = new Program(ctx, { vert, frag: SHADERS.spectralRotateFrag, chunks: CHUNKS });
    const dt = p.dtS;
    this.post = new Program(ctx, { vert, frag: SHADERS.spectralPostFrag, chunks: CHUNKS, defines: { FORCING: 0, ...bounds } });
    this.postForcing = new Program(ctx, { vert, frag: SHADERS.spectralPostFrag, chunks: CHUNKS, defines: { FORCING: 1, ...bounds } });
    for (const prog of [this.pre, this.preForcing]) {
      prog
        .use()
        .int('uSize', p.size)
        .int('uM', m)
        .float('uDt', dt)
        .float('uCellSize', p.cellSizeM)
        .float('uSpongeCells', p.spongeCells)
        .float('uSpongeRate', p.spongeRatePerS);
    }
    this.rotate
      .use()
      .int('uM', m)
      .int('uBits', this.bits)
      .float('uDt', dt)
      .float('uCellSize', p.cellSizeM)
      .float('uGravity', p.gravityMps2)
      .float('uDamping', p.dampingPerS)
      .vec2('uShortWaves', p.shortWaveDampingPerS, shortWaveK(p));
    for (const prog of [this.post, this.postForcing]) {
      prog
        .use()
        .int('uM', m)
        .float('uDt', dt)
        .float('uCellSize', p.cellSizeM)
        .vec4('uSpray', p.sprayThresholdMps, p.sprayGrowthPerS, p.sprayDecayPerS, p.sprayDiffusion)
        .vec4('uWhite', p.foamSlope, p.foamGrowthPerS, p.trailGrowthPerS, p.bowSprayGrowth);
    }
  }

  step(read: StepTarget, write: StepTarget, f: StepFrame): void {
    const { gl } = this.ctx;
    const A2 = gl.TEXTURE_2D_ARRAY;
    const state = this.ctx.state;
    const tri = this.tri;
    const readTex = read.texture.handle;
    const m = this.fftSize;
    // 1. Real space in, into rows[0].
    state.apply(this.rows[0].pass);
    this.pre.use().ivec2('uShift', f.shiftX, f.shiftZ).texture('uState', gl.TEXTURE_2D, readTex);
    tri.draw();
    if (f.box) {
      // Row pairs z0/2 … z1/2; every column, as the hull straddles the two layers' halves.
      const [, z0, , h] = f.box;
      this.box[0] = 0;
      this.box[1] = Math.floor(z0 / 2);
      this.box[2] = m / 2;
      this.box[3] = Math.ceil((z0 + h) / 2) - this.box[1];
      hullUniforms(this.preForcing.use(), f).ivec2('uShift', f.shiftX, f.shiftZ).texture('uState', gl.TEXTURE_2D, readTex);
      state.apply(this.rows[0].forcingPass);
      tri.draw();
    }
    // 2. Forward: rows, then columns (the first reads the rows' last output).
    let rowIn = 0;
    let colIn = 0;
    for (let s = 0; s < this.bits; s++, rowIn ^= 1) this.stage(Kind.ForwardRow, s, s === 0, this.rows[rowIn], this.rows[rowIn ^ 1]);
    this.stage(Kind.ForwardColumn, 0, true, this.rows[rowIn], this.cols[0]);
    for (let s = 1; s < this.bits - 1; s++, colIn ^= 1) this.stage(Kind.ForwardColumn, s, false, this.cols[colIn], this.cols[colIn ^ 1]);
    // 3. Every mode turns at its own frequency.
    state.apply(this.cols[colIn ^ 1].pass);
    this.rotate.use().float('uVolume', f.volume).texture('uIn', A2, this.cols[colIn].texture.handle);
    tri.draw();
    colIn ^= 1;
    // 4. Inverse: columns, then rows (the first reads the columns' last output), real space out.
    for (let s = this.bits - 2; s >= 0; s--, colIn ^= 1) this.stage(Kind.InverseColumn, s, false, this.cols[colIn], this.cols[colIn ^ 1]);
    rowIn = 1;
    this.stage(Kind.InverseRow, this.bits - 1, true, this.cols[colIn], this.rows[rowIn]);
    for (let s = this.bits - 2; s >= 0; s--, rowIn ^= 1) this.stage(Kind.InverseRow, s, false, this.rows[rowIn], this.rows[rowIn ^ 1]);
    const out = this.rows[rowIn].texture.handle;
    state.apply(write.pass);
    this.post.use().ivec2('uShift', f.shiftX, f.shiftZ).texture('uPacked', A2, out).texture('uState', gl.TEXTURE_2D, readTex);
    tri.draw();
    if (f.box) {
      hullUniforms(this.postForcing.use(), f).ivec2('uShift', f.shiftX, f.shiftZ).texture('uPacked', A2, out).texture('uState', gl.TEXTURE_2D, readTex);
      state.apply(write.forcingPass);
      tri.draw();
    }
  }

  private stage(kind: Kind, s: number, first: boolean, from: Work, to: Work): void {
    this.ctx.state.apply(to.pass);
    this.stages[kind * 2 + (first ? 1 : 0)]!.use().int('uStage', s).texture('uIn', this.ctx.gl.TEXTURE_2D_ARRAY, from.texture.handle);
    this.tri.draw();
  }

  dispose(): void {
    for (const w of [...this.rows, ...this.cols]) w.dispose();
    for (const prog of [this.pre, this.preForcing, this.rotate, this.post, this.postForcing, ...this.stages]) prog?.dispose();
  }
}
