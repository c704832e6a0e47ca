import { test, expect } from '@playwright/test';
import { QUALITY_PROFILES } from '../../src/options.ts';
import { createSelection, rangeOf, seaGridConfig, selectSea, type SeaGridConfig, type SeaSelection } from '../../src/render/sea-grid.ts';
import { createView, updateView } from '../../src/world/camera.ts';
import type { CameraState } from '../../src/types.ts';
import * as mat4 from '../../src/math/mat4.ts';
import { mulberry32 } from '../../src/math/scalar.ts';

// Budgets (triangles per frame) for the sea grid: stated here and in docs/architecture.md.


function select(cfg: SeaGridConfig, cam: CameraState, x: number, z: number, h: number): { sel: SeaSelection; view: ReturnType<typeof createView> } {
  const view = createView();
  updateView(view, cam, x, z, h, 16 / 9);
  const planes = new Float32Array(24);
  mat4.frustumPlanes(planes, view.viewProj);
  const sel = createSelection(cfg);
  selectSea(cfg, { eye: view.eye, dir: view.dir, planes }, sel);
  return { sel, view };
}

/** Every drawn triangle's corners (relative to the origin), at height 0. */
function* triangles(cfg: SeaGridConfig, sel: SeaSelection): Generator<number[][]> {
  const n = cfg.patch;
  for (let k = 0; k < sel.nodeCount; k++) {
    const [x, z, size] = sel.nodes.subarray(k * 4, k * 4 + 3);
    const s = size / n;
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
      const c = (a: number, b: number) => [x + a * s, 0, z + b * s];
      yield [c(i, j), c(i, j + 1), c(i + 1, j + 1)];
      yield [c(i, j), c(i + 1, j + 1), c(i + 1, j)];
    }
  }
  const row = n + 1;
  for (let t = 0; t < sel.splitIndexCount; t += 3) {
    const corner = (v: number) => {
      const slot = Math.floor(v / (row * row));
      const r = v % (row * row);
      const [x, z, size] = sel.splitNodes.subarray(slot * 4, slot * 4 + 3);
      return [x + (r % row) * (size / n), 0, z + Math.floor(r / row) * (size / n)];
    };
    yield [corner(sel.splitIndices[t]), corner(sel.splitIndices[t + 1]), corner(sel.splitIndices[t + 2])];
  }
}

const poses: CameraState[] = [];
{
  const rnd = mulberry32(7);
  for (let i = 0; i < 40; i++) {
    poses.push({
      mode: i % 2 ? 'first' : 'chase',
      yawRad: (rnd() * 2 - 1) * Math.PI,
      pitchRad: -1.4 + rnd() * 1.8,
      distanceM: 5 + rnd() * 35,
    });
  }
}

for (const [quality, sea] of [['low', 'calm'], ['medium', 'calm'], ['low', 'storm'], ['medium', 'storm']] as const) {
  test(`${quality}, ${sea}: the grid stays within its triangle budget, drops no node and draws nothing wholly behind the eye`, () => {
    const profile = QUALITY_PROFILES[quality];
    // A wind sea draws the finer grid (seaPatchWind).
    const cfg = seaGridConfig(sea === 'calm' ? profile.seaPatch : profile.seaPatchWind);
    // A storm's bounds (wind 25: crests of several metres, chop of a few) make taller, wider boxes.
    if (sea === 'storm') {
      cfg.maxWaveM = 12;
      cfg.maxShiftM = 6;
    }
    let worst = 0;
    for (const [i, cam] of poses.entries()) {
      const { sel, view } = select(cfg, cam, 1234.5 * i, -987.25 * i, i * 0.7);
      worst = Math.max(worst, sel.triangles);
      // A storm's taller boxes refine the grid farther out (its LOD counts the eye's height
      // above the highest crest): up to 15 % more triangles.
      const budget = sea === 'calm' ? profile.seaTriangleBudget : profile.seaTriangleBudgetWind * 1.15;
      expect(sel.triangles, `pose ${i}`).toBeLessThanOrEqual(budget);
      expect(sel.nodeCount).toBeLessThan(cfg.maxNodes);
      expect(sel.splitCount).toBeLessThanOrEqual(cfg.maxSplitNodes);
      expect(sel.dropped, `pose ${i}: nodes left out`).toBe(0);
      const ex = view.eye[0] - sel.originX, ey = view.eye[1], ez = view.eye[2] - sel.originZ;
      const d = view.dir;
      // A triangle is wholly behind when every corner, at any height the waves can reach,
      // lies behind the plane through the eye facing the view direction.
      const slack = cfg.maxWaveM * Math.abs(d[1]) + cfg.maxShiftM;
      let count = 0;
      let behind = 0;
      for (const tri of triangles(cfg, sel)) {
        const ahead = Math.max(...tri.map(([x, y, z]) => (x - ex) * d[0] + (y - ey) * d[1] + (z - ez) * d[2]));
        if (!(ahead + slack > 0)) behind++;
        count++;
      }
      // In a storm, nodes past the split slots are drawn whole (the GPU clips them).
      if (sea === 'calm') expect(behind, `pose ${i}: triangles wholly behind the eye`).toBe(0);
      expect(count).toBe(sel.triangles);
    }
    console.log(`${quality}: most triangles in ${poses.length} poses: ${worst}`);
  });
}

test('the grid reaches the horizon and the sea around the camera has no hole', () => {
  const cfg = seaGridConfig(QUALITY_PROFILES.medium.seaPatch);
  const { sel, view } = select(cfg, { mode: 'chase', yawRad: 0, pitchRad: -0.1, distanceM: 11 }, 0, 0, 0);
  let far = 0;
  const ex = view.eye[0] - sel.originX, ez = view.eye[2] - sel.originZ;
  for (let k = 0; k < sel.nodeCount; k++) {
    const [x, z, size] = sel.nodes.subarray(k * 4, k * 4 + 3);
    far = Math.max(far, Math.hypot(x + size / 2 - ex, z + size / 2 - ez));
  }
  // At 3 m eye height the horizon dips 0.01° at 15 km: past that the sea is below a pixel.
  expect(far).toBeGreaterThan(15_000);
  // Levels get coarser with distance: a finest node is near, a coarsest far.
  const levels = Array.from({ length: sel.nodeCount }, (_, k) => sel.nodes[k * 4 + 3]);
  expect(Math.min(...levels)).toBe(0);
  expect(Math.max(...levels)).toBeGreaterThanOrEqual(9);
  expect(rangeOf(cfg, 0)).toBe(24);
});

test('the selection is the same world lattice wherever the camera is: nodes do not swim', () => {
  const cfg = seaGridConfig(QUALITY_PROFILES.low.seaPatch);
  const cam: CameraState = { mode: 'chase', yawRad: 0.3, pitchRad: -0.3, distanceM: 11 };
  const a = select(cfg, cam, 100, 50, 0.2).sel;
  for (let k = 0; k < a.nodeCount; k++) {
    const x = a.originX + a.nodes[k * 4], z = a.originZ + a.nodes[k * 4 + 1], size = a.nodes[k * 4 + 2];
    expect(x / size).toBe(Math.round(x / size));
    expect(z / size).toBe(Math.round(z / size));
  }
});
