import { test, expect } from '@playwright/test';
import * as W from '../wake-analysis.ts';
import { PLAN, measureKelvin } from '../wake-physics-plan.ts';
import { HULL, MACH_EDGE, MACH_SPEEDS, calmAheadTest, f1, machDeg, marginM, runFor } from '../physics-checks.ts';

// The report's springs in Node (tests/physics-checks.ts): the page's spring step on its CPU twin
// at 512², which tests/browser/sim.spec.ts holds the GPU to.

test.describe.configure({ timeout: 600_000 });

test('Mach cone: the springs\' wake ends asin(c/U) from the track at 6, 9 and 12 m/s, its largest waves just inside', () => {
  // The finders checked on the sim's own water, where the answer is known: the springs' front
  // runs at c, so the disturbed water ends on the Mach line. Its largest crests are short waves
  // of a few cells, which the five-point stencil carries slower than c (at 9 m/s the largest
  // amplitude's 20° is the cone of waves at 0.86c, λ ≈ 3.4 cells), so they lie a little inside.
  for (const U of MACH_SPEEDS) {
    const { field, boat } = runFor('springs', U, 'mach');
    const m = measureKelvin(field, boat, U, HULL.halfLengthM, marginM(PLAN.simSize));
    const front = W.wedgeEdgeAngle(field, boat, { ...MACH_EDGE, apexAheadM: HULL.halfLengthM, marginM: marginM(PLAN.simSize) });
    console.log(
      `[springs] ${U} m/s: asin(c/U) = ${f1(machDeg(U))}°; the water ends (10 % of the peak, ${MACH_EDGE.fromM}–${MACH_EDGE.toM} m behind the bow) at ${f1(front.edgeDeg)}° ` +
        `(fitted slope ${f1(front.fitDeg)}°); largest amplitude at ${f1(m.angle.angleDeg)}° (starboard ${f1(m.angle.starboardDeg)}°, port ${f1(m.angle.portDeg)}°, ` +
        `median ${f1(m.angle.medianDeg)}°); the Kelvin test's 5 % edge ${f1(m.wedge.edgeDeg)}°`,
    );
    expect(Math.abs(front.edgeDeg - machDeg(U))).toBeLessThan(1);
    expect(Math.abs(front.fitDeg - machDeg(U))).toBeLessThan(1.5);
    expect(m.angle.angleDeg).toBeGreaterThan(machDeg(U) - 4.5);
    expect(m.angle.angleDeg).toBeLessThan(machDeg(U) + 1.5);
  }
});

for (const U of PLAN.calmAhead.speeds) calmAheadTest('springs', U);
