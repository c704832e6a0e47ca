import type { WindSea } from './sea/wind-sea.ts';
import { PROBE_MAX } from './sim/probe.ts';
import type { WaterSim } from './sim/water-sim.ts';
import type { DrawnWakeView } from './sim/surface.ts';
import type { WaterSampler } from './world/world.ts';

/**
 * The water under the hull, the one sampler the world's boat rides: the wind sea from its CPU
 * fields at the step's time, plus the wake from the simulation. The wake is sampled after each
 * batch of steps (`start`, no waiting) and taken before the next (`take`), so no step waits for
 * the GPU and every step of a batch feels the same wake.
 *
 *     water.take(n, manual);             // before a batch
 *     water.timeS = t;                   // each step: the time it ends at
 *     world.ride(dt, water);             // asks `heights`
 *     water.start(xs, zs, n);            // after the batch, where the hull is now
 */
export class HullWater implements WaterSampler {
  /** The time (s) the step being run ends at: the wind sea is brought to it. */
  timeS = 0;
  private readonly windSea: WindSea;
  /** The sim to sample, or null while there is none (the context lost, not yet built). */
  private readonly sim: () => WaterSim | null;
  /** The wake as the sea's vertices draw it, brought up to date (null: the sea draws the state). */
  private readonly drawn: () => DrawnWakeView | null;
  /** The wake under the hull as last taken (the real-time loop's arrive a frame or two late). */
  private readonly wake = new Float64Array(PROBE_MAX);
  private readonly one = new Float64Array(1);
  private readonly oneX = new Float64Array(1);
  private readonly oneZ = new Float64Array(1);

  constructor(windSea: WindSea, sim: () => WaterSim | null, drawn: () => DrawnWakeView | null) {
    this.windSea = windSea;
    this.sim = sim;
    this.drawn = drawn;
  }

  /** Heights (m) of the wind sea at `timeS` plus the wake as last taken, at n world points, into `out`. */
  heights(xs: Float64Array, zs: Float64Array, n: number, out: Float64Array): void {
    const sea = this.windSea;
    if (sea.active) {
      sea.update(this.timeS);
      for (let i = 0; i < n; i++) out[i] = sea.heightAt(xs[i]!, zs[i]!);
    } else out.fill(0, 0, n);
    if (!this.sim()) return;
    for (let i = 0; i < n; i++) out[i] = out[i]! + this.wake[i]!;
  }

  /**
   * Before a batch of steps: takes the wake's sample started after the last batch. The real-time
   * loop takes it if it has arrived (else the one before stands); the manual clock always takes
   * it (the buffer read waits for the copy, finished long ago in practice), so the same calls
   * give the same numbers.
   */
  take(n: number, wait: boolean): void {
    this.sim()?.pollHeights(this.wake, n, wait);
  }

  /**
   * The surface's height (m) at world (x, z) at time `timeS`, as drawn: the wind sea from its
   * fields, the wake as the sea's vertices draw it, waiting for the GPU (0 while there is none).
   */
  heightAt(x: number, z: number, timeS: number): number {
    this.windSea.update(timeS);
    const sim = this.sim();
    this.one[0] = 0;
    this.oneX[0] = x;
    this.oneZ[0] = z;
    sim?.heightsDrawn(this.drawn(), this.oneX, this.oneZ, 1, this.one);
    return this.windSea.heightAt(x, z) + this.one[0]!;
  }

  /** After a batch of steps: starts sampling the wake at these points, without waiting. */
  start(xs: Float64Array, zs: Float64Array, n: number): void {
    this.sim()?.startHeights(xs, zs, n);
  }
}
