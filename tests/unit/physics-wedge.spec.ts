import { test } from '@playwright/test';
import { PLAN } from '../wake-physics-plan.ts';
import { calmAheadTest, wedgeTest } from '../physics-checks.ts';

// Deep water in Node (tests/physics-checks.ts): the wake against exact linear theory at 2 and
// 6 m/s, and calm ahead at 2 m/s, on the dispersive step's CPU twin at 512².

test.describe.configure({ timeout: 600_000 });

for (const U of PLAN.wedge.speeds) wedgeTest(U);
calmAheadTest('dispersive', 2);
