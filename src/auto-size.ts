import type { GpuBundle } from './gpu.ts';
import { SLOW_MS } from './governor.ts';
import { AUTO_MIN_SIM_SIZE, type ResolvedOptions } from './options.ts';

/** How often (real-time seconds) 'auto' judges the sim's size, and for how long from the start. */
const AUTO_JUDGE_S = 3;
const AUTO_WINDOW_S = 12;
/** A sim twice the size is about this many times the work (four times the cells, one more FFT stage). */
const WORK_PER_DOUBLING = 4.5;

/** Where the boat is, for a new sim to be centred on. */
interface Place {
  readonly x: number;
  readonly z: number;
  readonly headingRad: number;
}

/**
 * Quality 'auto''s sim size, measured on this machine:
 *
 *     options = auto.choose(options, boat, software);              // before `ready`
 *     options = auto.judge(options, frameSeconds, timeScale, boat); // each real-time frame
 *
 * `choose` times the sim's steps after their shaders compiled and keeps the largest size whose
 * two steps (what a 30 fps frame runs) take at most half of the frame. A software renderer
 * starts from AUTO_MIN_SIM_SIZE and tries the profile's size only where the measure says it
 * fits; a GPU starts from the profile's size and halves it while it does not fit. Every size
 * tried compiles its shaders then, while the page still says it is loading: in software
 * rendering that takes seconds, which in the drive would freeze the picture.
 *
 * `judge`: every AUTO_JUDGE_S of real-time frames within the first AUTO_WINDOW_S, if the
 * governor had to slow the simulation below half of real time (the render scale is given up
 * first, so it is at its floor), the sim is halved (the water calm again, early in the drive),
 * down to AUTO_MIN_SIM_SIZE. Later slowness is a busy machine, not this one, and the governor
 * alone answers it.
 */
export class AutoSimSize {
  private readonly gpu: GpuBundle;
  private judgeS = 0;
  private runS = 0;

  constructor(gpu: GpuBundle) {
    this.gpu = gpu;
  }

  /** The options with the size chosen (the sim already resized to it). */
  choose(options: ResolvedOptions, boat: Place, software: boolean): ResolvedOptions {
    const fits = (msPerStep: number): boolean => 2 * msPerStep <= SLOW_MS / 2;
    let out = options;
    const full = options.simSize;
    if (software && full > AUTO_MIN_SIM_SIZE) {
      out = this.resize(out, AUTO_MIN_SIM_SIZE, boat);
      let size = AUTO_MIN_SIM_SIZE;
      let predicted = this.gpu.measureStep(boat.x, boat.z, boat.headingRad);
      while (size < full && fits(predicted * WORK_PER_DOUBLING)) {
        size *= 2;
        predicted *= WORK_PER_DOUBLING;
      }
      if (size === AUTO_MIN_SIM_SIZE) return out;
      out = this.resize(out, size, boat);
    }
    for (;;) {
      const ms = this.gpu.measureStep(boat.x, boat.z, boat.headingRad);
      const size = out.simSize / 2;
      if (fits(ms) || size < AUTO_MIN_SIM_SIZE || this.gpu.lost) return out;
      out = this.resize(out, size, boat);
    }
  }

  /** After a real-time frame: the options, with the sim halved where the frames say so. */
  judge(options: ResolvedOptions, frameSeconds: number, timeScale: number, boat: Place): ResolvedOptions {
    this.judgeS += frameSeconds;
    this.runS += frameSeconds;
    if (this.runS > AUTO_WINDOW_S) return { ...options, autoSim: false };
    if (this.judgeS < AUTO_JUDGE_S) return options;
    this.judgeS = 0;
    const size = options.simSize / 2;
    if (timeScale >= 0.5 || size < AUTO_MIN_SIM_SIZE || this.gpu.lost) return options;
    return this.resize(options, size, boat);
  }

  private resize(options: ResolvedOptions, size: number, boat: Place): ResolvedOptions {
    this.gpu.resizeSim(size, boat.x, boat.z);
    return { ...options, simSize: size, autoSim: size / 2 >= AUTO_MIN_SIM_SIZE };
  }
}
