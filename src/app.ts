import { AutoSimSize } from './auto-size.ts';
import { FrameScript } from './frame.ts';
import { isSoftwareRenderer } from './gl/context.ts';
import { GpuBundle } from './gpu.ts';
import { createInputState } from './input/input-state.ts';
import { Listeners, NOTICE_FADE_MS, Notices } from './listeners.ts';
import { Loop, MAX_STEPS_PER_CALL, STEP_SECONDS } from './loop.ts';
import { loadBoatModel, modelUrl } from './model/boat-model.ts';
import { progressNotice } from './model/load.ts';
import { resolveOptions, type ResolvedOptions } from './options.ts';
import type { BoatInput, BoatState, CameraState, SoundControl, Stats, WakefieldOptions, WaterSnapshot } from './types.ts';
import { DomBindings } from './ui/bindings.ts';
import { canvasArg, coordinateArg, numberIn, stepCount, type Range } from './validate.ts';
import { createScene } from './world/scene.ts';
import { World } from './world/world.ts';

/**
 * What `setTime` takes: from the start to about eleven days, where the clock's float32 copy on
 * the GPU still resolves a sixteenth of a second.
 */
export const TIME_RANGE: Range = { min: 0, max: 1e6, unit: 's' };

/**
 * One Wakefield on one canvas: the public API (docs/architecture.md has the contract), wiring
 * the world (boat, camera, controls), the GPU bundle (sim and renderer), the page bindings and
 * the loop. Each of those is a room of its own; this file only connects them.
 */
export class Wakefield {
  readonly ready: Promise<void>;
  /** The options resolved; 'auto' may halve simSize after the first real-time frames. */
  get options(): Readonly<ResolvedOptions> { return this.resolved; }
  private resolved: ResolvedOptions;
  readonly canvas: HTMLCanvasElement;
  private readonly world = new World();
  private readonly gpu: GpuBundle;
  private readonly dom: DomBindings;
  private readonly loop: Loop;
  private readonly input = createInputState();
  private readonly script: FrameScript;
  private readonly autoSize: AutoSimSize;
  private readonly notices = new Notices();
  private readonly errors = new Listeners<unknown>();
  /** Whether the user wants the real-time loop (start/stop); pausing does not change it. */
  private wantRunning = false;
  private destroyed = false;
  /** Aborted by destroy(): cancels a model still being fetched or read. */
  private readonly modelRead = new AbortController();
  private failure: unknown = null;

  constructor(canvas: HTMLCanvasElement, options?: WakefieldOptions) {
    this.canvas = canvasArg(canvas);
    this.resolved = resolveOptions(options, () => isSoftwareRenderer(canvas.ownerDocument));
    this.world.camera.mode = this.options.camera;
    this.gpu = new GpuBundle(canvas, this.options, createScene(this.options.seed), this.notices, this.world.boat.x, this.world.boat.z);
    this.autoSize = new AutoSimSize(this.gpu);
    this.loop = new Loop({ frame: (steps, alpha, frameSeconds) => this.realtimeFrame(steps, alpha, frameSeconds), rescale: (scale) => this.gpu.setRenderScale(scale), error: (e) => this.fail(e) });
    const page = { resized: () => this.handleResize(), visibility: () => this.updateRunning(), contextLost: (e: Event) => this.handleContextLost(e), contextRestored: () => this.handleContextRestored() };
    this.dom = new DomBindings(canvas, this.options, () => this.world.camera.mode === 'first', page);
    this.script = new FrameScript(this.world, this.gpu, this.dom, this.loop);
    this.ready = this.init(typeof options?.model === 'string');
    // Unawaited, a rejected ready must not be an unhandled rejection: onError reports it too.
    this.ready.catch(() => undefined);
  }

  private async init(modelGiven: boolean): Promise<void> {
    const url = modelUrl(this.options.model, modelGiven, this.canvas.ownerDocument);
    try {
      // Progress shows after a second; neither it nor the parts notice hides a lost context's.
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
    if (!this.gpu.lost) this.frame(0, 1);
    if (this.options.clock !== 'realtime') return;
    try {
      if (this.resolved.autoSim) this.resolved = this.autoSize.choose(this.resolved, this.world.boat, isSoftwareRenderer(this.canvas.ownerDocument));
    } catch (e) {
      this.fail(e);
      throw e;
    }
    this.start();
  }

  private handleContextLost(e: Event): void {
    if (!this.gpu.lose(e)) return;
    this.updateRunning();
    this.dom.showLost(true);
  }

  private handleContextRestored(): void {
    if (this.destroyed) return;
    this.dom.showLost(false);
    try {
      this.gpu.restore(this.world.boat.x, this.world.boat.z);
      if (this.gpu.hasMesh) this.frame(0, 1);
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
    this.loop.runIf(this.wantRunning && !this.dom.hidden && !this.dom.offScreen && !this.gpu.lost && !this.failure && !this.destroyed);
    // Under the real-time clock the sound follows the loop; under the manual one, the caller's steps.
    this.dom.sound.setPaused(this.options.clock === 'realtime' && !this.loop.running);
  }

  /** Runs exactly `frames` fixed 1/60 s steps (at most MAX_STEPS_PER_CALL), then renders once. */
  step(frames = 1): void {
    this.alive('step()');
    this.frame(stepCount(frames, MAX_STEPS_PER_CALL), 1);
  }

  get boat(): BoatState { return this.world.boat.public(); }

  /** Sets any of the boat's fields, all or none (RangeError/TypeError naming the field); heaveM, pitchRad and rollRad are ignored. */
  setBoat(state: BoatInput): void {
    this.world.setBoat(state);
  }

  /** The engine and water sound: `on` turns it on or off (the `sound` option) at any time. */
  get sound(): SoundControl { return this.dom.sound; }

  get camera(): CameraState { return this.world.camera.public(); }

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
   * Puts the water back from a `readWater()` copy of the same size and cell size, where the copy
   * was (set the boat back too). One that does not fit or holds a value that is not finite is a
   * TypeError, one outside SNAPSHOT_RANGES a RangeError; the water then stays as it was.
   */
  writeWater(water: WaterSnapshot): void {
    this.alive('writeWater()');
    this.gpu.writeWater(water);
    // Before `ready` the first frame is still to come; after it, show the water now.
    if (this.gpu.hasMesh && !this.gpu.lost) this.frame(0, 1);
  }

  /**
   * The sea's surface height (m) at world (x, z) now, as drawn: wind sea plus wake (waiting for
   * the GPU: for tests, tools and a few points a frame). A TypeError for a non-finite coordinate.
   */
  seaHeightAt(x: number, z: number): number {
    this.alive('seaHeightAt()');
    coordinateArg('seaHeightAt', 'x', x);
    coordinateArg('seaHeightAt', 'z', z);
    return this.gpu.water.heightAt(x, z, this.timeS);
  }

  /** The simulated time (s): the clock of the wind sea and the spray, from 0 at the start. */
  get timeS(): number {
    return this.script.clockSteps * STEP_SECONDS;
  }

  /**
   * Puts the simulated clock at `seconds` (to the nearest fixed step): the wind sea and the
   * spray are drawn as they are then; the wake, the boat and the counts in `stats` stay as they
   * are. A new instance given an old one's `timeS` shows the same wind sea. A value that is not
   * a finite number is a TypeError, one outside TIME_RANGE a RangeError.
   */
  setTime(seconds: number): void {
    this.alive('setTime()');
    const s = numberIn('setTime', 'seconds', seconds, TIME_RANGE);
    this.script.clockSteps = Math.round(s / STEP_SECONDS);
  }

  get stats(): Stats {
    return this.script.stats();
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

  private handleResize(): void {
    this.gpu.resized();
    // Stopped (manual clock, stop()): draw the new size now, not the last frame stretched.
    if (this.wantRunning || !this.gpu.hasMesh || this.failure || this.destroyed || this.gpu.lost) return;
    try {
      this.frame(0, 1);
    } catch (e) {
      this.fail(e);
    }
  }

  /** A real-time frame, after which 'auto' may judge the sim's size. */
  private realtimeFrame(steps: number, alpha: number, frameSeconds: number): void {
    this.frame(steps, alpha);
    if (this.resolved.autoSim) this.resolved = this.autoSize.judge(this.resolved, frameSeconds, this.loop.governor.timeScale, this.world.boat);
  }

  /** `steps` fixed steps, then (unless destroyed or lost) the frame's passes and the HUD. */
  private frame(steps: number, alpha: number): void {
    const input = this.dom.controls ? this.dom.controls.state : this.input;
    this.script.run(input, steps, alpha, this.options.clock === 'manual', !this.destroyed);
  }

  private fail(e: unknown): void {
    this.failure = e;
    this.updateRunning();
    this.errors.emit(e);
  }
}

/** Creates a Wakefield on a canvas. Throws OptionError/UnsupportedError at once; `ready` rejects for later failures. */
export function createWakefield(canvas: HTMLCanvasElement, options?: WakefieldOptions): Wakefield {
  return new Wakefield(canvas, options);
}
