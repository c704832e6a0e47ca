import { test, expect } from '@playwright/test';
import { FAR_BEHIND, FAR_EVERY, farParams } from '../../src/sim/far-grid.ts';
import { defaultSimParams, validateSimParams } from '../../src/sim/params.ts';

// The far field's grid (src/sim/far-field.ts; docs/wake.md, "The far wake").

test('the far grid: as many cells as the fine one, a whole number of fine cells each, 300 m and more astern inside its band', () => {
  for (const [size, cell] of [[128, 4], [256, 2], [512, 1], [1024, 1]] as const) {
    const fine = defaultSimParams(size);
    const far = farParams(fine)!;
    expect(far, `a far field for a ${size}² sim`).not.toBeNull();
    expect(far.params.size).toBe(size);
    expect(far.params.cellSizeM).toBe(cell);
    expect(far.params.cellSizeM / fine.cellSizeM).toBe(far.ratio);
    expect(far.params.dtS).toBeCloseTo(FAR_EVERY * fine.dtS, 12);
    validateSimParams(far.params);
    const span = far.params.size * far.params.cellSizeM;
    const astern = span / 2 + FAR_BEHIND * span - far.params.spongeCells * far.params.cellSizeM;
    expect(astern, `${size}²: reach astern`).toBeGreaterThanOrEqual(300);
    // Ahead it still covers the fine domain, so the two meet wherever the fine one ends.
    const ahead = span / 2 - FAR_BEHIND * span - far.params.spongeCells * far.params.cellSizeM;
    expect(ahead, `${size}²: reach ahead`).toBeGreaterThan((size * fine.cellSizeM) / 2);
  }
  // Too small a fine domain to hand a wake on: no far field.
  expect(farParams(defaultSimParams(64))).toBeNull();
});
