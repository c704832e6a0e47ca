import type { GLContext } from '../gl/context.ts';
import { Framebuffer } from '../gl/framebuffer.ts';
import { FramebufferError } from '../errors.ts';
import type { FullscreenTriangle } from '../gl/fullscreen.ts';
import { PingPong } from '../gl/ping-pong.ts';
import { Program } from '../gl/program.ts';
import { Texture2D } from '../gl/texture.ts';
import { CHUNKS, SHADERS } from '../shaders.ts';
import { LocalStepper, type StepFrame, type StepTarget, type WaveStepper } from './stepper.ts';
import { SpectralStepper } from './spectral.ts';
import { FarField } from './far-field.ts';
import { farParams } from './far-grid.ts';
import { Domain, FINE_BEHIND, displacementKernel } from './domain.ts';
import { DEFAULT_HULL, forcingBox, type HullPose, type HullShape } from './hull.ts';
import { validateSimParams, type SimParams } from './params.ts';
import { SPRING_OPERATOR, type WaveOperator } from './wave-operator.ts';
import type { WaterSnapshot, WavesMode } from '../types.ts';
import { packSnapshot, SNAPSHOT_RANGES, unpackRaw, type RawWater } from './snapshot.ts';
import { squareSurface, type DrawnWakeView, type WaterSurface } from './surface.ts';
import { AsyncReadback, readFloatPixels } from '../gl/readback.ts';
import { PROBE_MAX, WaterProbe } from './probe.ts';
import type { PassState } from '../gl/state.ts';

/** The step's bounds on every cell: the same as what writeWater accepts (a float literal each). */
const STATE_BOUNDS = {
  MAX_HEIGHT_M: SNAPSHOT_RANGES.height.max.toFixed(1),
  MAX_SPEED_MPS: SNAPSHOT_RANGES.velocity.max.toFixed(1),
};

/**
 * The dispersive stepper with as many FFT stages fused a pass as this GPU takes: eight RGBA32F
 * outputs (128 bytes a pixel) where it can, else four, else two; the same maths either way
 * (src/sim/spectral.ts), only more passes.
 */
function spectralStepper(ctx: GLContext, params: SimParams, tri: FullscreenTriangle): SpectralStepper {
  for (let fused = 3; ; fused--) {
    try {
      return new SpectralStepper(ctx, params, tri, STATE_BOUNDS, fused);
    } catch (e) {
      if (!(e instanceof FramebufferError) || fused <= 1) throw e;
    }
  }
}

/** A state target: the texture and the framebuffer that writes it. */
class StateTarget implements StepTarget {
  readonly texture: Texture2D;
  readonly fb: Framebuffer;
  /** The step's passes into it (made once: nothing is allocated per step). */
  readonly pass: PassState;
  readonly forcingPass: PassState;
  constructor(ctx: GLContext, size: number, label: string, box: readonly [number, number, number, number]) {
    const { gl } = ctx;
    const f32 = ctx.caps.simFormat === 'rgba32f';
    this.texture = new Texture2D(ctx, {
      width: size,
      height: size,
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
 * The water on the GPU. State texture, one RGBA float texel per column:
 *   R height above still water (m) · G vertical velocity (m/s) · B spray (0..1) · A the slick
 *   (0..1; the dispersive step's, docs/wake.md: the springs' step keeps it 0).
 * Each fixed step a WaveStepper (src/sim/stepper.ts) writes the next state: the springs' one
 * pass (shaders/sim-step.frag), or the dispersive FFT step (src/sim/spectral.ts). Both do
 * scrolling, damping, the absorbing border, the hull's forcing and spray, and keep this layout.
 * Once per frame, `updateSurface()` writes the half-float surface texture the sea renderer samples:
 *   R height (m) · G ∂h/∂x · B ∂h/∂z · A spray, or minus the slick (shaders/white-water.glsl).
 */
export class WaterSim {
  readonly params: SimParams;
  /** The read-only face the renderer draws from. */
  readonly view: WaterSurface;
  readonly domain: Domain;
  readonly waves: WavesMode;
  readonly surface: Texture2D;
  hull: HullShape = { ...DEFAULT_HULL };
  private readonly ctx: GLContext;
  private readonly state: PingPong<StateTarget>;
  private readonly surfaceFb: Framebuffer;
  private readonly surfacePass: PassState;
  private readonly stepper: WaveStepper;
  private readonly surfaceProgram: Program;
  private readonly tri: FullscreenTriangle;
  private readonly now: HullPose = { x: 0, z: 0, headingRad: 0 };
  private readonly prev: HullPose = { x: 0, z: 0, headingRad: 0 };
  /** The forcing draw's scissor box, reused. */
  private readonly box: [number, number, number, number] = [0, 0, 0, 0];
  /** What the stepper is told each step, reused. */
  private readonly frame: StepFrame = { shiftX: 0, shiftZ: 0, now: [0, 0, 1, 0], prev: [0, 0, 1, 0], hull: { ...DEFAULT_HULL }, box: null, volume: 0 };
  private surfaceDirty = true;
  private readback: Float32Array | null = null;
  /** Texels packed from arrays for an upload (writeWater), reused. */
  private packed: RawWater | null = null;
  /** The copy in flight (context-loss insurance) and where the domain was when it was taken. */
  private readonly copy: AsyncReadback;
  private copyOriginX = 0;
  private copyOriginZ = 0;
  /** The water at a few points (the wake under the hull, seaHeightAt). */
  private readonly probe: WaterProbe;
  private readonly probeX = new Float32Array(PROBE_MAX);
  private readonly probeZ = new Float32Array(PROBE_MAX);
  /** The wake beyond the domain (the dispersive mode; src/sim/far-field.ts), or null. */
  readonly far: FarField | null;
  private readonly farHeights = new Float32Array(PROBE_MAX);

  constructor(ctx: GLContext, params: SimParams, tri: FullscreenTriangle, waves: WavesMode = 'dispersive', operator: WaveOperator = SPRING_OPERATOR) {
    validateSimParams(params);
    operator.validate(params);
    this.ctx = ctx;
    this.params = params;
    this.waves = waves;
    this.tri = tri;
    const { gl } = ctx;
    if (params.size > ctx.caps.maxTextureSize) {
      throw new RangeError(`simSize ${params.size} is larger than this GPU's largest texture (${ctx.caps.maxTextureSize}).`);
    }
    this.domain = new Domain(params.size, params.cellSizeM, FINE_BEHIND);
    this.state = new PingPong(new StateTarget(ctx, params.size, 'water state A', this.box), new StateTarget(ctx, params.size, 'water state B', this.box));
    this.surface = new Texture2D(ctx, {
      width: params.size,
      height: params.size,
      internalFormat: gl.RGBA16F,
      format: gl.RGBA,
      type: gl.HALF_FLOAT,
      filter: gl.LINEAR,
    });
    this.surfaceFb = new Framebuffer(ctx, 'water surface', [this.surface]);
    this.surfacePass = { target: this.surfaceFb, depth: false };
    this.stepper =
      waves === 'dispersive'
        ? spectralStepper(ctx, params, tri)
        : new LocalStepper(ctx, params, tri, operator, displacementKernel(params.displacementSigmaCells), STATE_BOUNDS);
    const farGrid = this.stepper instanceof SpectralStepper ? farParams(params) : null;
    this.far = farGrid ? new FarField(ctx, params, farGrid, tri, STATE_BOUNDS, this.stepper as SpectralStepper, (label) => new StateTarget(ctx, params.size, label, this.box)) : null;
    this.surfaceProgram = new Program(ctx, { vert: SHADERS.fullscreenVert, frag: SHADERS.simSurfaceFrag, chunks: CHUNKS });
    this.copy = new AsyncReadback(ctx, params.size, params.size);
    this.probe = new WaterProbe(ctx, tri, params.spongeCells);
    this.view = Object.assign(squareSurface(this.surface, this.domain, params), { far: this.far ? this.far.view : null });
    this.setConstantUniforms();
    this.clear();
    this.copy.warmUp(this.state.read.fb);
  }

  private setConstantUniforms(): void {
    this.surfaceProgram.use().float('uCellSize', this.params.cellSizeM);
  }

  /** Calm water everywhere, the far field's too. */
  clear(): void {
    for (const t of [this.state.read, this.state.write]) this.ctx.state.clear(t.fb, 0, 0, 0, 0, false);
    this.far?.clear();
    this.frame.volume = 0;
    this.surfaceDirty = true;
    this.copy.cancel();
    this.probe.cancel();
  }

  /** Places the domains behind a boat at (x, z) heading `headingRad` and calms the water (start-up and teleports). */
  reset(x: number, z: number, headingRad = 0): void {
    this.domain.reset(x, z, headingRad);
    this.far?.reset(x, z, headingRad);
    this.clear();
  }

  /**
   * One fixed step. The boat's pose before and after its own step (world space) gives the
   * hull's forcing; the domain first moves to its place behind the new pose.
   */
  step(x: number, z: number, headingRad: number, prevX: number, prevZ: number, prevHeadingRad: number): void {
    const d = this.domain;
    d.update(x, z, headingRad);
    d.toLocal(this.now, x, z, headingRad);
    d.toLocal(this.prev, prevX, prevZ, prevHeadingRad);
    const f = this.frame;
    f.shiftX = d.shiftX;
    f.shiftZ = d.shiftZ;
    f.now[0] = this.now.x;
    f.now[1] = this.now.z;
    f.now[2] = Math.cos(headingRad);
    f.now[3] = Math.sin(headingRad);
    f.prev[0] = this.prev.x;
    f.prev[1] = this.prev.z;
    f.prev[2] = Math.cos(prevHeadingRad);
    f.prev[3] = Math.sin(prevHeadingRad);
    f.hull = this.hull;
    f.box = forcingBox(this.params.size, this.params.cellSizeM, this.hull, this.now, this.prev, this.box) ? this.box : null;
    this.stepper.step(this.state.read, this.state.write, f);
    this.state.swap();
    this.far?.afterFineStep(x, z, headingRad, this.state.read.texture.handle, d);
    this.surfaceDirty = true;
  }

  /** Writes the surface texture from the current state, once per frame at most; whether it did. */
  updateSurface(): boolean {
    if (!this.surfaceDirty) return false;
    const { gl } = this.ctx;
    this.surfaceProgram.use().texture('uState', gl.TEXTURE_2D, this.state.read.texture.handle);
    this.ctx.state.apply(this.surfacePass);
    this.tri.draw();
    this.far?.updateSurface();
    this.surfaceDirty = false;
    return true;
  }

  /**
   * Reads the state back (a GPU→CPU copy that waits for the GPU: for tests and tools, not per
   * frame; `startCopy()` is the one that never stalls).
   */
  read(): WaterSnapshot {
    const n = this.params.size;
    const r = readFloatPixels(this.ctx, this.state.read.fb, n, n, (this.readback ??= new Float32Array(n * n * 4)));
    return unpackRaw({ texels: r, originX: this.domain.originX, originZ: this.domain.originZ }, n, this.params.cellSizeM);
  }

  /**
   * Starts an asynchronous copy of the current state (a pixel-pack buffer and a fence);
   * `takeCopy()` collects it a frame or more later. False while one is still in flight.
   */
  startCopy(): boolean {
    if (!this.copy.start(this.state.read.fb)) return false;
    this.copyOriginX = this.domain.originX;
    this.copyOriginZ = this.domain.originZ;
    return true;
  }

  /** Whether a copy started by `startCopy()` is still to be taken. */
  get copyPending(): boolean {
    return this.copy.pending;
  }

  /**
   * The copy `startCopy()` began, once the GPU has made it, into `into`'s texels (reused, so
   * taking copies allocates nothing after the first); null while it is not ready.
   */
  takeCopy(into: RawWater | null): RawWater | null {
    const n = this.params.size;
    const texels = into && into.texels.length === n * n * 4 ? into.texels : new Float32Array(n * n * 4);
    if (!this.copy.poll(texels)) return null;
    const out = into ?? { texels, originX: 0, originZ: 0 };
    out.texels = texels;
    out.originX = this.copyOriginX;
    out.originZ = this.copyOriginZ;
    return out;
  }

  /** Puts back water as texels (the context-loss copy): the domain's place and the water. */
  restoreRaw(r: RawWater): void {
    const cell = this.params.cellSizeM;
    this.domain.originCellX = Math.round(r.originX / cell);
    this.domain.originCellZ = Math.round(r.originZ / cell);
    this.domain.shiftX = this.domain.shiftZ = 0;
    this.upload(r.texels);
  }

  /** Replaces the state with these arrays (as in WaterSnapshot), where the domain is. */
  write(height: Float32Array, velocity: Float32Array, spray: Float32Array): void {
    const { size, cellSizeM } = this.params;
    const s = { size, cellSizeM, originX: this.domain.originX, originZ: this.domain.originZ, height, velocity, spray };
    this.upload((this.packed = packSnapshot(s, this.packed)).texels);
  }

  private upload(texels: Float32Array): void {
    const n = this.params.size;
    this.state.read.texture.upload(texels, this.ctx.gl.FLOAT);
    // The volume the dispersive step keeps: the water's, as written (in double precision), each
    // cell as the step will read it (a non-finite one as calm, the rest within the bounds).
    const max = SNAPSHOT_RANGES.height.max;
    let volume = 0;
    for (let k = 0; k < n * n * 4; k += 4) {
      const h = texels[k]!;
      if (Number.isFinite(h)) volume += Math.min(Math.max(h, -max), max);
    }
    this.frame.volume = volume;
    this.surfaceDirty = true;
    // The far field restarts calm and takes the new water from the next far step on: what lies
    // beyond the domain is not in the copy (readWater, the context-loss copy).
    this.far?.clear();
    // A copy in flight holds the water this replaced.
    this.copy.cancel();
    this.probe.cancel();
  }

  /** World points as the probe's texel coordinates (texel (0,0)'s centre at 0). */
  private toProbe(xs: ArrayLike<number>, zs: ArrayLike<number>, count: number): number {
    const n = Math.min(count, PROBE_MAX);
    const cell = this.params.cellSizeM;
    for (let i = 0; i < n; i++) {
      this.probeX[i] = (xs[i]! - this.domain.originX) / cell;
      this.probeZ[i] = (zs[i]! - this.domain.originZ) / cell;
    }
    return n;
  }

  /**
   * The water's height (m) at up to PROBE_MAX world points as the sea draws it, into `out`,
   * waiting for the GPU: for the manual clock and seaHeightAt (16 bytes come back, but the
   * wait is for every command before it).
   */
  heightsNow(xs: ArrayLike<number>, zs: ArrayLike<number>, count: number, out: Float64Array | Float32Array): void {
    const n = this.toProbe(xs, zs, count);
    const v = this.probe.read(this.state.read.texture.handle, this.probeX, this.probeZ, n);
    for (let i = 0; i < n; i++) out[i] = v[i * 4]!;
    this.addFar(xs, zs, n, out);
  }

  /**
   * The far field's part of the drawn height at these points, added to `out` (which holds the
   * fine domain's, faded over its band): the far surface, faded over its own band, weighted by
   * 1 − the fine fade, as shaders/sea.vert adds it. Only points the fine fade leaves a share
   * cost a second probe.
   */
  private addFar(xs: ArrayLike<number>, zs: ArrayLike<number>, n: number, out: Float64Array | Float32Array): void {
    const far = this.far;
    if (!far) return;
    const size = this.params.size, edge = this.params.spongeCells;
    let any = false;
    for (let i = 0; i < n; i++) {
      const w = 1 - bandFade(this.probeX[i]!, this.probeZ[i]!, size, edge);
      this.farHeights[i] = w;
      if (w > 0) any = true;
    }
    if (!any) return;
    // The far surface at this moment (it is otherwise written once a frame).
    far.updateSurface();
    const cell = far.params.cellSizeM;
    for (let i = 0; i < n; i++) {
      this.probeX[i] = (xs[i]! - far.domain.originX) / cell;
      this.probeZ[i] = (zs[i]! - far.domain.originZ) / cell;
    }
    const v = this.probe.read(far.view.texture, this.probeX, this.probeZ, n, far.params.spongeCells);
    for (let i = 0; i < n; i++) out[i] += this.farHeights[i]! * v[i * 4]!;
  }

  /**
   * The wake's height (m) at world points as the sea's vertices draw it: under a wind sea the
   * drawn wake `drawn` (made from the current surface by the caller), else the state; faded
   * over the band; waits for the GPU (seaHeightAt).
   */
  heightsDrawn(drawn: DrawnWakeView | null, xs: ArrayLike<number>, zs: ArrayLike<number>, count: number, out: Float64Array | Float32Array): void {
    if (!drawn) {
      this.heightsNow(xs, zs, count, out);
      return;
    }
    const n = this.toProbe(xs, zs, count);
    const v = this.probe.readDrawn(drawn, this.params.size, this.probeX, this.probeZ, n);
    for (let i = 0; i < n; i++) out[i] = v[i * 4]!;
    this.addFar(xs, zs, n, out);
  }

  /** Starts sampling the heights at these points without waiting; false while one is on its way. */
  startHeights(xs: ArrayLike<number>, zs: ArrayLike<number>, count: number): boolean {
    const n = this.toProbe(xs, zs, count);
    return this.probe.start(this.state.read.texture.handle, this.probeX, this.probeZ, n);
  }

  /**
   * The heights `startHeights` asked for, into `out`, once the GPU has them; whether it had.
   * `wait`: take them now, whatever the fence says (see WaterProbe.poll).
   */
  pollHeights(out: Float64Array | Float32Array, count: number, wait = false): boolean {
    if (!this.probe.poll(wait)) return false;
    const v = this.probe.values;
    for (let i = 0; i < Math.min(count, PROBE_MAX); i++) out[i] = v[i * 4]!;
    return true;
  }

  dispose(): void {
    this.far?.dispose();
    this.copy.dispose();
    this.probe.dispose();
    this.state.dispose();
    this.surfaceFb.dispose();
    this.surface.dispose();
    this.stepper.dispose();
    this.surfaceProgram.dispose();
  }
}

/**
 * The sea's fade over a domain's band at texel coordinates (x, z) (texel (0,0)'s centre at 0):
 * shaders/sea.vert's simFade.
 */
export function bandFade(x: number, z: number, size: number, edgeCells: number): number {
  const u = (x + 0.5) / size, v = (z + 0.5) / size;
  const e = Math.min(u, 1 - u, v, 1 - v) * size;
  const t = Math.min(Math.max(e / edgeCells, 0), 1);
  return t * t * (3 - 2 * t);
}
