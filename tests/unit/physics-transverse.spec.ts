import { test } from '@playwright/test';
import { calmAheadTest, transverseTest } from '../physics-checks.ts';

// Deep water in Node (tests/physics-checks.ts): the transverse crests at 4 and 5 m/s (3 m/s is
// physics-kelvin's run) and calm ahead at 4 and 8 m/s, on the dispersive step's CPU twin at 512².

test.describe.configure({ timeout: 600_000 });

transverseTest(4);
transverseTest(5);
calmAheadTest('dispersive', 4);
calmAheadTest('dispersive', 8);
