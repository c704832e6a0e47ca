import { DEFAULT_HULL, hullHalfWidth, type HullShape } from '../sim/hull.ts';

/**
 * How the boat rides the water: heave, pitch and roll as a damped rigid body on the water under
 * its hull (docs/physics.md, "Buoyancy"). The water's height is sampled at a handful of points
 * spread over the waterplane; each point's share of the waterplane is its weight. The
 * hydrostatic force of a point is ρ·g·A·(its immersion), so the body's heave follows the
 * weighted mean height under it, its pitch the weighted fore-and-aft slope, its roll the
 * athwartship one, each through a second-order spring whose natural period and damping are
 * those of a small open boat (BUOYANCY). A boat shorter than the waves rides them; waves
 * shorter than the hull mostly cancel across the points. No GL, no DOM.
 */

/** Natural periods (s) and damping ratios of a ~4.6 m skiff (docs/physics.md). */
export const BUOYANCY = {
  heavePeriodS: 1.2,
  heaveDamping: 0.35,
  pitchPeriodS: 1.3,
  pitchDamping: 0.3,
  rollPeriodS: 2.4,
  rollDamping: 0.12,
  /** Farthest the hull rises above or sinks below the mean water under it (m): it leaves the
   * water or is awash there, and the water then has no more hold on it. */
  maxOffsetM: 0.6,
  /** Pitch and roll limits (rad): a small boat capsizes or pitchpoles before these. */
  maxPitchRad: 0.45,
  maxRollRad: 0.6,
} as const;

/** Stations along the hull (fractions of half the length, + forward) and across (of the local half-beam). */
const STATIONS = [-0.85, -0.4, 0.1, 0.55] as const;
const ACROSS = [-0.65, 0.65] as const;
export const PROBE_POINTS = STATIONS.length * ACROSS.length;

export class Buoyancy {
  /** The points in the boat's frame: forward, starboard (m); and their weights (sum 1). */
  readonly forward: Float64Array;
  readonly starboard: Float64Array;
  readonly weight: Float64Array;
  heaveM = 0;
  pitchRad = 0;
  rollRad = 0;
  private heaveVel = 0;
  private pitchVel = 0;
  private rollVel = 0;
  /** The water's mean height, pitch and roll under the hull at the last step (for their rates). */
  private lastH = 0;
  private lastP = 0;
  private lastR = 0;
  private primed = false;
  private meanF = 0;
  private sumFF = 0;
  private sumSS = 0;

  constructor(hull: HullShape = DEFAULT_HULL) {
    this.forward = new Float64Array(PROBE_POINTS);
    this.starboard = new Float64Array(PROBE_POINTS);
    this.weight = new Float64Array(PROBE_POINTS);
    this.setHull(hull);
  }

  /** Spreads the points over this hull's waterplane (the plan shape the water feels). */
  setHull(hull: HullShape): void {
    let k = 0, total = 0;
    for (const s of STATIONS) {
      const halfWidth = hullHalfWidth(hull, s);
      for (const a of ACROSS) {
        this.forward[k] = s * hull.halfLengthM;
        this.starboard[k] = a * halfWidth;
        // Each point stands for its half of the station's width.
        this.weight[k] = halfWidth;
        total += halfWidth;
        k++;
      }
    }
    let mf = 0;
    for (let i = 0; i < PROBE_POINTS; i++) {
      this.weight[i] = this.weight[i]! / total;
      mf += this.weight[i]! * this.forward[i]!;
    }
    this.meanF = mf;
    let ff = 0, ss = 0;
    for (let i = 0; i < PROBE_POINTS; i++) {
      const df = this.forward[i]! - mf;
      ff += this.weight[i]! * df * df;
      ss += this.weight[i]! * this.starboard[i]! * this.starboard[i]!;
    }
    this.sumFF = ff;
    this.sumSS = ss;
  }

  /** Calm: at rest on still water (a teleport, a reset). */
  reset(): void {
    this.heaveM = this.pitchRad = this.rollRad = 0;
    this.heaveVel = this.pitchVel = this.rollVel = 0;
    this.primed = false;
  }

  /**
   * One fixed step on the water heights (m) under the points (`heights[i]` under point i, as
   * placed last step).
   */
  step(heights: ArrayLike<number>, dt: number): void {
    // The water under the hull as a plane: mean height, fore-and-aft and athwartship slopes
    // (weighted least squares over the points).
    let mean = 0;
    for (let i = 0; i < PROBE_POINTS; i++) mean += this.weight[i]! * heights[i]!;
    let pf = 0, ps = 0;
    for (let i = 0; i < PROBE_POINTS; i++) {
      const e = heights[i]! - mean;
      pf += this.weight[i]! * (this.forward[i]! - this.meanF) * e;
      ps += this.weight[i]! * this.starboard[i]! * e;
    }
    // Bow up where the water is higher forward; starboard down (positive roll) where it is lower to starboard.
    const pitchW = Math.atan(pf / this.sumFF);
    const rollW = -Math.atan(ps / this.sumSS);
    if (!this.primed) {
      this.lastH = mean;
      this.lastP = pitchW;
      this.lastR = rollW;
      this.primed = true;
    }
    const b = BUOYANCY;
    const rateH = (mean - this.lastH) / dt, rateP = (pitchW - this.lastP) / dt, rateR = (rollW - this.lastR) / dt;
    this.lastH = mean;
    this.lastP = pitchW;
    this.lastR = rollW;
    this.heaveVel += springAccel(this.heaveM, this.heaveVel, mean, rateH, b.heavePeriodS, b.heaveDamping) * dt;
    this.heaveM += this.heaveVel * dt;
    this.pitchVel += springAccel(this.pitchRad, this.pitchVel, pitchW, rateP, b.pitchPeriodS, b.pitchDamping) * dt;
    this.pitchRad += this.pitchVel * dt;
    this.rollVel += springAccel(this.rollRad, this.rollVel, rollW, rateR, b.rollPeriodS, b.rollDamping) * dt;
    this.rollRad += this.rollVel * dt;
    // Out of the water or awash, the water has no more hold: the offset stops growing.
    this.heaveM = Math.min(Math.max(this.heaveM, mean - b.maxOffsetM), mean + b.maxOffsetM);
    this.pitchRad = Math.min(Math.max(this.pitchRad, -b.maxPitchRad), b.maxPitchRad);
    this.rollRad = Math.min(Math.max(this.rollRad, -b.maxRollRad), b.maxRollRad);
  }
}

/**
 * x'' = ω²·(target − x) − 2ζω·(x' − target'), stepped semi-implicitly (velocity first, then
 * position: stable for ω·dt well under 1; at 1/60 s and a 1.2 s period it is 0.09).
 */
function springAccel(x: number, v: number, target: number, targetRate: number, periodS: number, zeta: number): number {
  const w = (2 * Math.PI) / periodS;
  return w * w * (target - x) - 2 * zeta * w * (v - targetRate);
}
