/**
 * What the real-time loop does when frames are slow: it holds a target frame rate
 * by giving up, in this order, render resolution and then simulation speed, and takes them back
 * in the opposite order when the machine frees up. Kept free of DOM and GL, so it can be tested
 * without a browser; the loop (src/loop.ts) feeds it each frame's wall-clock interval.
 *
 * - Frames are judged over windows of about WINDOW_MS of wall time (their mean interval), so one
 *   hitch (a collection, a shader compile) changes nothing.
 * - A window slower than SLOW_MS: the render scale steps down by SCALE_STEP, to MIN_SCALE of the
 *   quality's own. At its floor, a window slower than TIME_SLOW_MS (20 fps) steps the time scale
 *   (simulated seconds per wall-clock second) down, to MIN_TIME_SCALE: fewer steps a frame is
 *   what makes a frame cheaper when the step is the dear part (docs/performance.md), but slow
 *   motion is a loss the user sees at once, so between 20 and 30 fps the sim keeps its speed.
 *   A window slower than twice SLOW_MS (15 fps) does both, two scale steps at once.
 * - A window faster than TIME_FAST_MS (25 fps) steps the time scale back up (the simulation at
 *   its own speed matters more than sharpness); once it is 1, a window faster than FAST_MS
 *   takes back the render scale, to 1.
 * - A step down of the render scale that did not make the window after next (the next one has
 *   the buffer's reallocation in it) at least 1 − NO_GAIN faster is taken back by one step, and
 *   the scale stays at or above that level for LEARN_WINDOWS windows: where the frame's cost
 *   does not follow its pixels (a software renderer whose vertices, steps and
 *   presenting cost the same at any size), a blurrier picture buys nothing, and the time scale
 *   answers instead. After that the scale may try again, since the load may have changed.
 *   The other way, while frames hold between 20 fps and the rate that takes sharpness back, it
 *   tries one step sharper every PROBE_WINDOWS windows and keeps it if frames got under 5 %
 *   slower: the scale settles where the pixels begin to cost, not wherever the start-up's slow
 *   frames (shader compiles) left it.
 * - With the manual clock there is no governor: step(n) and its pictures are exact.
 */

/** The frame rate held: 30 fps. Above it nothing is given up; a 60 Hz display runs at 60. */
export const TARGET_FRAME_MS = 1000 / 30;
/** A window of frames slower than this (on average) gives something up. */
export const SLOW_MS = TARGET_FRAME_MS;
/** A window faster than this takes something back: headroom for the step up to fit in. */
export const FAST_MS = TARGET_FRAME_MS * 0.7;
/** At the render scale's floor, a window slower than this slows the simulation: 20 fps. */
export const TIME_SLOW_MS = 1000 / 20;
/** A window faster than this speeds a slowed simulation back up: 25 fps. */
export const TIME_FAST_MS = 1000 / 25;
/** A step down of the render scale must make frames at least this much faster to be kept (×). */
export const NO_GAIN = 0.95;
/** Windows (of WINDOW_MS) a scale that bought nothing stays refused: 5 s. */
export const LEARN_WINDOWS = 20;
/** Windows between tries of a sharper scale while frames hold 20–43 fps: 2 s. */
export const PROBE_WINDOWS = 8;
/** Wall time a judgement is made over. */
export const WINDOW_MS = 250;
/** One step of the render scale (pixels ×0.72 down, ×1.38 up). */
export const SCALE_STEP = 0.85;
/** The lowest render scale, relative to the quality's own (about a third of each axis). */
export const MIN_SCALE = 0.35;
/**
 * One step of the time scale down, from the rate the simulation really ran at in the window
 * (the step cap may already have slowed it).
 */
export const TIME_STEP = 0.85;
/** One step of it up: larger, so that from its floor it is back at 1 within about 1.5 s. */
export const TIME_STEP_UP = 1 / 0.75;
/**
 * The slowest the simulation is let run: a quarter of real time, slow motion that still reads
 * as motion. Where even that cannot hold the frame rate, 'auto' quality halves the sim in the
 * first seconds (src/auto-size.ts), and otherwise the frame rate gives.
 */
export const MIN_TIME_SCALE = 0.25;
/** The render scale snaps to these steps (from 1 by SCALE_STEP), so the buffer size is reused. */
const SCALE_LEVELS = levels(1, SCALE_STEP, MIN_SCALE);

function levels(top: number, step: number, floor: number): number[] {
  const out = [top];
  while (out[out.length - 1] * step > floor + 1e-9) out.push(out[out.length - 1] * step);
  out.push(floor);
  return out;
}

export class FrameGovernor {
  /** Index into SCALE_LEVELS: 0 is full. */
  private scaleLevel = 0;
  private time = 1;
  private windowMs = 0;
  private windowFrames = 0;
  private windowSteps = 0;
  /** Mean frame interval of the last finished window (ms), 0 before one. */
  lastWindowMs = 0;
  /** The lowest scale level allowed now (a level below it bought nothing), and for how long. */
  private floorLevel = SCALE_LEVELS.length - 1;
  private floorWindows = 0;
  /** The window mean before the last step down of the scale, to judge it by; 0: none pending. */
  private downFromMs = 0;
  /** The window after a step down is let pass (its first frame reallocates the buffer). */
  private settling = false;
  /** The window mean before a try of one step sharper; 0: none pending. Windows to the next try. */
  private upFromMs = 0;
  private probeWait = PROBE_WINDOWS;

  /** The render scale relative to the quality's own (MIN_SCALE..1). */
  get scale(): number {
    return SCALE_LEVELS[this.scaleLevel];
  }

  /** Simulated seconds per wall-clock second (MIN_TIME_SCALE..1). */
  get timeScale(): number {
    return this.time;
  }

  /** Whether anything is given up now. */
  get reduced(): boolean {
    return this.scaleLevel > 0 || this.time < 1;
  }

  /**
   * Counts one real-time frame that took `frameMs` since the one before (wall clock) and ran
   * `steps` fixed steps of `stepSeconds` each.
   * @returns whether the render scale changed (the drawing buffer must follow).
   */
  frame(frameMs: number, steps: number, stepSeconds: number): boolean {
    if (!Number.isFinite(frameMs) || frameMs <= 0) return false;
    // A frame of many seconds (a debugger, a laptop's lid) says nothing of the load; a hidden
    // page stops the loop, and a start counts no time, so a background tab never gives one.
    if (frameMs > 5000) {
      this.windowMs = this.windowFrames = this.windowSteps = 0;
      return false;
    }
    this.windowMs += frameMs;
    this.windowFrames++;
    this.windowSteps += steps;
    if (this.windowMs < WINDOW_MS || this.windowFrames < 2) return false;
    const mean = this.windowMs / this.windowFrames;
    const ran = (this.windowSteps * stepSeconds * 1000) / this.windowMs;
    this.windowMs = this.windowFrames = this.windowSteps = 0;
    this.lastWindowMs = mean;
    const scaleBefore = this.scaleLevel;
    if (this.floorWindows > 0 && --this.floorWindows === 0) this.floorLevel = SCALE_LEVELS.length - 1;
    if (this.probeWait > 0) this.probeWait--;
    if (this.settling) {
      this.settling = false;
      return false;
    }
    if (this.downFromMs > 0) {
      const from = this.downFromMs;
      this.downFromMs = 0;
      if (mean > from * NO_GAIN) {
        // The smaller picture was not faster: back up, and no lower for a while.
        this.scaleLevel = Math.max(0, this.scaleLevel - 1);
        this.floorLevel = this.scaleLevel;
        this.floorWindows = LEARN_WINDOWS;
        return this.scaleLevel !== scaleBefore;
      }
    }
    if (this.upFromMs > 0) {
      const from = this.upFromMs;
      this.upFromMs = 0;
      if (mean > from / NO_GAIN) {
        // The sharper picture was dearer: back down, and no new try for a while.
        this.scaleLevel = Math.min(SCALE_LEVELS.length - 1, this.scaleLevel + 1);
        this.probeWait = LEARN_WINDOWS;
        return this.scaleLevel !== scaleBefore;
      }
      this.probeWait = PROBE_WINDOWS;
    }
    const floor = this.floorLevel;
    if (mean > 2 * SLOW_MS) {
      // Far too slow (a dear step, a loaded machine): both at once, or the frames' own slowness
      // makes the way down take seconds.
      const to = Math.max(this.scaleLevel, Math.min(floor, this.scaleLevel + 2));
      if (to !== this.scaleLevel) this.stepDown(to, mean);
      this.time = Math.max(MIN_TIME_SCALE, Math.min(this.time, ran) * TIME_STEP);
    } else if (mean > SLOW_MS && this.scaleLevel < floor) {
      this.stepDown(this.scaleLevel + 1, mean);
    } else if (mean > TIME_SLOW_MS) {
      this.time = Math.max(MIN_TIME_SCALE, Math.min(this.time, ran) * TIME_STEP);
    } else if (this.time < 1) {
      if (mean < TIME_FAST_MS) this.time = Math.min(1, this.time * TIME_STEP_UP);
    } else if (mean < FAST_MS && this.scaleLevel > 0) {
      this.scaleLevel--;
    } else if (this.scaleLevel > 0 && this.probeWait === 0) {
      // Slower than the frame rate that takes sharpness back, but no slower than 20 fps: try
      // one step sharper, kept if it costs under 5 % (the pixels are not what costs).
      this.scaleLevel--;
      this.upFromMs = mean;
      this.settling = true;
    }
    return this.scaleLevel !== scaleBefore;
  }

  /** Back to full. */
  reset(): void {
    this.scaleLevel = 0;
    this.time = 1;
    this.windowMs = this.windowFrames = this.windowSteps = 0;
    this.lastWindowMs = 0;
    this.floorLevel = SCALE_LEVELS.length - 1;
    this.floorWindows = 0;
    this.downFromMs = 0;
    this.settling = false;
    this.upFromMs = 0;
    this.probeWait = PROBE_WINDOWS;
  }

  private stepDown(level: number, mean: number): void {
    this.scaleLevel = level;
    this.downFromMs = mean;
    this.settling = true;
  }
}
