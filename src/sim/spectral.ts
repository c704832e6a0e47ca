import type { GLContext } from '../gl/context.ts';
import { Framebuffer } from '../gl/framebuffer.ts';
import type { FullscreenTriangle } from '../gl/fullscreen.ts';
import { Program } from '../gl/program.ts';
import type { PassState } from '../gl/state.ts';
import { TextureArray } from '../gl/texture-array.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';
import type { SimParams } from './params.ts';
import { hullUniforms, type StepFrame, type StepTarget, type WaveStepper } from './stepper.ts';
import { fftSize, rotationTable, splitStages } from './spectral-grid.ts';

/** A complex texture array of `layers` layers and the framebuffer that writes them all at once. */
class Work {
  readonly texture: TextureArray;
  readonly fb: Framebuffer;
  readonly pass: PassState;
  readonly forcingPass: PassState;
  constructor(ctx: GLContext, width: number, height: number, layers: number, label: string, box: readonly [number, number, number, number]) {
    const { gl } = ctx;
    const f32 = ctx.caps.simFormat === 'rgba32f';
    this.texture = new TextureArray(ctx, {
      width,
      height,
      layers,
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

/** One draw of shaders/fft.frag: its program, first radix-2 stage, input (null: the state) and output. */
interface FftPass {
  readonly program: Program;
  /** The first forward row pass only: the same pass with the hull's forcing, for the box's row pairs. */
  readonly forcing: Program | null;
  readonly stage: number;
  readonly from: Work | null;
  readonly to: Work;
}

/**
 * Deep water, ω² = g·k, integrated exactly per Fourier mode (docs/physics.md, "The dispersive
 * step"; the choice against iWave and eWave is in docs/architecture.md). Each step:
 *   1. forward FFT, constant geometry, radix-2 stages fused up to eight at a pass
 *      (shaders/fft.frag): log2 M stages along the rows, the first pass reading real space
 *      (shaders/spectral-in.glsl: scroll, absorbing band, the hull's forcing, (height, velocity)
 *      packed as one complex number per cell, two rows per texel), then log2(M/2) along the
 *      columns over the even and the odd rows at once;
 *   2. every mode turns at its own ω for one step (shaders/spectral-rotate.frag), which also
 *      finishes the column transform and starts the inverse one;
 *   3. the inverse FFT, the same stages undone in reverse order, and real space out with the
 *      spray (shaders/spectral-post.frag).
 * A pass of radix R reads R texels a fragment and writes R (one into each layer of its target),
 * so each texel is read and written once a pass: at 256², 3 + 3 passes each way instead of 8 + 7
 * single stages. Everything outside the FFT (forcing, band, spray, the state's layout) is what
 * the springs' step has, so readWater/writeWater, the copies and the renderer do not know which
 * one runs.
 */
export class SpectralStepper implements WaveStepper {
  readonly fftSize: number;
  private readonly ctx: GLContext;
  private readonly tri: FullscreenTriangle;
  private readonly works: Work[];
  private readonly programs: Program[];
  private readonly forward: FftPass[];
  private readonly inverse: FftPass[];
  /** The rows' last forward pass's radix (the rotation table's layout). */
  private readonly rotateRadix: number;
  /** The spectral pass's input (the columns' last forward pass) and output. */
  private readonly spectrumIn: Work;
  private readonly spectrumOut: Work;
  private readonly rotate: Program;
  /** shaders/spectral-rotate.frag's per-mode coefficients (spectral-grid.ts, rotationTable). */
  private readonly coef: TextureArray;
  private readonly post: Program;
  private readonly postForcing: Program;
  /** The forcing draw's scissor box in the first row pass's texels, reused. */
  private readonly box: [number, number, number, number] = [0, 0, 0, 0];
  private readonly p: SimParams;
  /** Whether the passes, their programs and targets are this stepper's (false: `share`'s). */
  private readonly owns: boolean;
  /** Whose parameters the (possibly shared) programs hold now: set again only when that changes. */
  private readonly holder: { params: SpectralStepper | null };

  /**
   * `maxFusedLog`: the most radix-2 stages one pass fuses (3: eight outputs). WaterSim lowers it
   * when a GPU refuses so many RGBA32F outputs (128 bytes a pixel is past some GPUs' limit).
   * @throws {FramebufferError} when a pass's target is refused (nothing it made is left).
   */
  constructor(ctx: GLContext, p: SimParams, tri: FullscreenTriangle, bounds: Readonly<Record<string, string>>, maxFusedLog = 3, share: SpectralStepper | null = null) {
    this.ctx = ctx;
    this.tri = tri;
    this.p = p;
    const m = (this.fftSize = fftSize(p.size));
    const { gl } = ctx;
    if (share) {
      // Another grid of the same size (the far field, src/sim/far-field.ts): the same passes and
      // programs, which take this stepper's parameters as uniforms at each step (programs
      // compiled once, not twice), and its own rotation table (its cell and time step).
      if (share.fftSize !== m) throw new Error(`A shared dispersive step needs the same FFT grid (${share.fftSize}, not ${m}).`);
      this.owns = false;
      this.holder = share.holder;
      this.works = share.works;
      this.programs = share.programs;
      this.forward = share.forward;
      this.inverse = share.inverse;
      this.spectrumIn = share.spectrumIn;
      this.spectrumOut = share.spectrumOut;
      this.rotate = share.rotate;
      this.post = share.post;
      this.postForcing = share.postForcing;
      this.coef = new TextureArray(ctx, { width: m, height: m / 4, layers: 4, internalFormat: gl.RGBA32F, format: gl.RGBA, type: gl.FLOAT, data: rotationTable(p, m, share.rotateRadix) });
      this.rotateRadix = share.rotateRadix;
      return;
    }
    this.owns = true;
    this.holder = { params: null };
    this.works = [];
    this.programs = [];
    this.forward = [];
    this.inverse = [];
    const bits = Math.round(Math.log2(m));
    if (bits < 3) throw new Error(`The dispersive step needs an FFT grid of at least 8 cells a side, not ${m}.`);
    const maxLog = Math.max(1, Math.min(maxFusedLog, Math.floor(Math.log2(ctx.caps.maxDrawBuffers))));
    const rowLogs = splitStages(bits, maxLog);
    const colLogs = splitStages(bits - 1, maxLog);
    const vert = SHADERS.fullscreenVert;
    // Targets by axis and layer count, made when a pass needs one that is not its own input.
    const pool = new Map<string, Work[]>();
    const target = (axis: 0 | 1, layers: number, avoid: Work | null): Work => {
      const key = `${axis}:${layers}`;
      const list = pool.get(key) ?? [];
      pool.set(key, list);
      let w = list.find((x) => x !== avoid);
      if (!w) {
        const [width, height] = axis === 0 ? [m / layers, m / 2] : [m, m / (2 * layers)];
        w = new Work(ctx, width, height, layers, `spectral ${axis === 0 ? 'rows' : 'columns'} ×${layers} ${list.length}`, this.box);
        list.push(w);
        this.works.push(w);
      }
      return w;
    };
    const program = (defines: Record<string, number>): Program => {
      const prog = new Program(ctx, { vert, frag: SHADERS.fftFrag, chunks: CHUNKS, defines: { IN_R: 1, FORCING: 0, FFT_M: m, ...defines, ...bounds } });
      this.programs.push(prog);
      return prog;
    };
    // The passes and their targets. A refused target (a GPU that takes fewer RGBA32F outputs
    // than it advertises draw buffers) frees what was made, so the caller can try fewer.
    try {
      // Forward: rows (the first from real space), then columns (the first from the rows' last).
      let from: Work | null = null;
      let stage = 0;
      let inR = 1;
      for (const [axis, logs] of [[0, rowLogs], [1, colLogs]] as const) {
        stage = 0;
        logs.forEach((log, i) => {
          const src = from === null ? 0 : i === 0 ? 2 : 1;
          const defines = { AXIS: axis, INVERSE: 0, LOG_R: log, SRC: src, IN_R: inR };
          const to = target(axis, 1 << log, from);
          this.forward.push({ program: program(defines), forcing: src === 0 ? program({ ...defines, FORCING: 1 }) : null, stage, from, to });
          from = to;
          stage += log;
          inR = 1 << log;
        });
      }
      this.spectrumIn = from!;
      this.spectrumOut = target(1, 2, from);
      // Inverse: the same passes in reverse order, columns (the first from the spectral pass's
      // two-layer output), then rows (the first from the columns' last).
      from = this.spectrumOut;
      inR = 2;
      for (const [axis, logs] of [[1, colLogs], [0, rowLogs]] as const) {
        stage = logs.reduce((a, b) => a + b, 0);
        for (let i = logs.length - 1; i >= 0; i--) {
          const log = logs[i]!;
          stage -= log;
          const src = axis === 0 && i === logs.length - 1 ? 2 : 1;
          const to = target(axis, 1 << log, from);
          this.inverse.push({ program: program({ AXIS: axis, INVERSE: 1, LOG_R: log, SRC: src, IN_R: inR }), forcing: null, stage, from, to });
          from = to;
          inR = 1 << log;
        }
      }
    } catch (e) {
      for (const w of this.works) w.dispose();
      for (const prog of this.programs) prog.dispose();
      throw e;
    }
    const rr = (this.rotateRadix = 1 << rowLogs[rowLogs.length - 1]!);
    this.rotate = new Program(ctx, { vert, frag: SHADERS.spectralRotateFrag, chunks: CHUNKS, defines: { FFT_M: m, RC: 1 << colLogs[colLogs.length - 1]! } });
    this.coef = new TextureArray(ctx, { width: m, height: m / 4, layers: 4, internalFormat: gl.RGBA32F, format: gl.RGBA, type: gl.FLOAT, data: rotationTable(p, m, rr) });
    const postDefines = { IN_R: 1 << rowLogs[0]!, ...bounds };
    this.post = new Program(ctx, { vert, frag: SHADERS.spectralPostFrag, chunks: CHUNKS, defines: { FORCING: 0, ...postDefines } });
    this.postForcing = new Program(ctx, { vert, frag: SHADERS.spectralPostFrag, chunks: CHUNKS, defines: { FORCING: 1, ...postDefines } });
  }

  /** This stepper's parameters on the programs that take them, unless they hold them already (they may be shared with another grid's). */
  private setParams(): void {
    if (this.holder.params === this) return;
    this.holder.params = this;
    const p = this.p;
    for (const pass of this.forward) {
      if (pass.from) continue;
      for (const prog of pass.forcing ? [pass.program, pass.forcing] : [pass.program]) {
        prog
          .use()
          .int('uSize', p.size)
          .float('uDt', p.dtS)
          .float('uCellSize', p.cellSizeM)
          .float('uSpongeCells', p.spongeCells)
          .float('uSpongeRate', p.spongeRatePerS);
      }
    }
    for (const prog of [this.post, this.postForcing]) {
      prog
        .use()
        .int('uM', this.fftSize)
        .float('uDt', p.dtS)
        .float('uCellSize', p.cellSizeM)
        .vec4('uSpray', p.sprayThresholdMps, p.sprayGrowthPerS, p.foamDecayPerS, p.sprayDiffusion)
        .vec4('uWhite', p.foamSlope, p.foamGrowthPerS, p.trailGrowthPerS, p.bowSprayGrowth)
        .vec2('uSlick', p.slickDecayPerS, p.slickUptake);
    }
  }

  step(read: StepTarget, write: StepTarget, f: StepFrame): void {
    const { gl } = this.ctx;
    this.setParams();
    const A2 = gl.TEXTURE_2D_ARRAY;
    const state = this.ctx.state;
    const tri = this.tri;
    const readTex = read.texture.handle;
    // 1. Forward; the first pass reads real space, then again with the forcing around the hull.
    for (const pass of this.forward) {
      state.apply(pass.to.pass);
      const prog = pass.program.use().int('uStage', pass.stage);
      if (pass.from) prog.texture('uIn', A2, pass.from.texture.handle);
      else prog.ivec2('uShift', f.shiftX, f.shiftZ).texture('uState', gl.TEXTURE_2D, readTex);
      tri.draw();
      if (pass.forcing && f.box) {
        // Row pairs z0/2 … (z0 + h)/2; fragment m holds the cells m + c·M/R, so the box's
        // columns x0 … x0 + w are the fragments x0 mod M/R onwards (all of them if that wraps).
        const [x0, z0, w, h] = f.box;
        const width = pass.to.texture.desc.width;
        const from = x0 % width;
        const wraps = w >= width || from + w > width;
        this.box[0] = wraps ? 0 : from;
        this.box[1] = Math.floor(z0 / 2);
        this.box[2] = wraps ? width : w;
        this.box[3] = Math.ceil((z0 + h) / 2) - this.box[1];
        hullUniforms(pass.forcing.use(), f).int('uStage', pass.stage).ivec2('uShift', f.shiftX, f.shiftZ).texture('uState', gl.TEXTURE_2D, readTex);
        state.apply(pass.to.forcingPass);
        tri.draw();
      }
    }
    // 2. Every mode turns at its own frequency.
    state.apply(this.spectrumOut.pass);
    this.rotate.use().float('uVolume', f.volume).texture('uIn', A2, this.spectrumIn.texture.handle).texture('uCoef', A2, this.coef.handle);
    tri.draw();
    // 3. Inverse, and real space out.
    for (const pass of this.inverse) {
      state.apply(pass.to.pass);
      pass.program.use().int('uStage', pass.stage).texture('uIn', A2, pass.from!.texture.handle);
      tri.draw();
    }
    const out = this.inverse[this.inverse.length - 1]!.to.texture.handle;
    state.apply(write.pass);
    this.post.use().ivec2('uShift', f.shiftX, f.shiftZ).texture('uPacked', A2, out).texture('uState', gl.TEXTURE_2D, readTex);
    tri.draw();
    if (f.box) {
      hullUniforms(this.postForcing.use(), f).ivec2('uShift', f.shiftX, f.shiftZ).texture('uPacked', A2, out).texture('uState', gl.TEXTURE_2D, readTex);
      state.apply(write.forcingPass);
      tri.draw();
    }
  }

  dispose(): void {
    this.coef.dispose();
    if (!this.owns) return;
    for (const w of this.works) w.dispose();
    for (const prog of [this.rotate, this.post, this.postForcing, ...this.programs]) prog.dispose();
  }
}
