import { createContext, isSoftwareRenderer, probeCapabilities, reclaimContext, releaseContext, releaseWhenRestored, ResourceCounter, type GLContext } from './gl/context.ts';
import { FullscreenTriangle } from './gl/fullscreen.ts';
import { GpuTimer } from './gl/gpu-timer.ts';
import { waitForGpu } from './gl/readback.ts';
import { GLState } from './gl/state.ts';
import { HullWater } from './hull-water.ts';
import type { ObjMesh } from './model/obj.ts';
import { MAX_PIXEL_RATIO, type ResolvedOptions } from './options.ts';
import { Renderer } from './render/renderer.ts';
import { DrawnWake, drawnWakeLod } from './render/drawn-wake.ts';
import { geoWavelengthM } from './render/sea.ts';
import type { HullShape } from './sim/hull.ts';
import { defaultSimParams, type SimParams } from './sim/params.ts';
import { checkSnapshot, packSnapshot, unpackRaw, type RawWater } from './sim/snapshot.ts';
import { WakefieldError } from './errors.ts';
import { WaterSim } from './sim/water-sim.ts';
import type { CameraState, Stats, WaterSnapshot } from './types.ts';
import type { BoatPose } from './world/world.ts';
import type { Scene } from './world/scene.ts';
import { NOTICE_FADE_MS, type Notices } from './listeners.ts';
import { WindSea } from './sea/wind-sea.ts';

/**
 * Steps between CPU copies of the water (0.5 s), so a context-loss restore rolls the wake back
 * by at most about that plus the copy's trip. Each copy is asynchronous (a pixel-pack buffer and
 * a fence), so no frame waits for it. It is started after the last step of a batch (a frame's
 * steps, or one step(n) call), so it holds the water the page has when it returns to the event
 * loop, and no new one starts while one is in flight (overwriting the buffer before it is read
 * makes the browser read it back synchronously).
 */
const COPY_STEPS = 30;
/** How often a copy in flight is looked for between frames (ms): the manual clock has none. */
const COPY_POLL_MS = 10;

/**
 * Every GL part of one Wakefield, made from descriptors (the options, the scene, the CPU mesh
 * and hull) so that a lost context is rebuilt by the same code that built it at start-up; the
 * water alone cannot be rebuilt, and comes back from the last CPU copy. Also the canvas's
 * drawing-buffer size. No per-object restore(): one rebuild path is simpler.
 */
export class GpuBundle {
  private ctx: GLContext;
  private readonly canvas: HTMLCanvasElement;
  private readonly options: ResolvedOptions;
  private readonly scene: Scene;
  /** Where the bundle says that the context was lost or restored, and whether the wake came back. */
  private readonly notices: Notices;
  private timer!: GpuTimer;
  private tri!: FullscreenTriangle;
  /** Private; tests reach it (through a cast) to write state the public API refuses. */
  private sim!: WaterSim;
  /** Under a wind sea the wake as the sea's vertices draw it, made from the sim's surface; else null. */
  private drawn: DrawnWake | null = null;
  private renderer!: Renderer;
  private mesh: ObjMesh | null = null;
  private hull: HullShape | null = null;
  /** The last CPU copy of the water, for context-loss restore, as the GPU holds it. */
  private copy: RawWater | null = null;
  private copyStep = 0;
  private copyTimer: ReturnType<typeof setTimeout> | undefined;
  lost = false;
  /** Waiting for a context an earlier Wakefield on this canvas released (reclaimContext). */
  private reclaiming = false;
  /** Whether the GL parts exist (not before a reclaimed context returns, nor after a loss). */
  private built = false;
  private sizeDirty = true;
  /** The real-time loop's render scale, relative to the quality's own (src/governor.ts). */
  private scaleFactor = 1;
  /** The sim's parameters; its size changes only by resizeSim ('auto' quality). */
  params: SimParams;
  /** The open sea's waves: CPU fields, which the sea's textures (rebuilt with the rest) are made of. */
  readonly windSea: WindSea;
  /** The water under the hull, what the world's boat rides: the wind sea plus the wake. */
  readonly water: HullWater;

  /** Makes everything on the canvas, the water calm and centred on (x, z). */
  constructor(canvas: HTMLCanvasElement, options: ResolvedOptions, scene: Scene, notices: Notices, x = 0, z = 0) {
    this.canvas = canvas;
    this.windSea = new WindSea({ windMps: options.wind, windFromDeg: options.windFromDeg, seed: options.seed, geoWavelengthM: geoWavelengthM(options.profile) });
    this.water = new HullWater(this.windSea, () => (this.lost || !this.built ? null : this.sim), () => {
      this.surface();
      return this.drawn;
    });
    this.notices = notices;
    this.options = options;
    this.scene = scene;
    this.params = defaultSimParams(options.simSize, options.waves);
    const reclaimed = reclaimContext(canvas);
    if (reclaimed) {
      // The last Wakefield on this canvas gave its context back; it returns with a restored
      // event, and restore() builds everything then, as after any loss. Until then nothing is
      // built, so the capabilities are probed on restore.
      this.ctx = { gl: reclaimed, caps: null as unknown as GLContext['caps'], resources: new ResourceCounter(), state: new GLState(reclaimed) };
      this.lost = this.reclaiming = true;
      this.arrived = new Promise((resolve) => (this.arrive = resolve));
      return;
    }
    // A canvas keeps the attributes of its first context: on a reused canvas this one is ignored.
    this.ctx = createContext(canvas, { antialias: options.profile.antialias });
    try {
      this.build();
    } catch (e) {
      releaseContext(this.ctx);
      throw e;
    }
    this.sim.reset(x, z);
    this.arrived = Promise.resolve();
  }

  /** Resolves once the bundle has a context: at once, or when a reclaimed one has come back. */
  readonly arrived: Promise<void>;
  private arrive: (() => void) | null = null;

  /** Under a wind sea, the surface's mip level the sea's vertices draw the wake at; else null. */
  private drawnLod(): number | null {
    return this.windSea.active ? drawnWakeLod(this.options.profile, this.params.cellSizeM) : null;
  }

  /** Makes every part; if one fails (a shader, a render target), frees those made and rethrows. */
  private build(): void {
    try {
      // No timer queries in software rendering: figures not usable, and a cost to each frame.
      this.timer = new GpuTimer(this.ctx, !isSoftwareRenderer(this.canvas.ownerDocument));
      this.tri = new FullscreenTriangle(this.ctx);
      this.sim = new WaterSim(this.ctx, this.params, this.tri, this.options.waves);
      // Under a wind sea the wake is drawn smoothed (src/render/drawn-wake.ts).
      const lod = this.drawnLod();
      this.drawn = lod === null ? null : new DrawnWake(this.ctx, this.tri, this.params.size, lod);
      this.renderer = new Renderer(this.ctx, this.scene, this.options, this.timer, this.sim.view, this.tri, this.windSea);
      this.renderer.drawn = this.drawn;
      if (this.mesh) this.renderer.setBoatMesh(this.mesh);
      if (this.hull) this.sim.hull = this.hull;
    } catch (e) {
      this.renderer?.dispose();
      this.drawn?.dispose();
      this.sim?.dispose();
      this.tri?.dispose();
      this.timer?.dispose();
      throw e;
    }
    this.built = true;
  }

  /** The boat: its GPU side, and the footprint the water feels. */
  useMesh(mesh: ObjMesh, hull: HullShape): void {
    this.mesh = mesh;
    this.hull = hull;
    if (this.lost) return;
    this.renderer.setBoatMesh(mesh);
    this.sim.hull = hull;
  }

  get hasMesh(): boolean {
    return this.mesh !== null;
  }

  /**
   * Every handle died with the context: settle the books now (deleting does nothing then).
   * @returns false for the loss of a context an earlier Wakefield on this canvas gave back
   *   (ours is yet to come), true for a real loss.
   */
  lose(e: Event): boolean {
    // Without preventDefault the browser never hands the context back.
    e.preventDefault();
    if (this.reclaiming) return false;
    this.lost = true;
    this.dispose();
    this.notices.show('The graphics context was lost (the GPU was reset or is busy). Waiting for the browser to restore it…');
    return true;
  }

  /**
   * Builds everything again on a restored context and puts the water back from its last copy,
   * or calm around (x, z) when there is none, and says so (a reclaimed context, the first this
   * bundle has, had no wake to lose and says nothing).
   */
  restore(x: number, z: number): void {
    const first = this.reclaiming;
    this.reclaiming = false;
    // A restored context starts from GL's defaults: a new state owner knows nothing of the old.
    this.ctx = { gl: this.ctx.gl, caps: probeCapabilities(this.ctx.gl), resources: this.ctx.resources, state: new GLState(this.ctx.gl) };
    this.build();
    this.lost = false;
    this.sizeDirty = true;
    this.arrive?.();
    this.arrive = null;
    if (this.copy) {
      this.sim.restoreRaw(this.copy);
      this.notices.show(null);
    } else {
      this.sim.reset(x, z);
      if (!first) this.notices.show('The graphics context was restored; the wake was reset.', NOTICE_FADE_MS);
    }
  }

  /** One fixed step of the water under the boat's pose after and before its own step. */
  step(x: number, z: number, headingRad: number, prev: { x: number; z: number; headingRad: number }): void {
    this.timer.begin('sim');
    this.sim.step(x, z, headingRad, prev.x, prev.z, prev.headingRad);
    this.timer.end();
    // Sent now, the step runs on the GPU while the CPU makes the wind sea under the hull (the
    // caller's next work); unflushed, it would wait in the command buffer for the batch's end.
    if (this.windSea.active) this.ctx.gl.flush();
  }

  /**
   * Wall-clock ms one sim step takes here, measured before the page shows its first real-time
   * frame ('auto' quality, src/auto-size.ts): one step first, waited for, so the renderer's shader
   * compiles (seconds in software rendering) are not counted and are done before the drive
   * starts, then the mean of `n` steps, waited for. The water is calm again afterwards.
   * NaN while the context is lost.
   */
  measureStep(x: number, z: number, headingRad: number, n = 3): number {
    if (this.lost || !this.built) return NaN;
    const pose = { x, z, headingRad };
    this.step(x, z, headingRad, pose);
    waitForGpu(this.ctx);
    const t0 = performance.now();
    for (let i = 0; i < n; i++) this.step(x, z, headingRad, pose);
    waitForGpu(this.ctx);
    const ms = (performance.now() - t0) / n;
    this.sim.reset(x, z, headingRad);
    return ms;
  }

  /**
   * Replaces the water with a calm one of `size` cells a side around (x, z), the rest kept:
   * 'auto' quality's step down when the first frames show the machine cannot run the sim
   * (src/auto-size.ts). The old water's copy is of another size, so it is dropped.
   */
  resizeSim(size: number, x: number, z: number): void {
    if (size === this.params.size) return;
    this.params = defaultSimParams(size, this.options.waves);
    this.copy = null;
    clearTimeout(this.copyTimer);
    this.copyTimer = undefined;
    if (!this.built) return;
    const sim = new WaterSim(this.ctx, this.params, this.tri, this.options.waves);
    const lod = this.drawnLod();
    const drawn = lod === null ? null : new DrawnWake(this.ctx, this.tri, size, lod);
    this.sim.dispose();
    this.drawn?.dispose();
    this.sim = sim;
    this.drawn = drawn;
    this.renderer.surface = sim.view;
    this.renderer.drawn = drawn;
    if (this.hull) sim.hull = this.hull;
    sim.reset(x, z);
  }

  /** After a batch of steps: starts a copy of the water when one is due (see COPY_STEPS). */
  afterSteps(simSteps: number): void {
    if (this.lost || simSteps - this.copyStep < COPY_STEPS || !this.sim.startCopy()) return;
    this.copyStep = simSteps;
    // Collected from a timer: with the manual clock no frame may come to collect it.
    if (this.copyTimer === undefined) this.copyTimer = setTimeout(this.collectCopy, 0);
  }

  private readonly collectCopy = (): void => {
    this.copyTimer = undefined;
    if (this.lost) return;
    // The arrays are reused, so taking a copy allocates nothing after the first.
    const copy = this.sim.takeCopy(this.copy);
    if (copy) this.copy = copy;
    else if (this.sim.copyPending) this.copyTimer = setTimeout(this.collectCopy, COPY_POLL_MS);
  };

  /**
   * A CPU copy of the water now; while the context is lost, its last copy.
   * @throws {WakefieldError} when the context is lost and no copy was taken yet.
   */
  readWater(): WaterSnapshot {
    if (!this.lost) return this.sim.read();
    if (this.copy) return unpackRaw(this.copy, this.params.size, this.params.cellSizeM);
    throw new WakefieldError('contextlost', 'readWater(): the graphics context is lost and no copy of the water was taken yet.');
  }

  /** Checks a copy (see checkSnapshot) and puts it back; it is the context-loss copy too. */
  writeWater(water: WaterSnapshot): void {
    checkSnapshot('writeWater', water, this.params.size, this.params.cellSizeM);
    this.copy = packSnapshot(water, this.copy);
    if (!this.lost) this.sim.restoreRaw(this.copy);
  }

  /** The canvas's size changed: the drawing buffer follows at the next frame. */
  resized(): void {
    this.sizeDirty = true;
  }

  /** The drawing buffer at `factor` of the quality's render scale from the next frame on. */
  setRenderScale(factor: number): void {
    if (factor === this.scaleFactor) return;
    this.scaleFactor = factor;
    this.sizeDirty = true;
  }

  /** Before a frame's passes: the drawing buffer's size, the GPU timers' last results. */
  beginFrame(): void {
    this.applySize();
    this.timer.poll();
  }

  /** The surface pass: the sim's state into the texture the sea samples (once a frame at most). */
  surface(): void {
    if (this.sim.updateSurface()) this.drawn?.update(this.sim.view.texture);
  }

  /** The picture: boat, clip plane, sea, sky (src/render/renderer.ts). */
  draw(camera: CameraState, pose: BoatPose, followRad: number, timeS: number): void {
    this.renderer.render(this.canvas.width, this.canvas.height, camera, pose, followRad, timeS);
  }

  private applySize(): void {
    if (!this.sizeDirty) return;
    this.sizeDirty = false;
    const dpr = Math.min(globalThis.devicePixelRatio || 1, MAX_PIXEL_RATIO);
    const scale = this.options.profile.renderScale * this.scaleFactor;
    const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr * scale));
    const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr * scale));
    if (this.canvas.width !== w) this.canvas.width = w;
    if (this.canvas.height !== h) this.canvas.height = h;
  }

  /** Writes what the GPU side knows into `s`: live objects, triangles, size, pass times. */
  fillStats(s: Stats): Stats {
    s.liveObjects = this.ctx.resources.live();
    s.renderScale = this.options.profile.renderScale * this.scaleFactor;
    s.seaTriangles = this.built ? this.renderer.sea.selection.triangles : 0;
    s.exposure = this.built ? this.renderer.exposure : 0;
    s.width = this.canvas.width;
    s.height = this.canvas.height;
    s.gpuPassMs = this.built ? this.timer.all() : {};
    const passes = Object.values(s.gpuPassMs);
    s.gpuMs = passes.length ? passes.reduce((a, b) => a + b, 0) : null;
    return s;
  }

  dispose(): void {
    clearTimeout(this.copyTimer);
    this.copyTimer = undefined;
    if (!this.built) return;
    this.built = false;
    this.timer.dispose();
    this.renderer.dispose();
    this.drawn?.dispose();
    this.drawn = null;
    this.sim.dispose();
    this.tri.dispose();
  }

  /** Frees everything and gives the context itself back now (see releaseContext). */
  release(): void {
    this.dispose();
    // Lost (or still on its way back): the browser may yet restore it, so give it back then.
    if (this.lost) releaseWhenRestored(this.ctx);
    else releaseContext(this.ctx);
  }
}
