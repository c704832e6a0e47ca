import type { Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { test, expect, expectReady } from './fixtures.ts';
import * as W from '../wake-analysis.ts';
import { PLAN, dispersiveReference, holdSeconds, humpVolume, measureCalmAhead, measureDispersion, measureKelvin, measureTransverse, measureWakeMatch } from '../wake-physics-plan.ts';
import { BOAT_TUNING } from '../../src/world/boat.ts';
import { defaultSimParams } from '../../src/sim/params.ts';
import { hullFromBounds } from '../../src/sim/hull.ts';
import { parseObj } from '../../src/model/obj.ts';
import type { BoatState } from '../../src/types.ts';

// The water's physics, read back from the sim: deep-water dispersion, Kelvin's wake, calm water
// ahead, the volume. Every test runs for each wave model; what is measured where, and the
// thresholds, are in tests/wake-physics-plan.ts (the unit tests check them on exact solutions);
// the measurements are tests/wake-analysis.ts. Each test logs its figures.

type WaveMode = 'dispersive' | 'springs';
const MODES: readonly WaveMode[] = ['dispersive', 'springs'];

type Open = (params?: Record<string, string | number | boolean>, path?: string) => Promise<void>;

async function openSim(page: Page, open: Open, mode: WaveMode, size: number): Promise<void> {
  const params: Record<string, string | number | boolean> = { clock: 'manual', quality: 'low', simSize: size, hud: false, controls: false, waves: mode };
  await open(params);
  await expectReady(page);
}

/**
 * The wake at U against exact linear theory for the same hull, forced, sampled and damped as the
 * dispersive step does it (tests/wake-physics-plan.ts, dispersiveReference). Point by point over
 * PLAN.wedge.match's region, the two must be the same pattern with the same heights. The 5 %
 * edge, seen from the bow, must reach no wider than issue 14's 22° or that solution's own edge
 * + 2° if wider: near the bow Kelvin's edge is blurred (its Airy tail, the hull's beam), and the
 * solution reaches 25–27° at 2–6 m/s (the unit tests record it). The edge's fitted slope, which
 * does not depend on where the apex is put, must be within the 22°.
 */
function expectWedge(mode: WaveMode, U: number, f: W.WaterField, boat: BoatState, m: W.WedgeResult): void {
  const w = PLAN.wedge;
  const exact = dispersiveReference(U, HULL);
  const e = measureKelvin(exact.field, exact.boat, U, HULL.halfLengthM, 0).wedge;
  const match = measureWakeMatch(f, boat, exact, HULL.halfLengthM, marginM(PLAN.simSize));
  console.log(
    `[${mode}] ${U} m/s: the sim's 5 % edge ${f1(m.edgeDeg)}° (slope ${f1(m.fitDeg)}°), exact linear theory's ${f1(e.edgeDeg)}° (slope ${f1(e.fitDeg)}°) at ${f1(e.atM)} m behind the bow; ` +
      `${w.match.fromM}–${w.match.toM} m behind the bow the two correlate ${match.correlation.toFixed(3)}, rms ${match.rmsAM.toExponential(2)} against ${match.rmsBM.toExponential(2)} m, ` +
      `difference ${(100 * match.relativeRms).toFixed(1)} % of theory's (${match.samples} samples)`,
  );
  expect(match.correlation, `the wake's pattern against exact theory's at ${U} m/s`).toBeGreaterThanOrEqual(w.match.minCorrelation);
  expect(match.relativeRms, `the wake's heights against exact theory's at ${U} m/s`).toBeLessThanOrEqual(w.match.maxRelativeRms);
  expect(m.edgeDeg, `the disturbed water's edge at ${U} m/s`).toBeLessThanOrEqual(Math.max(w.maxDeg, e.edgeDeg + w.edgeSlackDeg));
  expect(m.fitDeg, `the slope of the disturbed water's edge at ${U} m/s`).toBeLessThanOrEqual(w.maxDeg);
}

/** A test that only the dispersive model has to pass. */
function dispersiveOnly(mode: WaveMode, why: string): void {
  test.skip(mode === 'springs', why);
}

/**
 * Milliseconds a step of a 512² sim may take, for the tests' timeouts: the dispersive step
 * measured 130 ms under SwiftShader on a 2-core machine with other tests beside it
 * (BENCHMARKS.md), the springs' 27; 300 leaves room for a slower machine.
 */
const STEP_MS_512 = Number(process.env.WAKE_PHYSICS_STEP_MS || 300);
function budget(steps: number, size: number = PLAN.simSize): void {
  test.setTimeout(Math.round(60_000 + steps * STEP_MS_512 * (size / 512) ** 2));
}

const STEP_S = 1 / 60;
const steps = (seconds: number): number => Math.round(seconds / STEP_S);

/** The hull of the page's default model, as the page makes it (the sim's footprint). */
const HULL = hullFromBounds(parseObj(readFileSync('public/models/boat.obj', 'utf8'), 'boat.obj').groupBounds('outer_hull')!);
const SPRINGS_C = defaultSimParams(PLAN.simSize).waveSpeedMps;
const machDeg = (U: number): number => (Math.asin(SPRINGS_C / U) * 180) / Math.PI;

/** Stay this far from the domain's edge: the absorbing band and 4 cells more. */
const marginM = (size: number): number => (defaultSimParams(size).spongeCells + 4) * defaultSimParams(size).cellSizeM;

interface Read {
  field: W.WaterField;
  boat: BoatState;
}

/** The water and the boat; the arrays cross as base64 (a 512² array as JSON numbers is ~5 MB). */
async function read(page: Page): Promise<Read> {
  const r = await page.evaluate(() => {
    const wf = window.wakefield!;
    const w = wf.readWater();
    const b64 = (a: Float32Array): string => {
      const bytes = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
      let s = '';
      for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
      return btoa(s);
    };
    return { size: w.size, cellSizeM: w.cellSizeM, originX: w.originX, originZ: w.originZ, height: b64(w.height), velocity: b64(w.velocity), boat: wf.boat };
  });
  const f32 = (s: string): Float32Array => {
    const bytes = Buffer.from(s, 'base64');
    const out = new Float32Array(bytes.length / 4);
    new Uint8Array(out.buffer).set(bytes);
    return out;
  };
  return { field: { size: r.size, cellSizeM: r.cellSizeM, originX: r.originX, originZ: r.originZ, height: f32(r.height), velocity: f32(r.velocity) }, boat: r.boat };
}

/** Runs n steps, at most 600 a call, so a slow sim still answers now and then. */
async function stepN(page: Page, n: number): Promise<void> {
  for (let left = n; left > 0; left -= 600) await page.evaluate((k) => window.wakefield!.step(k), Math.min(600, left));
}

/** The boat back at the origin, at rest, heading 0, on calm water. */
async function calm(page: Page): Promise<void> {
  await page.evaluate(() => {
    const wf = window.wakefield!;
    wf.setBoat({ x: 0, z: 0, headingRad: 0, speedMps: 0, throttle: 0, rudder: 0 });
    wf.step(1); // the domain follows the boat here
    const w = wf.readWater();
    w.height.fill(0);
    w.velocity.fill(0);
    w.spray.fill(0);
    wf.writeWater(w);
  });
}

/**
 * From rest, brings the boat up to U along heading 0 (−z) over PLAN.rampS with a cosine ramp,
 * then holds U for holdS: each speed is set with the throttle that balances the drag at it
 * (src/world/boat.ts), so the boat keeps it. Returns the steps run.
 */
async function drive(page: Page, U: number, holdS: number): Promise<number> {
  const ramp = steps(PLAN.rampS);
  const tuning = { thrustAccel: BOAT_TUNING.thrustAccel, dragLinear: BOAT_TUNING.dragLinear, dragQuadratic: BOAT_TUNING.dragQuadratic };
  await page.evaluate(
    ([U, ramp, t]) => {
      const wf = window.wakefield!;
      const at = (u: number) => ({ speedMps: u, throttle: (t.dragLinear * u + t.dragQuadratic * u * u) / t.thrustAccel });
      for (let s = 0; s < ramp; s += 6) {
        wf.setBoat(at(U * 0.5 * (1 - Math.cos(Math.PI * Math.min(1, (s + 6) / ramp)))));
        wf.step(6);
      }
      wf.setBoat(at(U));
    },
    [U, ramp, tuning] as const,
  );
  const hold = steps(holdS);
  await stepN(page, hold);
  return ramp + hold;
}

const rampSteps = (): number => steps(PLAN.rampS);
const f1 = (v: number): string => v.toFixed(1);

for (const mode of MODES) {
  test.describe(`wake physics, waves: ${mode}`, () => {
    test('deep-water dispersion (Cauchy–Poisson): a hump let go from rest spreads in rings with λ = 8πr²/(g t²)', async ({ page, open }) => {
      // The springs make one ring running out at c instead, which this test tells apart.
      const d = PLAN.dispersion;
      const total = 60 + steps(Math.max(...d.times));
      budget(total);
      await openSim(page, open, mode, PLAN.simSize);
      // First the calm sea with the boat at rest: does the boat alone make waves?
      const quiet = await page.evaluate(() => {
        const wf = window.wakefield!;
        wf.step(60);
        const w = wf.readWater();
        let m = 0;
        for (let k = 0; k < w.height.length; k++) m = Math.max(m, Math.abs(w.height[k]));
        return m;
      });
      // The hump, added to the water as it is, centred on a cell 40 m to port of the boat.
      const centre = await page.evaluate(
        ([A, sigma, offset]) => {
          const wf = window.wakefield!;
          const w = wf.readWater();
          const b = wf.boat;
          const ci = Math.round((b.x - offset - w.originX) / w.cellSizeM), cj = Math.round((b.z - w.originZ) / w.cellSizeM);
          for (let j = 0; j < w.size; j++) {
            for (let i = 0; i < w.size; i++) {
              const r2 = ((i - ci) ** 2 + (j - cj) ** 2) * w.cellSizeM ** 2;
              if (r2 < 100 * sigma * sigma) w.height[j * w.size + i] += A * Math.exp(-r2 / (2 * sigma * sigma));
            }
          }
          wf.writeWater(w);
          return { x: w.originX + ci * w.cellSizeM, z: w.originZ + cj * w.cellSizeM };
        },
        [d.amplitudeM, d.sigmaM, d.offsetM] as const,
      );
      console.log(`[${mode}] boat at rest on a calm sea, 1 s: max |h| ${quiet.toExponential(2)} m; hump ${d.amplitudeM} m, σ ${d.sigmaM} m at (${centre.x}, ${centre.z})`);
      let t = 0;
      const seen: number[] = [];
      for (const T of d.times) {
        await stepN(page, steps(T - t));
        t = T;
        const { field, boat } = await read(page);
        expect(Math.hypot(boat.x, boat.z)).toBe(0); // the boat stayed put
        const m = measureDispersion(field, centre, T);
        const off = m.spans.filter((s) => Math.abs(s.ratio - 1) > d.tolerance);
        console.log(
          `[${mode}] t = ${T} s: ${m.spans.length ? m.spans.map((s) => `λ ${f1(s.wavelengthM)} m at r ${f1(s.rM)} m (×${s.ratio.toFixed(2)})`).join(', ') : 'no full wave with 2 m ≤ 8πr²/(gt²) ≤ 20 m'}; ` +
            `largest |h| ${m.peak.heightM.toExponential(2)} m at r ${f1(m.peak.rM)} m, highest crest ${m.crest.heightM.toExponential(2)} m at r ${f1(m.crest.rM)} m, ` +
            `nothing over 5 % beyond ${f1(m.frontM)} m (c·t = ${f1(SPRINGS_C * T)} m)`,
        );
        if (mode === 'dispersive') {
          expect(m.spans.length, `full waves at t = ${T} s`).toBeGreaterThanOrEqual(3);
          expect(off, `waves off 8πr²/(g t²) by more than ${d.tolerance * 100} % at t = ${T} s`).toEqual([]);
          seen.push(...m.spans.map((s) => s.expectedM));
        } else {
          // One ring, running out at c: its crest within 10 % of c·t, calm beyond it, and no train
          // of waves obeying deep water's relation inside it.
          expect(Math.abs(m.crest.rM / (SPRINGS_C * T) - 1), 'the crest against c·t').toBeLessThan(0.1);
          expect(m.frontM / (SPRINGS_C * T), 'where the water is calm again, over c·t').toBeLessThan(1.1);
          const holds = m.spans.length >= 3 && off.length === 0;
          expect(holds, `the springs at t = ${T} s should not follow deep water's rings`).toBe(false);
        }
      }
      if (mode === 'dispersive') {
        // The waves measured cover 2 to 20 m.
        expect(Math.min(...seen)).toBeLessThan(3);
        expect(Math.max(...seen)).toBeGreaterThan(15);
      }
    });

    test('Kelvin: the largest waves lie 19.5° ± 2° from the track at 3 m/s, nearer it at 9 m/s and nearer still at 12; each wake exact linear theory\'s', async ({ page, open }) => {
      dispersiveOnly(mode, 'the springs make a Mach cone, not a Kelvin wake: see the Mach cone test');
      const k = PLAN.kelvin;
      const holds = k.speeds.map((U) => holdSeconds(U, k.toM + HULL.halfLengthM, 'cusp'));
      budget(holds.reduce((a, h) => a + rampSteps() + steps(h) + 1, 0));
      await openSim(page, open, mode, PLAN.simSize);
      const angle = new Map<number, number>();
      for (const [n, U] of k.speeds.entries()) {
        await calm(page);
        const ran = await drive(page, U, holds[n]);
        const { field, boat } = await read(page);
        const m = measureKelvin(field, boat, U, HULL.halfLengthM, marginM(PLAN.simSize));
        angle.set(U, m.angle.angleDeg);
        console.log(
          `[${mode}] ${U} m/s after ${(ran * STEP_S).toFixed(1)} s: largest amplitude at ${f1(m.angle.angleDeg)}° (starboard ${f1(m.angle.starboardDeg)}°, port ${f1(m.angle.portDeg)}°, ` +
            `median ${f1(m.angle.medianDeg)}°); 5 % edge ${f1(m.wedge.edgeDeg)}° at ${f1(m.wedge.atM)} m behind the bow; Kelvin ${f1(W.KELVIN_DEG)}°, Mach for the springs ${U > SPRINGS_C ? f1(machDeg(U)) + '°' : 'none'}`,
        );
        expect(boat.speedMps).toBeCloseTo(U, 3);
        // The same run's wake and its edge against exact theory's, as the wedge tests do at 2
        // and 6 m/s: with these, 2, 3, 6, 9 and 12 m/s are checked.
        expectWedge(mode, U, field, boat, m.wedge);
      }
      expect(Math.abs(angle.get(3)! - k.expectDeg), 'the angle at 3 m/s against Kelvin\'s').toBeLessThan(k.toleranceDeg);
      expect(angle.get(9)!).toBeLessThan(angle.get(3)!);
      expect(angle.get(12)!).toBeLessThan(angle.get(9)!);
    });

    for (const U of PLAN.wedge.speeds) {
      test(`Kelvin: at ${U} m/s the wake is exact linear theory's, and the slope of its edge within 22° of the track`, async ({ page, open }) => {
        dispersiveOnly(mode, 'the springs make a Mach cone of asin(c/U): see the Mach cone test');
        // The springs' cone is narrower than 22° only above c/sin 22° ≈ 9.6 m/s.
        const w = PLAN.wedge;
        const hold = holdSeconds(U, w.toM - HULL.halfLengthM, 'cusp');
        budget(rampSteps() + steps(hold) + 1);
        await openSim(page, open, mode, PLAN.simSize);
        await drive(page, U, hold);
        const { field, boat } = await read(page);
        const m = measureKelvin(field, boat, U, HULL.halfLengthM, marginM(PLAN.simSize)).wedge;
        console.log(
          `[${mode}] ${U} m/s: |h| ≥ 5 % of ${m.peakM.toExponential(2)} m reaches ${f1(m.edgeDeg)}° (starboard ${f1(m.starboardDeg)}°, port ${f1(m.portDeg)}°) at ${f1(m.atM)} m behind the bow; ` +
            `90th percentile ${f1(m.p90Deg)}°; searched to ${f1(m.searchedDeg)}°`,
        );
        expect(m.peakM).toBeGreaterThan(0);
        expectWedge(mode, U, field, boat, m);
      });
    }

    test('Mach cone: the springs\' wake ends asin(c/U) from the track at 6, 9 and 12 m/s, its largest waves just inside', async ({ page, open }) => {
      // The finders checked on the sim's own water, where the answer is known: the springs' front
      // runs at c, so the disturbed water ends on the Mach line. Its largest crests are short waves
      // of a few cells, which the five-point stencil carries slower than c (at 9 m/s the largest
      // amplitude's 20° is the cone of waves at 0.86c, λ ≈ 3.4 cells), so they lie a little inside.
      test.skip(mode === 'dispersive', 'the springs only');
      const speeds = [6, 9, 12];
      const edge = { fromM: 40, toM: 90, threshold: 0.1 };
      const holds = speeds.map((U) => holdSeconds(U, edge.toM, 'cusp'));
      budget(holds.reduce((a, h) => a + rampSteps() + steps(h) + 1, 0));
      await openSim(page, open, mode, PLAN.simSize);
      for (const [n, U] of speeds.entries()) {
        await calm(page);
        await drive(page, U, holds[n]);
        const { field, boat } = await read(page);
        const m = measureKelvin(field, boat, U, HULL.halfLengthM, marginM(PLAN.simSize));
        const front = W.wedgeEdgeAngle(field, boat, { ...edge, apexAheadM: HULL.halfLengthM, marginM: marginM(PLAN.simSize) });
        console.log(
          `[${mode}] ${U} m/s: asin(c/U) = ${f1(machDeg(U))}°; the water ends (10 % of the peak, ${edge.fromM}–${edge.toM} m behind the bow) at ${f1(front.edgeDeg)}° ` +
            `(fitted slope ${f1(front.fitDeg)}°); largest amplitude at ${f1(m.angle.angleDeg)}° (starboard ${f1(m.angle.starboardDeg)}°, port ${f1(m.angle.portDeg)}°, ` +
            `median ${f1(m.angle.medianDeg)}°); the Kelvin test's 5 % edge ${f1(m.wedge.edgeDeg)}°`,
        );
        expect(Math.abs(front.edgeDeg - machDeg(U))).toBeLessThan(1);
        expect(Math.abs(front.fitDeg - machDeg(U))).toBeLessThan(1.5);
        expect(m.angle.angleDeg).toBeGreaterThan(machDeg(U) - 4.5);
        expect(m.angle.angleDeg).toBeLessThan(machDeg(U) + 1.5);
      }
    });

    for (const U of PLAN.transverse.speeds) {
      test(`transverse waves: at ${U} m/s the crests along the track are 2πU²/g apart, within 10 %`, async ({ page, open }) => {
        dispersiveOnly(mode, 'the springs make no transverse waves');
        const t = PLAN.transverse;
        const hold = holdSeconds(U, t.fromM + t.wavelengths * W.transverseWavelength(U) + HULL.halfLengthM, 'transverse');
        budget(rampSteps() + steps(hold) + 1);
        await openSim(page, open, mode, PLAN.simSize);
        await drive(page, U, hold);
        const { field, boat } = await read(page);
        const m = measureTransverse(field, boat, U, HULL.halfLengthM, marginM(PLAN.simSize));
        console.log(
          `[${mode}] ${U} m/s: crests every ${f1(m.spacingM)} m (mean ${f1(m.meanSpacingM)} m, crest to crest ${f1(m.crestSpacingM)} m), 2πU²/g = ${f1(m.expectedM)} m (×${m.ratio.toFixed(3)}); ` +
            `crossings at ${m.crossings.map(f1).join(', ')} m behind the stern`,
        );
        expect(Math.abs(m.ratio - 1)).toBeLessThan(t.tolerance);
      });
    }

    for (const U of PLAN.calmAhead.speeds) {
      test(`calm ahead: at ${U} m/s the energy 20–60 m ahead is under 1 % of that 10–40 m behind`, async ({ page, open }) => {
        // At 1 m/s the 0.5 m grid holds no wake (λ = 2πU²/g = 0.64 m, under two cells): both regions
        // are nearly empty and their ratio is noise (0.08 measured; exact theory's steady wake on
        // the same grid gives 0.31, the unit tests). Left out of issue 14 for that reason (it needs
        // cells of 0.16 m or less near the boat); an unexpected pass fails the run.
        test.fail(mode === 'dispersive' && U < 1.5, 'issue 14, left out: no resolvable wake at 1 m/s on 0.5 m cells');
        // The springs are calm ahead too: a boat faster than c outruns its waves, and a slower one
        // makes none (steady and slower than every wave, it only carries a local hump and hollow
        // along), once the start's ring has gone.
        const hold = Math.min(50, holdSeconds(U, 40, 'cusp'));
        budget(rampSteps() + steps(hold) + 1);
        await openSim(page, open, mode, PLAN.simSize);
        await drive(page, U, hold);
        const { field, boat } = await read(page);
        const m = measureCalmAhead(field, boat);
        console.log(
          `[${mode}] ${U} m/s after ${hold.toFixed(1)} s held: energy ahead ${m.ahead.energy.toExponential(2)}, behind ${m.behind.energy.toExponential(2)} m⁴/s² (ratio ${m.ratio.toExponential(2)}; ` +
            `potential/kinetic ahead ${m.ahead.potential.toExponential(1)}/${m.ahead.kinetic.toExponential(1)}, behind ${m.behind.potential.toExponential(1)}/${m.behind.kinetic.toExponential(1)})`,
        );
        expect(m.behind.energy).toBeGreaterThan(0);
        expect(m.ratio).toBeLessThan(PLAN.calmAhead.maxRatio);
      });
    }

    test('volume: the mean level drifts less than 0.1 mm while a hump\'s waves are inside the domain', async ({ page, open }) => {
      const v = PLAN.volume;
      budget(steps(v.seconds) + 10, v.simSize);
      await openSim(page, open, mode, v.simSize);
      const levels = await page.evaluate(
        ([A, sigma, every, reads, band]) => {
          const wf = window.wakefield!;
          const w = wf.readWater();
          const c = w.size / 2; // the boat's cell: the domain is centred on it
          for (let j = 0; j < w.size; j++) {
            for (let i = 0; i < w.size; i++) {
              const r2 = ((i - c) ** 2 + (j - c) ** 2) * w.cellSizeM ** 2;
              w.height[j * w.size + i] = A * Math.exp(-r2 / (2 * sigma * sigma));
            }
          }
          wf.writeWater(w);
          const out: { mean: number; edge: number; max: number }[] = [];
          for (let n = 0; n <= reads; n++) {
            if (n) wf.step(every);
            const r = wf.readWater();
            let s = 0, edge = 0, max = 0;
            for (let j = 0; j < r.size; j++) {
              for (let i = 0; i < r.size; i++) {
                const h = r.height[j * r.size + i];
                s += h;
                max = Math.max(max, Math.abs(h));
                if (Math.min(i, j, r.size - 1 - i, r.size - 1 - j) < band) edge = Math.max(edge, Math.abs(h));
              }
            }
            out.push({ mean: s / r.height.length, edge, max });
          }
          return out;
        },
        [v.amplitudeM, v.sigmaM, steps(v.readEveryS), Math.round(v.seconds / v.readEveryS), defaultSimParams(v.simSize).spongeCells] as const,
      );
      const area = (v.simSize * 0.5) ** 2;
      const humpMean = humpVolume(v.amplitudeM, v.sigmaM) / area;
      const drift = levels.map((l) => l.mean - levels[0].mean);
      console.log(
        `[${mode}] mean level ${(levels[0].mean * 1000).toFixed(4)} mm at the start (the hump's ${(humpMean * 1000).toFixed(4)} mm); drift every ${v.readEveryS} s: ` +
          `${drift.map((x) => (x * 1000).toFixed(4)).join(', ')} mm; largest |h| in the absorbing band ${Math.max(...levels.map((l) => l.edge)).toExponential(1)} m (of ${levels[0].max.toFixed(2)} m)`,
      );
      expect(Math.abs(levels[0].mean / humpMean - 1)).toBeLessThan(0.01);
      for (const x of drift) expect(Math.abs(x)).toBeLessThan(v.maxDriftM);
    });
  });
}
