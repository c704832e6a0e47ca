/**
 * The water's physics checks, shared by the Node tests (tests/unit/physics-*.spec.ts, on the
 * CPU twin of the page's sim at the page's grid sizes) and the browser's end-to-end Kelvin check
 * (tests/browser/wake-physics.spec.ts, on the GPU's read-back). What is measured where, and the
 * thresholds, are tests/wake-physics-plan.ts's; the measurements are tests/wake-analysis.ts's.
 *
 * The runs: one per wave mode and speed, from rest through PLAN.rampS's cosine ramp to U and
 * held; the water is read after each hold a check at that speed needs (RUNS), so several checks
 * share one run and each reads the water after the same hold it always did.
 */
import { test, expect } from '@playwright/test';
import * as W from './wake-analysis.ts';
import { PLAN, dispersiveReference, holdSeconds, measureCalmAhead, measureKelvin, measureTransverse, measureWakeMatch } from './wake-physics-plan.ts';
import { CpuWater, PAGE_HULL, type Read, type WaveMode } from './cpu-water.ts';
import { defaultSimParams } from '../src/sim/params.ts';

export const HULL = PAGE_HULL;
export const SPRINGS_C = defaultSimParams(PLAN.simSize).waveSpeedMps;
export const machDeg = (U: number): number => (Math.asin(SPRINGS_C / U) * 180) / Math.PI;
export const f1 = (v: number): string => v.toFixed(1);

/** Stay this far from the domain's edge: the absorbing band and 4 cells more. */
export const marginM = (size: number): number => (defaultSimParams(size).spongeCells + 4) * defaultSimParams(size).cellSizeM;

/** How long each check holds speed U (s). */
export const HOLDS = {
  kelvin: (U: number) => holdSeconds(U, PLAN.kelvin.toM + HULL.halfLengthM, 'cusp'),
  wedge: (U: number) => holdSeconds(U, PLAN.wedge.toM - HULL.halfLengthM, 'cusp'),
  transverse: (U: number) => holdSeconds(U, PLAN.transverse.fromM + PLAN.transverse.wavelengths * W.transverseWavelength(U) + HULL.halfLengthM, 'transverse'),
  calmAhead: (U: number) => Math.min(50, holdSeconds(U, 40, 'cusp')),
  mach: (U: number) => holdSeconds(U, MACH_EDGE.toM, 'cusp'),
} as const;
export type Check = keyof typeof HOLDS;

/** The Mach cone's edge is read 40–90 m behind the bow, at 10 % of the peak. */
export const MACH_EDGE = { fromM: 40, toM: 90, threshold: 0.1 } as const;
export const MACH_SPEEDS = [6, 9, 12] as const;

/** Which checks read each mode's run at each speed. */
const NEEDS: Record<WaveMode, [Check, readonly number[]][]> = {
  dispersive: [
    ['kelvin', PLAN.kelvin.speeds],
    ['wedge', PLAN.wedge.speeds],
    ['transverse', PLAN.transverse.speeds],
    ['calmAhead', PLAN.calmAhead.speeds],
  ],
  springs: [
    ['mach', MACH_SPEEDS],
    ['calmAhead', PLAN.calmAhead.speeds],
  ],
};

const runs = new Map<string, Map<Check, Read>>();

/** The water of `mode`'s run at U as `check` reads it (the run is made once, on first use). */
export function runFor(mode: WaveMode, U: number, check: Check): Read {
  const key = `${mode} ${U}`;
  let reads = runs.get(key);
  if (!reads) {
    const checks = NEEDS[mode].filter(([, speeds]) => speeds.includes(U)).map(([c]) => c);
    const holds = [...new Set(checks.map((c) => HOLDS[c](U)))].sort((a, b) => a - b);
    // The dispersive runs at the damping exact theory is solved at (PLAN.checkDampingPerS).
    const params = mode === 'dispersive' ? { dampingPerS: PLAN.checkDampingPerS } : {};
    const water = new CpuWater(mode, PLAN.simSize, { whiteWater: false, params });
    const got = water.drive(U, PLAN.rampS, holds);
    reads = new Map(checks.map((c) => [c, got[holds.indexOf(HOLDS[c](U))]!]));
    runs.set(key, reads);
  }
  const r = reads.get(check);
  if (!r) throw new Error(`no ${mode} run at ${U} m/s reads for the ${check} check`);
  return r;
}

/**
 * The wake at U against exact linear theory for the same hull, forced, sampled and damped as the
 * dispersive step does it (dispersiveReference). Point by point over PLAN.wedge.match's region,
 * the two must be the same pattern with the same heights. The 5 % edge, seen from the bow, must
 * reach no wider than 22° or that solution's own edge + 2° if wider: near the bow Kelvin's edge
 * is blurred (its Airy tail, the hull's beam), and the solution reaches 25–27° at 2–6 m/s (the
 * unit tests record it). The edge's fitted slope, which does not depend on where the apex is put,
 * must be within the 22°.
 */
export function expectWedge(label: string, U: number, f: W.WaterField, boat: W.Pose, m: W.WedgeResult): void {
  const w = PLAN.wedge;
  const exact = dispersiveReference(U, HULL);
  const e = measureKelvin(exact.field, exact.boat, U, HULL.halfLengthM, 0).wedge;
  const match = measureWakeMatch(f, boat, exact, HULL.halfLengthM, marginM(f.size));
  console.log(
    `[${label}] ${U} m/s: the sim's 5 % edge ${f1(m.edgeDeg)}° (slope ${f1(m.fitDeg)}°), exact linear theory's ${f1(e.edgeDeg)}° (slope ${f1(e.fitDeg)}°) at ${f1(e.atM)} m behind the bow; ` +
      `${w.match.fromM}–${w.match.toM} m behind the bow the two correlate ${match.correlation.toFixed(3)}, rms ${match.rmsAM.toExponential(2)} against ${match.rmsBM.toExponential(2)} m, ` +
      `difference ${(100 * match.relativeRms).toFixed(1)} % of theory's (${match.samples} samples)`,
  );
  expect(match.correlation, `the wake's pattern against exact theory's at ${U} m/s`).toBeGreaterThanOrEqual(w.match.minCorrelation);
  expect(match.relativeRms, `the wake's heights against exact theory's at ${U} m/s`).toBeLessThanOrEqual(w.match.maxRelativeRms);
  expect(m.edgeDeg, `the disturbed water's edge at ${U} m/s`).toBeLessThanOrEqual(Math.max(w.maxDeg, e.edgeDeg + w.edgeSlackDeg));
  expect(m.fitDeg, `the slope of the disturbed water's edge at ${U} m/s`).toBeLessThanOrEqual(w.maxDeg);
}

// Tests that several Node physics files declare for their own speeds (each file makes the runs
// it reads; splitting the speeds over files lets two workers share them).

export function transverseTest(U: number): void {
  test(`transverse waves: at ${U} m/s the crests along the track are 2πU²/g apart, within 10 %`, () => {
    const { field, boat } = runFor('dispersive', U, 'transverse');
    const m = measureTransverse(field, boat, U, HULL.halfLengthM, marginM(PLAN.simSize));
    console.log(
      `[dispersive] ${U} m/s: crests every ${f1(m.spacingM)} m (mean ${f1(m.meanSpacingM)} m, crest to crest ${f1(m.crestSpacingM)} m), 2πU²/g = ${f1(m.expectedM)} m (×${m.ratio.toFixed(3)}); ` +
        `crossings at ${m.crossings.map(f1).join(', ')} m behind the stern`,
    );
    expect(Math.abs(m.ratio - 1)).toBeLessThan(PLAN.transverse.tolerance);
  });
}

export function wedgeTest(U: number): void {
  test(`Kelvin: at ${U} m/s the wake is exact linear theory's, and the slope of its edge within 22° of the track`, () => {
    const { field, boat } = runFor('dispersive', U, 'wedge');
    const m = measureKelvin(field, boat, U, HULL.halfLengthM, marginM(PLAN.simSize)).wedge;
    console.log(
      `[dispersive] ${U} m/s: |h| ≥ 5 % of ${m.peakM.toExponential(2)} m reaches ${f1(m.edgeDeg)}° (starboard ${f1(m.starboardDeg)}°, port ${f1(m.portDeg)}°) at ${f1(m.atM)} m behind the bow; ` +
        `90th percentile ${f1(m.p90Deg)}°; searched to ${f1(m.searchedDeg)}°`,
    );
    expect(m.peakM).toBeGreaterThan(0);
    expectWedge('dispersive', U, field, boat, m);
  });
}

export function calmAheadTest(mode: WaveMode, U: number): void {
  test(`calm ahead (${mode}): at ${U} m/s the energy 20–60 m ahead is under 1 % of that 10–40 m behind`, () => {
    // The springs are calm ahead too: a boat faster than c outruns its waves, and a slower one
    // makes none (steady and slower than every wave, it only carries a local hump and hollow
    // along), once the start's ring has gone.
    const { field, boat } = runFor(mode, U, 'calmAhead');
    const m = measureCalmAhead(field, boat);
    console.log(
      `[${mode}] ${U} m/s after ${HOLDS.calmAhead(U).toFixed(1)} s held: energy ahead ${m.ahead.energy.toExponential(2)}, behind ${m.behind.energy.toExponential(2)} m⁴/s² (ratio ${m.ratio.toExponential(2)}; ` +
        `potential/kinetic ahead ${m.ahead.potential.toExponential(1)}/${m.ahead.kinetic.toExponential(1)}, behind ${m.behind.potential.toExponential(1)}/${m.behind.kinetic.toExponential(1)})`,
    );
    expect(m.behind.energy).toBeGreaterThan(0);
    expect(m.ratio).toBeLessThan(PLAN.calmAhead.maxRatio);
  });
}
