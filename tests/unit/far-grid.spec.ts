import { test, expect } from '@playwright/test';
import { FAR_BEHIND, FAR_EVERY, farParams } from '../../src/sim/far-grid.ts';
import { TrackBehind } from '../../src/sim/track.ts';
import { Domain, FINE_BEHIND } from '../../src/sim/domain.ts';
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

test('the white water and the slick spread as fast in the far field as in the fine one (m²/s)', () => {
  for (const size of [128, 256, 512, 1024]) {
    const fine = defaultSimParams(size);
    const far = farParams(fine)!;
    // Diffusivity of a step that moves a share d of the difference to the 4 neighbours' mean: d·Δx²/(4·Δt).
    const diffusivity = (p: typeof fine) => (p.sprayDiffusion * p.cellSizeM ** 2) / (4 * p.dtS);
    expect(diffusivity(far.params) / diffusivity(fine), `${size}²`).toBeCloseTo(1, 12);
  }
});

test('the far domain sits back along the track: straight astern on a straight run, on the arc in a turn', () => {
  const track = new TrackBehind();
  // At rest, never moved: straight back along the heading.
  track.add(10, 20, 0.3);
  const [rx, rz] = track.behind(10, 20, 0.3, 85);
  expect(rx).toBeCloseTo(10 + 85 * Math.sin(0.3), 9);
  expect(rz).toBeCloseTo(20 + 85 * Math.cos(0.3), 9);
  // A straight run of 200 m at heading 0 (toward −z): 85 m back is 85 m astern.
  track.reset();
  for (let s = 0; s <= 200; s += 0.15) track.add(0, -s, 0);
  const [sx, sz] = track.behind(0, -200, 0, 85);
  expect(sx).toBeCloseTo(0, 9);
  expect(sz).toBeCloseTo(-115, 6);
  // Shorter than 85 m so far: on past the track's start, straight back along the heading there.
  track.reset();
  for (let s = 0; s <= 30; s += 0.15) track.add(0, -s, 0);
  expect(track.behind(0, -30, 0, 85)[1]).toBeCloseTo(55, 6);
  // Half a circle of radius 40 m from (40, 0) about the origin (arc 125.7 m): 85 m back along
  // the arc, within the chords' error (0.5 m steps), not 85 m behind the final heading.
  track.reset();
  const R = 40;
  let end: [number, number, number] = [R, 0, 0];
  for (let a = 0; a <= Math.PI + 1e-9; a += 0.003) {
    end = [R * Math.cos(a), R * Math.sin(a), a];
    track.add(end[0], end[1], end[2]);
  }
  const [cx, cz] = track.behind(end[0], end[1], end[2], 85);
  const back = Math.PI - 85 / R;
  expect(Math.hypot(cx - R * Math.cos(back), cz - R * Math.sin(back))).toBeLessThan(0.3);
});

test('a jump of more than a few metres (setBoat) starts the track again, so the domain goes straight astern of the new place', () => {
  const track = new TrackBehind();
  for (let s = 0; s <= 100; s += 0.15) track.add(0, -s, 0);
  track.add(300, 0, 0);
  const [x, z] = track.behind(300, 0, 0, 40);
  expect(x).toBeCloseTo(300, 9);
  expect(z).toBeCloseTo(40, 9);
});

test('the fine domain lies FINE_BEHIND of its width astern on a straight run, centred on the boat with no share', () => {
  const d = new Domain(256, 0.5, FINE_BEHIND);
  d.reset(0, 0, 0);
  for (let s = 0; s <= 400; s++) d.update(0, -0.15 * s, 0);
  // Heading 0 runs toward −z: the centre (origin + half the 128 m) is 128/6 m astern, at +z,
  // to the nearest cell.
  expect(Math.abs(d.originZ + 64 - (-60 + 128 / 6))).toBeLessThanOrEqual(0.25);
  expect(d.originX + 64).toBeCloseTo(0, 9);
  const centred = new Domain(256, 0.5);
  centred.update(10, -60, 0);
  expect([centred.originX + 64, centred.originZ + 64]).toEqual([10, -60]);
});
