import type { SoundControl, SoundState } from '../types.ts';
import { EngineModel } from './engine.ts';
import { buildBoatSound, type BoatSoundGraph } from './synth.ts';

/** What a frame reads from the boat. */
export interface SoundSource {
  throttle: number;
  speedMps: number;
  heaveM: number;
  pitchRad: number;
}

/** The gestures that let a page start sound (user activation). */
const GESTURES = ['pointerdown', 'keydown', 'touchend'] as const;
/** A frame's gap (s) beyond which the ride's rates are not trusted (a pause, a hidden tab). */
const MAX_FRAME_S = 0.1;

/**
 * The boat's sound on a page: an AudioContext made at the user's first gesture (browsers let no
 * page start sound before one), fed each frame from the boat (src/audio/engine.ts, then
 * src/audio/synth.ts), suspended while the page is hidden, the real-time loop is paused (stop(),
 * a lost context, a failure) or the sound is off, closed by dispose(). Off, it makes no context
 * and listens to nothing.
 *
 *     const sound = new BoatSound(canvas.ownerDocument, options.sound === 'on');
 *     sound.frame(boat, performance.now());   // after each rendered frame
 *     sound.on = false;                       // the mute button
 *     sound.dispose();
 */
export class BoatSound implements SoundControl {
  private wanted: boolean;
  private hidden = false;
  private paused = false;
  private disposed = false;
  private ctx: AudioContext | null = null;
  private graph: BoatSoundGraph | null = null;
  private readonly engine = new EngineModel();
  private lastMs = Number.NaN;
  private listening = false;
  private readonly doc: Document;
  private readonly gesture = (): void => this.unlock();

  constructor(doc: Document, on: boolean) {
    this.doc = doc;
    this.wanted = on;
    this.update();
    this.unlockIfActive();
  }

  /**
   * A page the user has already clicked or typed in may start sound at once (a Wakefield made
   * again after a setting changed, a mute button pressed): no gesture to wait for.
   */
  private unlockIfActive(): void {
    const nav = this.doc.defaultView?.navigator as { userActivation?: { hasBeenActive: boolean } } | undefined;
    if (this.wanted && nav?.userActivation?.hasBeenActive) this.unlock();
  }

  get on(): boolean {
    return this.wanted;
  }

  set on(v: boolean) {
    this.wanted = !!v;
    this.update();
    this.unlockIfActive();
  }

  get state(): SoundState {
    if (this.disposed) return 'closed';
    if (!this.wanted) return 'off';
    if (!this.ctx) return 'waiting';
    return this.ctx.state === 'running' ? 'running' : 'suspended';
  }

  get context(): AudioContext | null {
    return this.ctx;
  }

  /** The page was hidden or shown. */
  setHidden(hidden: boolean): void {
    this.hidden = hidden;
    this.update();
  }

  /**
   * The real-time loop stopped or started again: no frames come while it is stopped, so the
   * last frame's engine note would hold on.
   */
  setPaused(paused: boolean): void {
    if (paused === this.paused) return;
    this.paused = paused;
    this.update();
  }

  /** After a rendered frame: the boat's state now, at `nowMs` (performance.now()). */
  frame(boat: SoundSource, nowMs: number): void {
    const ctx = this.ctx;
    if (!ctx || !this.graph || ctx.state !== 'running') {
      this.lastMs = Number.NaN;
      return;
    }
    const dt = (nowMs - this.lastMs) / 1000;
    this.lastMs = nowMs;
    if (!(dt > 0 && dt <= MAX_FRAME_S)) {
      this.engine.reset();
      this.engine.step(boat.throttle, boat.speedMps, boat.heaveM, boat.pitchRad, 0);
      return;
    }
    this.graph.apply(this.engine.step(boat.throttle, boat.speedMps, boat.heaveM, boat.pitchRad, dt), ctx.currentTime);
  }

  private listen(on: boolean): void {
    if (on === this.listening) return;
    this.listening = on;
    for (const type of GESTURES) {
      if (on) this.doc.addEventListener(type, this.gesture, true);
      else this.doc.removeEventListener(type, this.gesture, true);
    }
  }

  /**
   * A gesture with sound wanted: the first makes the context and the graph; later ones resume a
   * context the browser kept suspended (a touch's pointerdown does not count as a gesture, its
   * touchend does). The listeners go once it runs.
   */
  private unlock(): void {
    if (this.disposed || !this.wanted || this.hidden || this.paused) return;
    if (!this.ctx) {
      const Ctor = this.doc.defaultView?.AudioContext;
      if (!Ctor) {
        this.listen(false);
        return;
      }
      const ctx = new Ctor({ latencyHint: 'interactive' });
      const graph = buildBoatSound(ctx);
      graph.output.connect(ctx.destination);
      graph.start(ctx.currentTime);
      ctx.onstatechange = () => this.update();
      this.ctx = ctx;
      this.graph = graph;
    }
    this.update();
  }

  private update(): void {
    if (this.disposed) return;
    const play = this.wanted && !this.hidden && !this.paused;
    const ctx = this.ctx;
    this.listen(play && ctx?.state !== 'running');
    if (!ctx) return;
    if (play && ctx.state === 'suspended') ctx.resume().catch(() => undefined);
    else if (!play && ctx.state === 'running') ctx.suspend().catch(() => undefined);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.listen(false);
    this.graph?.dispose();
    this.graph = null;
    this.ctx?.close().catch(() => undefined);
  }
}
