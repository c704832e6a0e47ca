import { isSoftwareRenderer } from './gl/context.ts';
import { GpuBundle } from './gpu.ts';
import { createInputState } from './input/input-state.ts';
import { Listeners, NOTICE_FADE_MS, Notices } from './listeners.ts';
import { SLOW_MS } from './governor.ts';
import { FpsMeter, Loop, MAX_STEPS_PER_CALL, STEP_SECONDS } from './loop.ts';
import { loadBoatModel, modelUrl } from './model/boat-model.ts';
import { progressNotice } from './model/load.ts';
import { AUTO_MIN_SIM_SIZE, resolveOptions, type ResolvedOptions } from './options.ts';
import type { BoatInput, BoatState, CameraState, Stats, WakefieldOptions, WaterSnapshot } from './types.ts';
import { DomBindings } from './ui/bindings.ts';
import { canvasArg, stepCount } from './validate.ts';
import { createScene } from './world/scene.ts';
import { createBoatPose, World, type WaterSampler } from './world/world.ts';
import { WindSea } from './sea/wind-sea.ts';
import { geoWavelengthM } from './render/sea.ts';
import { coordinateArg } from './validate.ts';

/** How often (real-time seconds) 'auto' judges the sim's size, and for how long from the start. */
const AUTO_JUDGE_S = 3;
const AUTO_WINDOW_S = 12;

/**
 * One Wakefield on one canvas: the public API (docs/architecture.md has the contract), wiring
 * the world (boat, camera, controls), the GPU bundle (sim and renderer), the page bindings and
 * the loop. Each of those is a room of its own; this file only connects them.
 */
export class Wakefield {
  readonly ready: Promise<void>;
  /** The options resolved; 'auto' may halve simSize after the first real-time frames. */
  get options(): Readonly<ResolvedOptions> {
    return this.resolved;
  }
  private resolved: ResolvedOptions;
  /** Real-time seconds since 'auto' last judged the sim's size (AUTO_JUDGE_S), and in all. */
  private autoJudgeS = 0;
  private autoRunS = 0;
  readonly canvas: HTMLCanvasElement;
  private readonly world = new World();
  private readonly gpu: GpuBundle;
  private readonly dom: DomBindings;
  private readonly loop: Loop;
  private readonly input = createInputState();
  private readonly pose = createBoatPose();
  private readonly notices = new Notices();
  private readonly errors = new Listeners<unknown>();
  private readonly statsState: Stats = { frames: 0, simSteps: 0, fps: 0, stepsLastFrame: 0, slowed: false, timeScale: 1, renderScale: 1, gpuMs: null, gpuPassMs: {}, seaTriangles: 0, liveObjects: 0, width: 0, height: 0 };
  /** Whether the user wants the real-time loop (start/stop); pausing does not change it. */
  private wantRunning = false;
  private readonly fps = new FpsMeter();
  /** What the HUD is told of the loop's policy (src/governor.ts), reused each frame. */
  private readonly slowState = { timeScale: 1, slowed: false };
  private destroyed = false;
  /** Aborted by destroy(): cancels a model still being fetched or read. */
  private readonly modelRead = new AbortController();
  private failure: unknown = null;
  /** The open sea's waves (CPU fields; the GPU draws the same numbers). */
  private readonly windSea: WindSea;
  /** The water under the hull for the step being run: wind sea at its end, plus the wake. */
  private stepTimeS = 0;
  private readonly sampleWater: WaterSampler = (xs, zs, n, out) => {
    const sea = this.windSea;
    if (sea.active) {
      sea.update(this.stepTimeS);
      for (let i = 0; i < n; i++) out[i] = sea.heightAt(xs[i]!, zs[i]!);
    } else out.fill(0, 0, n);
    this.gpu.addWakeUnderHull(n, out);
  };

  constructor(canvas: HTMLCanvasElement, options?: WakefieldOptions) {
    this.canvas = canvasArg(canvas);
    this.resolved = resolveOptions(options, () => isSoftwareRenderer(canvas.ownerDocument));
    this.world.camera.mode = this.options.camera;
    this.windSea = new WindSea({ windMps: this.options.wind, windFromDeg: this.options.windFromDeg, seed: this.options.seed, geoWavelengthM: geoWavelengthM(this.options.profile) });
    this.gpu = new GpuBundle(canvas, this.options, createScene(this.options.seed), this.notices, this.windSea, this.world.boat.x, this.world.boat.z);
    this.loop = new Loop({ step: (n) => this.runSteps(n), render: (alpha, frameSeconds) => this.realtimeFrame(alpha, frameSeconds), rescale: (scale) => this.gpu.setRenderScale(scale), error: (e) => this.fail(e) });
    this.dom = new DomBindings(canvas, this.options, () => this.world.camera.mode === 'first', {
      resized: () => this.handleResize(),
      visibility: () => this.updateRunning(),
      contextLost: (e) => this.handleContextLost(e),
      contextRestored: () => this.handleContextRestored(),
    });
    this.ready = this.init(typeof options?.model === 'string');
    // Unawaited, a rejected ready must not be an unhandled rejection: onError reports it too.
    this.ready.catch(() => undefined);
  }

  private async init(modelGiven: boolean): Promise<void> {
    const url = modelUrl(this.options.model, modelGiven, this.canvas.ownerDocument);
    try {
      // A download that takes over a second says how far it has come, until it ends; neither
      // it nor the parts notice may hide or clear the notice of a lost context.
      const model = await loadBoatModel(url, progressNotice((message) => this.gpu.lost || this.notices.show(message)), this.modelRead.signal);
      // A canvas whose context an earlier Wakefield gave back: ready waits for its return.
      await this.gpu.arrived;
      if (this.destroyed) return;
      this.gpu.useMesh(model.mesh, model.hull);
      this.world.boat.setHull(model.hull);
      if (model.lacking && !this.gpu.lost) this.notices.show(model.lacking, NOTICE_FADE_MS);
    } catch (e) {
      if (this.destroyed) return;
      this.fail(e);
      throw e;
    }
    // Lost while the model loaded: the restore draws the first frame.
    if (!this.gpu.lost) this.renderFrame(1);
    if (this.options.clock === 'realtime' && this.resolved.autoSim) {
      try {
        this.chooseSimSize();
      } catch (e) {
        this.fail(e);
        throw e;
      }
    }
    if (this.options.clock === 'realtime') this.start();
  }

  private handleContextLost(e: Event): void {
    // Without preventDefault the browser never hands the context back.
    e.preventDefault();
    if (!this.gpu.lose()) return;
    this.updateRunning();
    this.dom.showLost(true);
  }

  private handleContextRestored(): void {
    if (this.destroyed) return;
    this.dom.showLost(false);
    try {
      this.gpu.restore(this.world.boat.x, this.world.boat.z);
      if (this.gpu.hasMesh) this.renderFrame(1);
      this.updateRunning();
    } catch (err) {
      this.notices.show(null);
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

  get running(): boolean {
    return this.loop.running;
  }

  /** Whether the real-time loop is wanted but paused (page hidden, off-screen, context lost). */
  get paused(): boolean {
    return this.wantRunning && !this.loop.running;
  }

  /** Whether the GL context is lost (nothing is drawn until the browser restores it). */
  get contextLost(): boolean {
    return this.gpu.lost;
  }

  private updateRunning(): void {
    const run = this.wantRunning && !this.dom.hidden && !this.dom.offScreen && !this.gpu.lost && !this.failure && !this.destroyed;
    // Loop.start() counts no time for its first frame, so a resume never jumps.
    if (run) this.loop.start();
    else this.loop.stop();
  }

  /** Runs exactly `frames` fixed 1/60 s steps (at most MAX_STEPS_PER_CALL), then renders once. */
  step(frames = 1): void {
    this.alive('step()');
    this.runSteps(stepCount(frames, MAX_STEPS_PER_CALL));
    this.renderFrame(1);
  }

  get boat(): BoatState {
    return this.world.boat.public();
  }

  /**
   * Sets any of the boat's fields, all or none (RangeError/TypeError naming the field);
   * heaveM, pitchRad and rollRad are the water's and are refused.
   */
  setBoat(state: BoatInput): void {
    this.world.setBoat(state);
  }

  get camera(): CameraState {
    return this.world.camera.public();
  }

  /** Sets any of the camera's fields, all or none (RangeError/TypeError naming the field). */
  setCamera(state: Partial<CameraState>): void {
    this.world.setCamera(state);
  }

  /** A CPU copy of the water (read back from the GPU: for tests and tools, not per frame). */
  readWater(): WaterSnapshot {
    this.alive('readWater()');
    return this.gpu.readWater();
  }

  /**
   * Puts the water back from a `readWater()` copy of the same size and cell size (from this
   * instance or another one): the domain goes where the copy was, so set the boat back too.
   * It is how `<wake-field>` keeps its wake across a rebuild. A copy that does not fit or holds
   * a value that is not finite is refused with a TypeError, one outside SNAPSHOT_RANGES with a
   * RangeError, and the water stays as it was.
   */
  writeWater(water: WaterSnapshot): void {
    this.alive('writeWater()');
    this.gpu.writeWater(water);
    // Before `ready` the first frame is still to come; after it, show the water now.
    if (this.gpu.hasMesh && !this.gpu.lost) this.renderFrame(1);
  }

  /**
   * The sea's surface height (m) at world (x, z) now: the wind sea as drawn (from its CPU
   * fields) plus the wake (sampled from the simulation, waiting for the GPU: for tests, tools
   * and a few points a frame, not thousands).
   * @throws {TypeError} for a coordinate that is not a finite number.
   */
  seaHeightAt(x: number, z: number): number {
    this.alive('seaHeightAt()');
    coordinateArg('seaHeightAt', 'x', x);
    coordinateArg('seaHeightAt', 'z', z);
    this.windSea.update(this.statsState.simSteps * STEP_SECONDS);
    return this.windSea.heightAt(x, z) + this.gpu.wakeAt(x, z);
  }

  get stats(): Stats {
    const s = this.gpu.fillStats(this.statsState);
    s.stepsLastFrame = this.loop.clock.lastSteps;
    s.timeScale = this.loop.running ? this.loop.governor.timeScale : 1;
    s.slowed = this.loop.clock.slowed || s.timeScale < 1;
    return { ...s, gpuPassMs: { ...s.gpuPassMs } };
  }

  /** Listens for notices (context lost, wake reset); null clears the last one. */
  onNotice(listener: (message: string | null) => void): () => void {
    return this.notices.on(listener);
  }

  /** Listens for failures that happen after start-up (inside the loop). */
  onError(listener: (e: unknown) => void): () => void {
    return this.errors.on(listener);
  }

  /** Frees every GL object, listener, observer and timer this instance made. Idempotent. */
  destroy(): void {
    if (this.destroyed) return;
    this.destroyed = true;
    this.modelRead.abort();
    this.loop.stop();
    this.dom.dispose();
    this.notices.dispose();
    this.gpu.release();
    this.errors.clear();
  }

  private alive(call: string): void {
    if (this.destroyed) throw new Error(`${call}: this Wakefield was destroyed.`);
  }

  private runSteps(n: number): void {
    const { world, gpu } = this;
    const input = this.dom.controls ? this.dom.controls.state : this.input;
    const probes = world.boat.probeX.length;
    if (n > 0) gpu.takeHullSample(probes, this.options.clock === 'manual');
    for (let i = 0; i < n; i++) {
      this.stepTimeS = (this.statsState.simSteps + 1) * STEP_SECONDS;
      // The wake's step needs only where the boat went, so it is sent to the GPU before the
      // boat rides: the wind sea's fields under the hull are made on the CPU while the GPU runs
      // it, the same numbers as in the other order (docs/performance.md, "The drawn wake, and
      // the wind sea's CPU work beside the sim").
      world.move(input, STEP_SECONDS);
      if (!gpu.lost) gpu.step(world.boat.x, world.boat.z, world.boat.headingRad, world.prev);
      world.ride(STEP_SECONDS, this.sampleWater);
      this.statsState.simSteps++;
    }
    if (n > 0) {
      // The wake under the hull where it is now, for the next batch (without waiting).
      world.boat.placeProbes();
      gpu.sampleHull(world.boat.probeX, world.boat.probeZ, probes);
      gpu.afterSteps(this.statsState.simSteps);
    }
  }

  private handleResize(): void {
    this.gpu.resized();
    // Stopped (manual clock, stop()): draw the new size now, not the last frame stretched.
    if (this.wantRunning || !this.gpu.hasMesh || this.failure || this.destroyed || this.gpu.lost) return;
    try {
      this.renderFrame(1);
    } catch (e) {
      this.fail(e);
    }
  }

  /**
   * Quality 'auto' measured before the first real-time frame (issue 16): the sim's steps are
   * timed here, after their shaders compiled, and the size kept is the largest whose two steps
   * (what a 30 fps frame runs) take at most half of the frame's time. A software renderer
   * starts from AUTO_MIN_SIM_SIZE and tries the profile's size only where the measure says it
   * fits (a sim twice the size is about 4.5 times the work); a GPU starts from the profile's
   * size and halves it while it does not fit. Every size tried compiles its shaders now, while
   * the page still says it is loading: in software rendering that takes seconds, and done in
   * the drive it froze the picture (judgeAuto still steps down later if the frames say so).
   */
  private chooseSimSize(): void {
    const { boat } = this.world;
    const fits = (msPerStep: number): boolean => 2 * msPerStep <= SLOW_MS / 2;
    const resize = (size: number): void => {
      this.gpu.resizeSim(size, boat.x, boat.z);
      this.resolved = { ...this.resolved, simSize: size, autoSim: size / 2 >= AUTO_MIN_SIM_SIZE };
    };
    const full = this.resolved.simSize;
    if (isSoftwareRenderer(this.canvas.ownerDocument) && full > AUTO_MIN_SIM_SIZE) {
      resize(AUTO_MIN_SIM_SIZE);
      const ms = this.gpu.measureStep(boat.x, boat.z, boat.headingRad);
      let size = AUTO_MIN_SIM_SIZE;
      let predicted = ms;
      while (size < full && fits(predicted * 4.5)) {
        size *= 2;
        predicted *= 4.5;
      }
      if (size === AUTO_MIN_SIM_SIZE) return;
      resize(size);
    }
    for (;;) {
      const ms = this.gpu.measureStep(boat.x, boat.z, boat.headingRad);
      const size = this.resolved.simSize / 2;
      if (fits(ms) || size < AUTO_MIN_SIM_SIZE || this.gpu.lost) return;
      resize(size);
    }
  }

  private realtimeFrame(alpha: number, frameSeconds: number): void {
    this.renderFrame(alpha);
    if (this.resolved.autoSim) this.judgeAuto(frameSeconds);
  }

  /**
   * Quality 'auto' measured (issue 16): every AUTO_JUDGE_S of real-time frames within the first
   * AUTO_WINDOW_S, if the governor had to slow the simulation below half of real time (the
   * render scale is given up first, so it is at its floor), the machine cannot run this sim:
   * it is halved (the water calm again, early in the drive), down to AUTO_MIN_SIM_SIZE. Later
   * slowness is a busy machine, not this one, and the governor alone answers it.
   */
  private judgeAuto(frameSeconds: number): void {
    this.autoJudgeS += frameSeconds;
    this.autoRunS += frameSeconds;
    if (this.autoRunS > AUTO_WINDOW_S) {
      this.resolved = { ...this.resolved, autoSim: false };
      return;
    }
    if (this.autoJudgeS < AUTO_JUDGE_S) return;
    this.autoJudgeS = 0;
    const size = this.resolved.simSize / 2;
    if (this.loop.governor.timeScale >= 0.5 || size < AUTO_MIN_SIM_SIZE || this.gpu.lost) return;
    this.gpu.resizeSim(size, this.world.boat.x, this.world.boat.z);
    this.resolved = { ...this.resolved, simSize: size, autoSim: size / 2 >= AUTO_MIN_SIM_SIZE };
  }

  private renderFrame(alpha: number): void {
    if (this.destroyed || this.gpu.lost) return;
    const { world, statsState: s } = this;
    const follow = world.pose(alpha, this.pose);
    // The whole sea for the picture; the steps only made what the boat reads.
    this.windSea.update(s.simSteps * STEP_SECONDS, true);
    this.gpu.render(world.camera, this.pose, follow, s.simSteps * STEP_SECONDS);
    const manual = this.options.clock === 'manual';
    this.slowState.timeScale = this.loop.running ? this.loop.governor.timeScale : 1;
    this.slowState.slowed = this.loop.running && (this.loop.clock.slowed || this.slowState.timeScale < 1);
    this.dom.frame(world.boat, world.camera.mode, s.fps, world.drive.helpToggles, manual, this.slowState);
    world.drive.helpToggles = 0;
    s.frames++;
    if (!manual) s.fps = this.fps.frame(performance.now());
  }

  private fail(e: unknown): void {
    this.failure = e;
    this.errors.emit(e);
  }
}

/** Creates a Wakefield on a canvas. Throws OptionError/UnsupportedError at once; `ready` rejects for later failures. */
export function createWakefield(canvas: HTMLCanvasElement, options?: WakefieldOptions): Wakefield {
  return new Wakefield(canvas, options);
}
