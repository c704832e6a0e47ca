import { FrameGovernor } from './governor.ts';

/**
 * Fixed-step time ("Fix Your Timestep", docs/conventions.md, 11). The simulation always advances in steps
 * of exactly 1/60 s; rendering happens once per display frame and interpolates between the last
 * two steps with `alpha`.
 */
export const STEP_SECONDS = 1 / 60;
/**
 * The most steps one step(n) call runs (one minute of simulated time). A call runs to the end
 * before the page can do anything else, so a bound keeps a slip of the finger (step(100000))
 * from freezing the page for minutes; loop over calls for longer runs.
 */
export const MAX_STEPS_PER_CALL = 3600;

/**
 * The most steps one real-time frame runs. Catching up on real time with more makes a slow
 * frame slower still (each step costs), so the next frame owes more steps: a spiral. Beyond
 * this the simulation's time runs slower than the wall clock instead, and `slowed` says so.
 */
export const MAX_STEPS_PER_FRAME = 3;

/**
 * The most a requestAnimationFrame timestamp may lag the wall clock before the wall clock is
 * taken instead (ms). The timestamp is the frame's start, evenly spaced at the display's rate,
 * which keeps 60 Hz frames at exactly one step each; but with the browser's frame-rate limit
 * lifted (`--disable-frame-rate-limit`, as the bench's uncapped runs do) Chromium can hand out
 * timestamps seconds behind `performance.now()`, and a clock that follows them stands still.
 * A second, well above a normal frame's lag, and above a long start-up frame's too: counted in
 * full, those would make the governor slow the simulation for the first seconds.
 */
export const MAX_TIMESTAMP_LAG_MS = 1000;

/** The time a frame is counted at (ms): its rAF timestamp, unless that lags the wall clock. */
export function frameTimeMs(rafMs: number, wallMs: number): number {
  return Math.max(rafMs, wallMs - MAX_TIMESTAMP_LAG_MS);
}

/** The accumulator, kept free of DOM so it can be tested without a browser. */
export class FixedStepClock {
  private accumulator = 0;
  readonly stepSeconds: number;
  readonly maxStepsPerFrame: number;
  /** Steps the last advance() gave. */
  lastSteps = 0;
  /** Seconds of frames since the clock last let time go that it could not run. */
  private sinceDropS = Infinity;

  constructor(stepSeconds = STEP_SECONDS, maxStepsPerFrame = MAX_STEPS_PER_FRAME) {
    this.stepSeconds = stepSeconds;
    this.maxStepsPerFrame = maxStepsPerFrame;
  }

  /** Adds one frame's elapsed time and returns how many whole steps are now due (at most maxStepsPerFrame). */
  advance(frameSeconds: number): number {
    // A tab back from the background hands over seconds at once: the step cap below lets them go.
    const dt = Number.isFinite(frameSeconds) ? Math.max(frameSeconds, 0) : 0;
    this.accumulator += dt;
    // A small epsilon keeps 1/60 s frames from flip-flopping between 0 and 2 steps.
    let steps = Math.floor(this.accumulator / this.stepSeconds + 1e-6);
    if (steps > this.maxStepsPerFrame) {
      // The time beyond the cap is let go, not owed: the next frame starts afresh.
      steps = this.maxStepsPerFrame;
      this.accumulator = 0;
      this.sinceDropS = 0;
    } else {
      this.sinceDropS += dt;
    }
    this.accumulator = Math.max(0, this.accumulator - steps * this.stepSeconds);
    this.lastSteps = steps;
    return steps;
  }

  /**
   * Whether the simulation ran slower than the wall clock within the last second (frames too
   * slow for MAX_STEPS_PER_FRAME to keep up); a second of frames that keep up clears it.
   */
  get slowed(): boolean {
    return this.sinceDropS < 1;
  }

  /** How far (0..1) the display time lies between the last step and the next. */
  get alpha(): number {
    return Math.min(1, this.accumulator / this.stepSeconds);
  }

  reset(): void {
    this.accumulator = 0;
    this.lastSteps = 0;
    this.sinceDropS = Infinity;
  }
}

export interface LoopCallbacks {
  /**
   * Runs `steps` fixed steps (0 or more), then draws one frame; `alpha` interpolates between
   * the last two steps, `frameSeconds` is the wall-clock interval the frame ends.
   */
  frame(steps: number, alpha: number, frameSeconds: number): void;
  /** The governor changed the render scale (relative to the quality's own) for the next frame. */
  rescale(scale: number): void;
  /** An exception from inside requestAnimationFrame: the loop has stopped. */
  error(e: unknown): void;
}

/**
 * requestAnimationFrame driver around a FixedStepClock, with a FrameGovernor (src/governor.ts)
 * that holds a frame rate by lowering the render scale, then the simulation's speed.
 */
export class Loop {
  readonly clock = new FixedStepClock();
  /** Kept across stop() and start(): the machine it measured is still the same. */
  readonly governor = new FrameGovernor();
  private readonly cb: LoopCallbacks;
  private raf = 0;
  private last = -1;
  private readonly tick = (rafMs: number): void => {
    this.raf = 0;
    const now = frameTimeMs(rafMs, performance.now());
    const frameSeconds = this.last < 0 ? 0 : Math.max(0, now - this.last) / 1000;
    this.last = Math.max(this.last, now);
    try {
      // The interval that ends now was the last frame's: its steps and its render.
      if (this.governor.frame(frameSeconds * 1000, this.clock.lastSteps, this.clock.stepSeconds)) this.cb.rescale(this.governor.scale);
      const steps = this.clock.advance(frameSeconds * this.governor.timeScale);
      this.cb.frame(steps, this.clock.alpha, frameSeconds);
    } catch (e) {
      this.stop();
      this.cb.error(e);
      return;
    }
    if (this.running) this.raf = requestAnimationFrame(this.tick);
  };
  running = false;

  constructor(cb: LoopCallbacks) {
    this.cb = cb;
  }

  start(): void {
    if (this.running) return;
    this.running = true;
    // The first frame after a start counts no time, so a resume never jumps.
    this.last = -1;
    this.clock.reset();
    this.raf = requestAnimationFrame(this.tick);
  }

  /** Starts the loop where `run`, else stops it. */
  runIf(run: boolean): void {
    if (run) this.start();
    else this.stop();
  }

  stop(): void {
    this.running = false;
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
  }
}

/** Frames per second over the last second or so of real-time frames. */
export class FpsMeter {
  private frames = 0;
  private since = -1;
  private fps = 0;

  /** Counts a frame drawn at `nowMs`; returns the latest rate. */
  frame(nowMs: number): number {
    if (this.since < 0) this.since = nowMs;
    this.frames++;
    if (nowMs - this.since >= 1000) {
      this.fps = (this.frames * 1000) / (nowMs - this.since);
      this.frames = 0;
      this.since = nowMs;
    }
    return this.fps;
  }
}
