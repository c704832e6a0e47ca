import { test, expect } from '@playwright/test';
import * as W from '../wake-analysis.ts';
import { PLAN, measureKelvin } from '../wake-physics-plan.ts';
import { HOLDS, HULL, SPRINGS_C, calmAheadTest, expectWedge, f1, machDeg, marginM, runFor, transverseTest } from '../physics-checks.ts';

// Deep water in Node (tests/physics-checks.ts): the page's dispersive step on its CPU twin at
// 512² (the 'medium' grid), which tests/browser/sim.spec.ts holds the GPU to.

test.describe.configure({ timeout: 600_000 });

test('Kelvin: the largest waves lie 19.5° ± 2° from the track at 3 m/s, nearer it at 9 m/s and nearer still at 12; each wake exact linear theory\'s', () => {
  const k = PLAN.kelvin;
  const angle = new Map<number, number>();
  for (const U of k.speeds) {
    const { field, boat } = runFor('dispersive', U, 'kelvin');
    const m = measureKelvin(field, boat, U, HULL.halfLengthM, marginM(PLAN.simSize));
    angle.set(U, m.angle.angleDeg);
    console.log(
      `[dispersive] ${U} m/s after ${f1(PLAN.rampS + HOLDS.kelvin(U))} s: largest amplitude at ${f1(m.angle.angleDeg)}° (starboard ${f1(m.angle.starboardDeg)}°, port ${f1(m.angle.portDeg)}°, ` +
        `median ${f1(m.angle.medianDeg)}°); 5 % edge ${f1(m.wedge.edgeDeg)}° at ${f1(m.wedge.atM)} m behind the bow; Kelvin ${f1(W.KELVIN_DEG)}°, Mach for the springs ${U > SPRINGS_C ? f1(machDeg(U)) + '°' : 'none'}`,
    );
    expect(boat.speedMps).toBeCloseTo(U, 3);
    // The same run's wake and its edge against exact theory's, as the wedge tests do at 2 and
    // 6 m/s: with these, 2, 3, 6, 9 and 12 m/s are checked.
    expectWedge('dispersive', U, field, boat, m.wedge);
  }
  expect(Math.abs(angle.get(3)! - k.expectDeg), 'the angle at 3 m/s against Kelvin\'s').toBeLessThan(k.toleranceDeg);
  expect(angle.get(9)!).toBeLessThan(angle.get(3)!);
  expect(angle.get(12)!).toBeLessThan(angle.get(9)!);
});

transverseTest(3);
calmAheadTest('dispersive', 12);
