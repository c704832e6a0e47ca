import { test, expect, expectReady, readWater } from './fixtures.ts';
import * as W from '../wake-analysis.ts';
import { PLAN, holdSeconds, holdThrottle, kelvinWindowM } from '../wake-physics-plan.ts';
import { CpuWater, steps } from '../cpu-water.ts';
import { HULL, f1, marginM } from '../physics-checks.ts';

// The water's physics end to end, on the GPU: the page's dispersive sim at the 'low' grid, read
// back. The physics itself is proved in Node on the sim's CPU twin (tests/unit/physics-*.spec.ts:
// the wake is exact linear theory's, at the damping that theory is solved at, PLAN.checkDampingPerS)
// and tests/browser/sim.spec.ts holds the GPU step to that twin; this test checks the whole
// path once (the page's boat, domain, forcing, damping and read-back) against physics and the twin.

test('Kelvin end to end: at 3 m/s the GPU\'s wake lies at 19.5° ± 2°, and is the CPU twin\'s', async ({ page, open }) => {
  const e = PLAN.endToEnd;
  const U = e.speedMps;
  const hold = holdSeconds(U, e.toM + HULL.halfLengthM, 'cusp');
  test.setTimeout(240_000);
  await open({ clock: 'manual', quality: 'low', simSize: e.simSize, hud: false, controls: false, waves: 'dispersive' });
  await expectReady(page);
  // The cosine ramp of the Node runs (tests/cpu-water.ts, drive), through the page's API.
  const ramp = steps(PLAN.rampS);
  const schedule: { speedMps: number; throttle: number }[] = [];
  for (let s = 0; s < ramp; s += 6) {
    const u = U * 0.5 * (1 - Math.cos(Math.PI * Math.min(1, (s + 6) / ramp)));
    schedule.push({ speedMps: u, throttle: holdThrottle(u) });
  }
  await page.evaluate((legs) => {
    const wf = window.wakefield!;
    for (const leg of legs) {
      wf.setBoat(leg);
      wf.step(6);
    }
  }, schedule);
  await page.evaluate(([u, t]) => window.wakefield!.setBoat({ speedMps: u, throttle: t }), [U, holdThrottle(U)] as const);
  for (let left = steps(hold); left > 0; left -= 600) await page.evaluate((k) => window.wakefield!.step(k), Math.min(600, left));
  const { field, boat } = await readWater(page);
  const twin = new CpuWater('dispersive', e.simSize, { whiteWater: false }).drive(U, PLAN.rampS, [hold])[0]!;
  const margin = marginM(e.simSize);
  const angle = W.largestAmplitudeAngle(field, boat, { fromM: e.fromM, toM: e.toM, apexAheadM: -HULL.halfLengthM, windowM: kelvinWindowM(U), maxAngleDeg: 60, marginM: margin });
  const region = { alongFromM: HULL.halfLengthM - e.match.toM, alongToM: HULL.halfLengthM - e.match.fromM, halfWidthM: e.match.halfWidthM, marginAM: margin };
  const cpu = W.compareWakes(field, boat, twin.field, twin.boat, { ...region, marginBM: margin });
  console.log(
    `GPU at ${e.simSize}², ${U} m/s after ${f1(PLAN.rampS + hold)} s: largest amplitude ${e.fromM}–${e.toM} m behind the stern at ${f1(angle.angleDeg)}° (Kelvin ${f1(W.KELVIN_DEG)}°); ` +
      `${e.match.fromM}–${e.match.toM} m behind the bow: correlation ${cpu.correlation.toFixed(5)} with the CPU twin (${(100 * cpu.relativeRms).toFixed(2)} %)`,
  );
  expect(boat.x).toBe(twin.boat.x);
  expect(boat.z).toBe(twin.boat.z);
  expect(Math.abs(angle.angleDeg - W.KELVIN_DEG)).toBeLessThan(e.toleranceDeg);
  expect(cpu.correlation).toBeGreaterThan(0.999);
  expect(cpu.relativeRms).toBeLessThan(0.02);
});
