/**
 * What the physics tests measure, where, and what they expect: one place, read both by the
 * browser tests (tests/browser/wake-physics.spec.ts, on the sim's water) and by the unit tests
 * (tests/unit/wake-analysis.spec.ts, on exact deep-water solutions), so the thresholds are
 * checked against the right physics with the very regions and settings the sim is held to.
 *
 * Boat-frame conventions are tests/wake-analysis.ts's. Distances "behind the stern" and "behind
 * the bow" are along the track from the hull's stern or bow (its half length behind or ahead of
 * the boat's position).
 */
import {
  KELVIN_DEG,
  compareWakes,
  crestSpacingAlongTrack,
  energyIn,
  largestAmplitudeAngle,
  ringDispersion,
  transverseWavelength,
  wedgeEdgeAngle,
  type Pose,
  type WaterField,
} from './wake-analysis.ts';
import { steadyWakeField } from './deep-water-reference.ts';
import type { HullShape } from '../src/sim/hull.ts';
import { defaultSimParams } from '../src/sim/params.ts';
import { shortWaveK } from '../src/sim/spectral-grid.ts';
import { BOAT_TUNING } from '../src/world/boat.ts';

export const PLAN = {
  /** The sim's size for the wakes and rings: 512 cells of 0.5 m, 256 m across (171 m behind the boat, src/sim/domain.ts FINE_BEHIND). */
  simSize: 512,
  /** Seconds over which the boat is brought up to speed (a cosine ramp): a jump start rings. */
  rampS: 4,
  /**
   * The damping (1/s) of the Node runs of the dispersive step and of the exact solution they are
   * held to. Exact theory is solved on a periodic square, its damping standing for the
   * radiation condition: what leaves the square behind comes back in ahead and from the sides,
   * the wake of a lattice of boats 512 m apart, unless it has died on the way (0.06/s of
   * amplitude leaves under 1 % of it; the page's 0.001/s leaves most). The step is the same
   * per-mode rotation at any damping (only its decay factor changes), so it is held to theory
   * here; the page's damping is checked end to end in the browser (the angle, and the GPU
   * against the CPU twin at the page's own damping).
   */
  checkDampingPerS: 0.12,
  kelvin: {
    /** d behind the stern (m). */
    fromM: 10,
    toM: 60,
    maxAngleDeg: 60,
    expectDeg: KELVIN_DEG,
    toleranceDeg: 2,
    /** The angle at 3 m/s is Kelvin's; at 9 it is smaller, and smaller again at 12. */
    speeds: [3, 9, 12],
  },
  wedge: {
    /** d behind the bow (m): the V's apex. */
    fromM: 20,
    toM: 60,
    threshold: 0.05,
    /**
     * The wedge's bound. Exact linear theory for the dispersive step's own hull reaches wider than
     * it this near the bow at 3–9 m/s (the unit tests record it), so the 5 % edge is held to the
     * larger of this and that solution's edge + edgeSlackDeg, and the edge's slope (which does not
     * depend on where the apex is put) to this.
     */
    maxDeg: 22,
    edgeSlackDeg: 2,
    maxAngleDeg: 80,
    /** The Kelvin test's speeds are checked too. */
    speeds: [2, 6],
    /**
     * The sim's wake against exact linear theory's, point by point over this region (behind the
     * bow, across the track): the same pattern (correlation) and the same heights (rms
     * difference relative to theory's). Measured (2026-12-16): 0.986 and 0.17 at 2 m/s, 0.998
     * and 0.07 at 6 m/s.
     */
    match: { fromM: 20, toM: 60, halfWidthM: 40, minCorrelation: 0.95, maxRelativeRms: 0.3 },
  },
  transverse: {
    /** From fromM behind the stern over this many expected wavelengths. */
    fromM: 10,
    wavelengths: 4,
    tolerance: 0.1,
    speeds: [3, 4, 5],
  },
  calmAhead: {
    ahead: { alongFromM: 20, alongToM: 60, halfWidthM: 20 },
    behind: { alongFromM: -40, alongToM: -10, halfWidthM: 20 },
    maxRatio: 0.01,
    speeds: [1, 2, 4, 8, 12],
  },
  dispersion: {
    amplitudeM: 0.05,
    /** One cell: a wider hump cannot make the 2 m waves early on (see the unit tests). */
    sigmaM: 0.5,
    /** The hump is let go this far to the boat's port (−x at heading 0), clear of the hull. */
    offsetM: 40,
    times: [6, 9, 12],
    minLambdaM: 2,
    maxLambdaM: 20,
    tolerance: 0.15,
    /** The profile is read out to this radius (m): the 20 m waves' far crossing at 12 s is inside. */
    maxRM: 50,
  },
  /**
   * The browser's one end-to-end check, on the GPU at the 'low' grid (128 m across, its centre
   * a sixth of that astern: 77 m behind the boat clear of the band) at the page's own damping:
   * at 3 m/s the largest waves 10–40 m behind the stern lie at Kelvin's angle, and 20–40 m
   * behind the bow the wake is the CPU twin's (whose step is held to exact theory in Node, at
   * checkDampingPerS). Measured: 19.0°, correlation with the twin 1.00000.
   */
  endToEnd: { simSize: 256, speedMps: 3, fromM: 10, toM: 40, match: { fromM: 20, toM: 40, halfWidthM: 25 }, toleranceDeg: 2 },
  volume: {
    simSize: 256,
    amplitudeM: 0.3,
    sigmaM: 2,
    /** Read every 0.5 s for 4 s: the fastest wave that matters (λ ≈ 64 m, 5 m/s) is still 30 m inside the absorbing band. */
    readEveryS: 0.5,
    seconds: 4,
    maxDriftM: 1e-4,
  },
} as const;

/** The envelope's window along the track: about a transverse wavelength, 2 to 10 m. */
export const kelvinWindowM = (speedMps: number): number => Math.min(10, Math.max(2, transverseWavelength(speedMps)));

/**
 * How long to hold speed U (after the ramp) for the wake to reach `toM` behind the boat and
 * 10 m more: on Kelvin's cusp line the energy falls back at 2U/3, so 1.5·(toM + 10)/U; the
 * transverse waves' at U/2, so 2·(toM + 10)/U.
 */
export function holdSeconds(speedMps: number, toM: number, waves: 'cusp' | 'transverse'): number {
  return ((waves === 'cusp' ? 1.5 : 2) * (toM + 10)) / speedMps;
}

/** The throttle that holds speed U against the boat's drag (src/world/boat.ts: thrust = drag). */
export function holdThrottle(speedMps: number, tuning: { thrustAccel: number; dragLinear: number; dragQuadratic: number } = BOAT_TUNING): number {
  return (tuning.dragLinear * speedMps + tuning.dragQuadratic * speedMps * speedMps) / tuning.thrustAccel;
}

/** The Kelvin test's and the wedge test's figures for a wake behind `boat` at U. */
export function measureKelvin(f: WaterField, boat: Pose, speedMps: number, hullHalfLengthM: number, marginM: number) {
  const k = PLAN.kelvin, w = PLAN.wedge;
  const angle = largestAmplitudeAngle(f, boat, {
    fromM: k.fromM,
    toM: k.toM,
    apexAheadM: -hullHalfLengthM,
    windowM: kelvinWindowM(speedMps),
    maxAngleDeg: k.maxAngleDeg,
    marginM,
  });
  const wedge = wedgeEdgeAngle(f, boat, { fromM: w.fromM, toM: w.toM, apexAheadM: hullHalfLengthM, threshold: w.threshold, maxAngleDeg: w.maxAngleDeg, marginM });
  return { angle, wedge };
}

/**
 * The transverse test's figures: the line behind the stern, averaged over ±λ/8 across it and
 * band-passed along it (a Gaussian of σ = λ/6 keeps out the short divergent waves that cross
 * the track; taking out what one of σ = λ/2 leaves keeps out the near field's slow swell; λ =
 * 2πU²/g the expected wavelength). The band is wide: the filter keeps 57 % of a wave of λ,
 * 68 % of one of 1.3λ, 62 % of 2λ, 40 % of λ/1.3 and 11 % of λ/2, so a wavelength 30 % off
 * would still show as such: this picks the band, not the answer.
 */
export function measureTransverse(f: WaterField, boat: Pose, speedMps: number, hullHalfLengthM: number, marginM: number) {
  const t = PLAN.transverse;
  const lam = transverseWavelength(speedMps);
  const r = crestSpacingAlongTrack(f, boat, {
    fromM: t.fromM,
    toM: t.fromM + t.wavelengths * lam,
    apexAheadM: -hullHalfLengthM,
    halfWidthM: lam / 8,
    lowPassM: lam / 6,
    highPassM: lam / 2,
    marginM,
  });
  return { ...r, expectedM: lam, ratio: r.spacingM / lam };
}

/** The calm-ahead test's figures: energy 20–60 m ahead over energy 10–40 m behind. */
export function measureCalmAhead(f: WaterField, boat: Pose) {
  const ahead = energyIn(f, boat, PLAN.calmAhead.ahead);
  const behind = energyIn(f, boat, PLAN.calmAhead.behind);
  return { ahead, behind, ratio: behind.energy > 0 ? ahead.energy / behind.energy : Number.POSITIVE_INFINITY };
}

/**
 * Exact linear theory's steady wake for the dispersive step's hull at U, as its grid carries it
 * (tests/deep-water-reference.ts: the pressure source, taken over each cell as the step does,
 * damped as the Node runs damp it, PLAN.checkDampingPerS), on a 512 m square with the boat 100 m
 * from its edge ahead.
 */
export function dispersiveReference(speedMps: number, hull: HullShape): { field: WaterField; boat: Pose } {
  const p = defaultSimParams(PLAN.simSize);
  return steadyWakeField({
    size: 1024,
    cellSizeM: p.cellSizeM,
    speedMps,
    hull,
    boatJ: 200,
    dampingPerS: 0.5 * PLAN.checkDampingPerS,
    forcing: 'pressure',
    footprint: 'cell',
    shortWave: { fromK: shortWaveK(p), ratePerS: p.shortWaveDampingPerS },
  });
}

/** The sim's wake behind `boat` against a reference's behind `refBoat`, over PLAN.wedge.match's region. */
export function measureWakeMatch(f: WaterField, boat: Pose, ref: { field: WaterField; boat: Pose }, hullHalfLengthM: number, marginM: number) {
  const m = PLAN.wedge.match;
  return compareWakes(f, boat, ref.field, ref.boat, {
    alongFromM: hullHalfLengthM - m.toM,
    alongToM: hullHalfLengthM - m.fromM,
    halfWidthM: m.halfWidthM,
    marginAM: marginM,
  });
}

/** The dispersion test's figures at t seconds for a hump let go at `centre`. */
export function measureDispersion(f: WaterField, centre: { x: number; z: number }, tS: number) {
  const d = PLAN.dispersion;
  return ringDispersion(f, centre, tS, { minLambdaM: d.minLambdaM, maxLambdaM: d.maxLambdaM, maxRM: d.maxRM });
}

/** A Gaussian hump's volume (m³): A·2πσ². */
export const humpVolume = (amplitudeM: number, sigmaM: number): number => amplitudeM * 2 * Math.PI * sigmaM * sigmaM;

