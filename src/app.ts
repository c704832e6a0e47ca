import { createContext, isSoftwareRenderer, probeCapabilities, type GLContext } from './gl/context.ts';
import { WakefieldError } from './errors.ts';
import { FullscreenTriangle } from './gl/fullscreen.ts';
import { hullFromBounds } from './sim/hull.ts';
import { defaultSimParams } from './sim/params.ts';
import { WaterSim, type WaterSnapshot } from './sim/water-sim.ts';
import { GpuTimer } from './gl/gpu-timer.ts';
import { Loop, STEP_SECONDS } from './loop.ts';
import { MAX_PIXEL_RATIO, QUALITY_ANTIALIAS, QUALITY_RENDER_SCALE, resolveOptions, type ResolvedOptions, type WakefieldOptions } from './options.ts';
import { loadObj, progressNotice } from './model/load.ts';
import type { ObjMesh } from './model/obj.ts';
import { missingPartsNotice } from './model/parts.ts';
import type { BoatPose } from './render/boat.ts';
import { Renderer } from './render/renderer.ts';
import { Controls } from './input/controls.ts';
import { createInputState } from './input/input-state.ts';
import { Hud } from './ui/hud.ts';
import { TouchControls } from './ui/touch-controls.ts';
import { wrapAngle } from './math/scalar.ts';
import { Boat, type BoatState } from './world/boat.ts';
import { applyInput, createDriveState } from './world/drive.ts';
import { Camera, type CameraState } from './world/camera.ts';
import { createScene, type Scene } from './world/scene.ts';

/** Steps between CPU copies of the water (5 s): a 256² read-back costs about a frame here. */
const SNAPSHOT_STEPS = 300;
/** How long a notice about something past (the wake was reset) stays up. */
const NOTICE_FADE_MS = 6000;

export interface Stats {
  /** Frames rendered. */
  frames: number;
  /** Fixed simulation steps run. */
  simSteps: number;
  /** Frames per second over the last second of real-time frames (0 with the manual clock). */
  fps: number;
  /** GPU milliseconds of a frame (the passes' sum), or null where the timer query is missing. */
  gpuMs: number | null;
  /** GPU milliseconds per pass (sky, sim, boat, sea …), where measured. */
  gpuPassMs: Record<string, number>;
  /** Sea-grid triangles drawn in the last frame. */
  seaTriangles: number;
  /** Live GL objects this instance holds; 0 after destroy(). */
  liveObjects: number;
  /** Drawing-buffer size in pixels. */
  width: number;
  height: number;
}

/**
 * One Wakefield on one canvas: owns the GL context, the world, the simulation, the renderer and
 * the loop. See DESIGN.md for the contract; the README documents it for users.
 */
export class Wakefield {
  readonly ready: Promise<void>;
  readonly options: Readonly<ResolvedOptions>;
  readonly canvas: HTMLCanvasElement;
  /** Whether the model URL came from the options (else the default, found beside the code). */
  private readonly modelGiven: boolean;
  // The GL side, rebuilt from descriptors (options, scene, mesh) when a lost context returns.
  private ctx: GLContext;
  private readonly scene: Scene;
  private renderer!: Renderer;
  private tri!: FullscreenTriangle;
  private sim!: WaterSim;
  private timer!: GpuTimer;
  private mesh: ObjMesh | null = null;
  private readonly loop: Loop;
  /** The last CPU copy of the water, taken every SNAPSHOT_STEPS, for context-loss restore. */
  private snapshot: WaterSnapshot | null = null;
  private lost = false;
  /** Whether the user wants the real-time loop (start/stop); pausing does not change it. */
  private wantRunning = false;
  private hidden = false;
  private offScreen = false;
  private readonly intersection: IntersectionObserver | null;
  private readonly off: (() => void)[] = [];
  private readonly noticeListeners = new Set<(message: string | null) => void>();
  /** Clears a notice that only reports something past (the wake was reset). */
  private noticeTimer: ReturnType<typeof setTimeout> | undefined;
  private noticeShown = false;
  /** The canvas's own inline opacity, put back when a lost context returns. */
  private opacityBeforeLoss = '';
  private readonly boatState = new Boat();
  private readonly prevBoat = { x: 0, z: 0, headingRad: 0 };
  private readonly pose: BoatPose = { x: 0, z: 0, headingRad: 0, rollRad: 0, trimRad: 0, rudder: 0, propellerRad: 0 };
  private readonly cameraState = new Camera();
  /** The heading the chase camera follows: the boat's, eased, so turns sweep rather than snap. */
  private follow = 0;
  private prevFollow = 0;
  private readonly controls: Controls | null;
  private readonly input = createInputState();
  private readonly drive = createDriveState();
  private readonly hud: Hud | null;
  private touch: TouchControls | null = null;
  private hudShownAt = -1;
  private readonly resizeObserver: ResizeObserver | null;
  private readonly statsState: Stats = { frames: 0, simSteps: 0, fps: 0, gpuMs: null, gpuPassMs: {}, seaTriangles: 0, liveObjects: 0, width: 0, height: 0 };
  private sizeDirty = true;
  private fpsFrames = 0;
  private fpsSince = -1;
  private destroyed = false;
  private failure: unknown = null;
  private readonly errorListeners = new Set<(e: unknown) => void>();

  constructor(canvas: HTMLCanvasElement, options?: WakefieldOptions) {
    this.canvas = canvas;
    this.options = resolveOptions(options, () => isSoftwareRenderer(canvas.ownerDocument));
    this.modelGiven = typeof options?.model === 'string';
    this.cameraState.mode = this.options.camera;
    // A canvas keeps the attributes of its first context: on a reused canvas this one is ignored.
    this.ctx = createContext(canvas, { antialias: QUALITY_ANTIALIAS[this.options.quality] });
    this.scene = createScene(this.options.seed);
    this.buildGpu();
    this.sim.reset(this.boatState.x, this.boatState.z);
    this.loop = new Loop({
      step: (n) => this.runSteps(n),
      render: (alpha, frameSeconds) => this.renderFrame(alpha, frameSeconds),
      error: (e) => this.fail(e),
    });
    const host = canvas.parentElement;
    this.controls = this.options.controls ? new Controls(canvas, () => this.cameraState.mode === 'first') : null;
    if (this.controls && host) {
      const showTouch = () => {
        if (!this.touch && !this.destroyed) this.touch = new TouchControls(host, this.controls!.state);
      };
      this.controls.onTouch = showTouch;
      if (globalThis.matchMedia?.('(pointer: coarse)').matches) showTouch();
    }
    this.hud = this.options.hud && host ? new Hud(host) : null;
    this.resizeObserver = typeof ResizeObserver === 'function' ? new ResizeObserver(() => this.handleResize()) : null;
    this.resizeObserver?.observe(canvas);
    const listen = (t: EventTarget, type: string, fn: (e: Event) => void) => {
      t.addEventListener(type, fn);
      this.off.push(() => t.removeEventListener(type, fn));
    };
    listen(canvas, 'webglcontextlost', (e) => this.handleContextLost(e));
    listen(canvas, 'webglcontextrestored', () => this.handleContextRestored());
    // Pausing: nothing runs while the page is hidden or the canvas is scrolled out of view.
    const doc = canvas.ownerDocument;
    listen(doc, 'visibilitychange', () => {
      this.hidden = doc.visibilityState === 'hidden';
      this.updateRunning();
    });
    this.intersection =
      typeof IntersectionObserver === 'function'
        ? new IntersectionObserver((entries) => {
            const last = entries[entries.length - 1];
            if (!last) return;
            this.offScreen = !last.isIntersecting;
            this.updateRunning();
          })
        : null;
    this.intersection?.observe(canvas);
    this.ready = this.init();
    // A rejected ready that nobody awaits must not surface as an unhandled rejection: the
    // failure is also reported through onError.
    this.ready.catch(() => undefined);
  }

  private async init(): Promise<void> {
    // A model given is relative to the page, as any URL on it is. The default one ships beside
    // the library (dist/models/ next to dist/wakefield.js), so there it is found relative to
    // the library's own file wherever a site serves it; the page keeps it beside index.html.
    const base = __WAKEFIELD_LIBRARY__ && !this.modelGiven ? import.meta.url : this.canvas.ownerDocument.baseURI;
    const url = new URL(this.options.model, base).href;
    let mesh: ObjMesh;
    try {
      // A download that takes over a second says how far it has come, until it ends.
      mesh = await loadObj(url, { onProgress: progressNotice((message) => this.notice(message)) });
    } catch (e) {
      this.fail(e);
      throw e;
    }
    if (this.destroyed) return;
    this.mesh = mesh;
    // Lost while the model loaded: the restore makes its GPU side and draws the first frame.
    if (!this.lost) {
      this.useMesh(mesh);
      this.renderFrame(1, 0);
    }
    if (this.options.clock === 'realtime') this.start();
  }

  /** Makes every GL object from its descriptor: at start-up and when a lost context returns. */
  private buildGpu(): void {
    this.timer = new GpuTimer(this.ctx);
    this.tri = new FullscreenTriangle(this.ctx);
    this.sim = new WaterSim(this.ctx, defaultSimParams(this.options.simSize), this.tri);
    this.renderer = new Renderer(this.ctx, this.scene, this.options, this.timer, this.sim, this.tri);
  }

  private disposeGpu(): void {
    this.timer.dispose();
    this.renderer.dispose();
    this.sim.dispose();
    this.tri.dispose();
  }

  /** The boat's mesh: its GPU side, the hull footprint the water feels, and what it lacks. */
  private useMesh(mesh: ObjMesh): void {
    const { parts } = this.renderer.setBoatMesh(mesh);
    this.sim.hull = hullFromBounds(parts.hullBounds);
    const lacking = missingPartsNotice(mesh.name, parts);
    if (lacking) this.notice(lacking, NOTICE_FADE_MS);
  }

  private handleContextLost(e: Event): void {
    // Without preventDefault the browser never hands the context back.
    e.preventDefault();
    this.lost = true;
    // Every handle died with the context: settle the books now (deleting on a lost context
    // does nothing), and make everything again from descriptors on restore.
    this.disposeGpu();
    this.updateRunning();
    // A lost canvas shows the browser's broken-image mark on white: show the host's own
    // background behind the notice instead (opacity, not visibility: the canvas keeps its
    // layout and its focus, so the keys still reach it after the restore).
    this.opacityBeforeLoss = this.canvas.style.opacity;
    this.canvas.style.opacity = '0';
    this.notice('The graphics context was lost (the GPU was reset or is busy). Waiting for the browser to restore it…');
  }

  private handleContextRestored(): void {
    if (this.destroyed) return;
    // All is made again from descriptors, and the water from its last CPU copy.
    try {
      this.ctx = { gl: this.ctx.gl, caps: probeCapabilities(this.ctx.gl), resources: this.ctx.resources };
      this.buildGpu();
      if (this.mesh) this.useMesh(this.mesh);
      this.lost = false;
      this.canvas.style.opacity = this.opacityBeforeLoss;
      const snap = this.snapshot;
      if (snap && snap.size === this.sim.params.size) {
        this.sim.restore(snap);
        this.notice(null);
      } else {
        this.sim.reset(this.boatState.x, this.boatState.z);
        this.notice('The graphics context was restored; the wake was reset.', NOTICE_FADE_MS);
      }
      this.renderFrame(1, 0);
      this.updateRunning();
    } catch (err) {
      this.canvas.style.opacity = this.opacityBeforeLoss;
      this.notice(null);
      this.fail(err);
    }
  }

  /** Starts the real-time loop (the default unless clock is 'manual'). */
  start(): void {
    if (this.destroyed || this.failure) return;
    this.wantRunning = true;
    this.updateRunning();
  }

  stop(): void {
    this.wantRunning = false;
    this.updateRunning();
  }

  /** Whether the real-time loop is wanted but paused (page hidden, off-screen, context lost). */
  get paused(): boolean {
    return this.wantRunning && !this.loop.running;
  }

  private updateRunning(): void {
    const run = this.wantRunning && !this.hidden && !this.offScreen && !this.lost && !this.failure && !this.destroyed;
    // Loop.start() counts no time for its first frame, so a resume never jumps.
    if (run) this.loop.start();
    else this.loop.stop();
  }

  /** Listens for notices (context lost, wake reset); null clears the last one. */
  onNotice(listener: (message: string | null) => void): () => void {
    this.noticeListeners.add(listener);
    return () => this.noticeListeners.delete(listener);
  }

  /** Tells the listeners; with `clearAfterMs`, clears the notice again after that long. */
  private notice(message: string | null, clearAfterMs?: number): void {
    clearTimeout(this.noticeTimer);
    this.noticeTimer = undefined;
    this.noticeShown = message !== null;
    for (const l of this.noticeListeners) l(message);
    if (message && clearAfterMs !== undefined) this.noticeTimer = setTimeout(() => this.notice(null), clearAfterMs);
  }

  get running(): boolean {
    return this.loop.running;
  }

  /** Runs exactly `frames` fixed 1/60 s steps, then renders once. Works while stopped. */
  step(frames = 1): void {
    if (this.destroyed) throw new Error('step(): this Wakefield was destroyed.');
    if (!Number.isInteger(frames) || frames < 0 || frames > 100000) {
      throw new RangeError(`step(frames): frames must be an integer from 0 to 100000 (got ${String(frames)}).`);
    }
    this.runSteps(frames);
    this.renderFrame(1, frames * STEP_SECONDS);
  }

  /** Whether the GL context is lost (nothing is drawn until the browser restores it). */
  get contextLost(): boolean {
    return this.lost;
  }

  get boat(): BoatState {
    return this.boatState.public();
  }

  setBoat(state: Partial<BoatState>): void {
    this.boatState.set(state);
    if (state.rudder !== undefined) this.drive.rudderHeld = false;
    // A teleport is not motion: the interpolated pose starts at the new place.
    this.prevBoat.x = this.boatState.x;
    this.prevBoat.z = this.boatState.z;
    this.prevBoat.headingRad = this.boatState.headingRad;
    this.follow = this.prevFollow = this.boatState.headingRad;
  }

  get camera(): CameraState {
    return this.cameraState.public();
  }

  setCamera(state: Partial<CameraState>): void {
    this.cameraState.set(state);
    // A camera placed by code stays where it was put: no easing back, no lag to catch up.
    this.drive.easeBack = false;
    this.follow = this.prevFollow = this.boatState.headingRad;
  }

  /** A CPU copy of the water (read back from the GPU: for tests and tools, not per frame). */
  readWater(): WaterSnapshot {
    if (this.destroyed) throw new Error('readWater(): this Wakefield was destroyed.');
    if (this.lost) {
      if (this.snapshot) return { ...this.snapshot, height: this.snapshot.height.slice(), velocity: this.snapshot.velocity.slice(), spray: this.snapshot.spray.slice() };
      throw new WakefieldError('contextlost', 'readWater(): the graphics context is lost and no copy of the water was taken yet.');
    }
    return this.sim.read();
  }

  /**
   * Puts the water back from a `readWater()` copy of the same size and cell size (from this
   * instance or another one): the domain goes where the copy was, so set the boat back too.
   * It is how `<wake-field>` keeps its wake across a rebuild. A copy that does not fit, or holds
   * a value that is not finite, is refused with a TypeError and the water stays as it was.
   */
  writeWater(water: WaterSnapshot): void {
    if (this.destroyed) throw new Error('writeWater(): this Wakefield was destroyed.');
    const { size, cellSizeM } = this.sim.params;
    if (!water || typeof water !== 'object') throw new TypeError('writeWater: expected a copy from readWater().');
    if (water.size !== size || water.cellSizeM !== cellSizeM) {
      throw new TypeError(`writeWater: the copy is ${String(water.size)}² cells of ${String(water.cellSizeM)} m; this water is ${size}² cells of ${cellSizeM} m.`);
    }
    if (!Number.isFinite(water.originX) || !Number.isFinite(water.originZ)) throw new TypeError('writeWater: originX and originZ must be finite numbers.');
    for (const name of ['height', 'velocity', 'spray'] as const) {
      const a = water[name];
      if (!(a instanceof Float32Array) || a.length !== size * size) throw new TypeError(`writeWater: ${name} must be a Float32Array of ${size * size} values.`);
      for (let k = 0; k < a.length; k++) {
        if (!Number.isFinite(a[k])) throw new TypeError(`writeWater: ${name}[${k}] is ${a[k]}, not a finite number.`);
      }
    }
    const copy: WaterSnapshot = { ...water, height: water.height.slice(), velocity: water.velocity.slice(), spray: water.spray.slice() };
    // Kept as the CPU copy too, so a context loss right after puts this water back.
    this.snapshot = copy;
    if (this.lost) return;
    this.sim.restore(copy);
    // Before `ready` the first frame is still to come; after it, show the water now.
    if (this.mesh) this.renderFrame(1, 0);
  }

  get stats(): Stats {
    const s = this.statsState;
    s.liveObjects = this.ctx.resources.live();
    s.seaTriangles = this.renderer.sea.selection.triangles;
    s.gpuPassMs = this.timer.all();
    const passes = Object.values(s.gpuPassMs);
    s.gpuMs = passes.length ? passes.reduce((a, b) => a + b, 0) : null;
    return { ...s, gpuPassMs: { ...s.gpuPassMs } };
  }

  /** Listens for failures that happen after start-up (inside the loop). */
  onError(listener: (e: unknown) => void): () => void {
    this.errorListeners.add(listener);
    return () => this.errorListeners.delete(listener);
  }

  /** Frees every GL object, listener, observer and timer this instance made. Idempotent. */
  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    this.loop.stop();
    this.resizeObserver?.disconnect();
    this.intersection?.disconnect();
    for (const f of this.off) f();
    this.off.length = 0;
    // A notice still showing goes with the instance (listeners may own the element showing it).
    if (this.noticeShown) this.notice(null);
    clearTimeout(this.noticeTimer);
    if (this.lost) this.canvas.style.opacity = this.opacityBeforeLoss;
    this.noticeListeners.clear();
    this.controls?.dispose();
    this.touch?.dispose();
    this.hud?.dispose();
    this.disposeGpu();
    this.errorListeners.clear();
  }

  private runSteps(n: number): void {
    const boat = this.boatState;
    const input = this.controls ? this.controls.state : this.input;
    for (let i = 0; i < n; i++) {
      applyInput(input, boat, this.cameraState, this.drive, STEP_SECONDS);
      this.prevBoat.x = boat.x;
      this.prevBoat.z = boat.z;
      this.prevBoat.headingRad = boat.headingRad;
      boat.step(STEP_SECONDS);
      this.statsState.simSteps++;
      this.prevFollow = this.follow;
      this.follow = wrapAngle(this.follow + wrapAngle(boat.headingRad - this.follow) * (1 - Math.exp(-3 * STEP_SECONDS)));
      if (this.lost) continue;
      this.timer.begin('sim');
      this.sim.step(boat.x, boat.z, boat.headingRad, this.prevBoat.x, this.prevBoat.z, this.prevBoat.headingRad);
      this.timer.end();
      // Cheap insurance against context loss: a CPU copy every few seconds of sim time.
      // The arrays are reused, so the loop allocates nothing for it.
      if (this.statsState.simSteps % SNAPSHOT_STEPS === 0) this.snapshot = this.sim.read(this.snapshot ?? undefined);
    }
  }

  private handleResize(): void {
    this.sizeDirty = true;
    // A stopped instance (manual clock, or stop()) draws the new size at once, so a screenshot
    // taken after a resize shows the scene, not its last frame stretched. No step is run.
    if (this.wantRunning || !this.mesh || this.failure || this.destroyed || this.lost) return;
    try {
      this.renderFrame(1, 0);
    } catch (e) {
      this.fail(e);
    }
  }

  private applySize(): void {
    if (!this.sizeDirty) return;
    this.sizeDirty = false;
    const dpr = Math.min(globalThis.devicePixelRatio || 1, MAX_PIXEL_RATIO);
    const scale = QUALITY_RENDER_SCALE[this.options.quality];
    const w = Math.max(1, Math.round(this.canvas.clientWidth * dpr * scale));
    const h = Math.max(1, Math.round(this.canvas.clientHeight * dpr * scale));
    if (this.canvas.width !== w) this.canvas.width = w;
    if (this.canvas.height !== h) this.canvas.height = h;
    this.statsState.width = w;
    this.statsState.height = h;
  }

  private renderFrame(alpha: number, _frameSeconds: number): void {
    if (this.destroyed || this.lost) return;
    this.applySize();
    const s0 = this.statsState;
    const b = this.boatState;
    const p = this.prevBoat;
    const x = p.x + (b.x - p.x) * alpha;
    const z = p.z + (b.z - p.z) * alpha;
    const dh = wrapAngle(b.headingRad - p.headingRad);
    const pose = this.pose;
    pose.x = x;
    pose.z = z;
    pose.headingRad = p.headingRad + dh * alpha;
    pose.rollRad = b.rollRad;
    pose.trimRad = b.trimRad;
    pose.rudder = b.rudder;
    pose.propellerRad = b.propellerRad;
    const follow = this.prevFollow + wrapAngle(this.follow - this.prevFollow) * alpha;
    this.timer.poll();
    this.renderer.render(this.canvas.width, this.canvas.height, this.cameraState, pose, follow, this.statsState.simSteps * STEP_SECONDS);
    if (this.hud) {
      while (this.drive.helpToggles > 0) {
        this.hud.toggleHelp();
        this.drive.helpToggles--;
      }
      const now = performance.now();
      // A few times a second is all a read-out needs; manual-clock frames always update.
      if (this.options.clock === 'manual' || now - this.hudShownAt > 200) {
        this.hudShownAt = now;
        this.hud.update({ speedMps: b.speedMps, throttle: b.throttle, headingRad: b.headingRad, camera: this.cameraState.mode, fps: s0.fps });
      }
    }
    this.touch?.showThrottle(b.throttle);
    const s = this.statsState;
    s.frames++;
    if (this.options.clock === 'realtime') {
      const now = performance.now();
      if (this.fpsSince < 0) this.fpsSince = now;
      this.fpsFrames++;
      if (now - this.fpsSince >= 1000) {
        s.fps = (this.fpsFrames * 1000) / (now - this.fpsSince);
        this.fpsFrames = 0;
        this.fpsSince = now;
      }
    }
  }

  private fail(e: unknown): void {
    this.failure = e;
    for (const l of this.errorListeners) l(e);
  }
}

/** Creates a Wakefield on a canvas. Throws OptionError/UnsupportedError at once; `ready` rejects for later failures. */
export function createWakefield(canvas: HTMLCanvasElement, options?: WakefieldOptions): Wakefield {
  return new Wakefield(canvas, options);
}
