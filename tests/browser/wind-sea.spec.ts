import type { Page } from '@playwright/test';
import { test, expect, expectReady, drawnPixels } from './fixtures.ts';

// The wind sea on the page: wind 0 flat, seaHeightAt against the drawn surface, and the
// pictures. Its statistics against Pierson–Moskowitz are unit-tested on the same CPU fields
// (tests/unit/wind-sea.spec.ts), and the boat's ride on it too (tests/unit/world.spec.ts).

type WF = NonNullable<Window['wakefield']>;

async function run<T>(page: Page, script: (wf: WF, arg: never) => T, arg?: unknown): Promise<T> {
  return page.evaluate(`(${script.toString()})(window.wakefield, ${JSON.stringify(arg ?? null)})`) as Promise<T>;
}

test('wind 0 is a flat sea away from the wake (σ < 1 mm)', async ({ page, open }) => {
  await open({ clock: 'manual', quality: 'low', simSize: 64, hud: false, controls: false, wind: 0 });
  await expectReady(page);
  const sigma = await run(page, (wf) => {
    wf.step(120);
    let s2 = 0, n = 0;
    for (let j = 0; j < 20; j++) for (let i = 0; i < 20; i++) {
      const h = wf.seaHeightAt(200 + i * 10, -300 + j * 10);
      s2 += h * h;
      n++;
    }
    return Math.sqrt(s2 / n);
  });
  console.log(`wind 0: σ of seaHeightAt ${sigma} m`);
  expect(sigma).toBeLessThan(1e-3);
});


test('seaHeightAt is the drawn surface: the drawn positions under 20 pixels near a low camera, wind 8 and a spreading wake, within 2 cm', async ({ page, open }) => {
  test.setTimeout(240_000);
  const script = (wf: WF) => {
    wf.setBoat({ throttle: 0.6, rudder: 0.3 });
    wf.step(360);
    // Stopped, and 4 s on: the wake stays, spreading, and the hull's steep near field is gone.
    // (The drawn wake is the sim's smoothed to what the 1 m grid carries, and seaHeightAt reads
    // the same; running at 7.5 m/s, points 2 m from the hull were up to 5 cm off.)
    wf.setBoat({ throttle: 0, rudder: 0, speedMps: 0 });
    wf.step(240);
    wf.setCamera({ mode: 'chase', yawRad: 2.2, pitchRad: -0.18, distanceM: 9 });
    wf.step(1);
  };
  const base = { clock: 'manual', quality: 'low', hud: false, controls: false, wind: 8, seed: 9 };
  // Two pages with the same seed and calls hold the same sea: one draws x, z, the other the height.
  await open({ ...base, debug: 'surface-xz' });
  await expectReady(page);
  await run(page, script);
  const xz = await drawnPixels(page);
  await open({ ...base, debug: 'surface-y' });
  await expectReady(page);
  await run(page, script);
  const y = await drawnPixels(page);
  const boat = await run(page, (wf) => wf.boat);
  const points: { x: number; z: number; y: number }[] = [];
  const unpack = (hi: number, lo: number) => (hi * 256 + lo) / 65535;
  // 20 pixels from a lattice over the lower part of the canvas, where the sea is near, away
  // from the hull (5 m from its centre, 2.8 m past its ends): nearer, the wake's 0.5 m cells are finer than the 1 m grid
  // (and the hull hides that water).
  const unwrap = (v: number, ref: number) => v + 256 * Math.round((ref - v) / 256);
  // Rows from the bottom up: the grid's finest level (1 m) reaches about 14 m from the eye;
  // past it the spacing is 2 m and the drawn sea is coarser than seaHeightAt (docs/physics.md).
  for (let j = 0; j < 7 && points.length < 20; j++) for (let i = 0; i < 12 && points.length < 20; i++) {
    const px = Math.round(((i + 0.5) / 12) * xz.w), py = Math.round(xz.h * (0.97 - 0.06 * j));
    const k = (py * xz.w + px) * 4;
    // Black: no sea drawn there.
    if (xz.data[k]! + xz.data[k + 1]! + xz.data[k + 2]! === 0) continue;
    // x, z mod 256 m, unwrapped about the boat.
    const p = {
      x: unwrap(unpack(xz.data[k]!, xz.data[k + 1]!) * 256, boat.x),
      z: unwrap(unpack(xz.data[k + 2]!, y.data[k + 2]!) * 256, boat.z),
      y: unpack(y.data[k]!, y.data[k + 1]!) * 64 - 32,
    };
    if (Math.hypot(p.x - boat.x, p.z - boat.z) >= 5) points.push(p);
  }
  expect(points.length).toBe(20);
  const api = await run(page, (wf, pts: { x: number; z: number }[]) => pts.map((p) => wf.seaHeightAt(p.x, p.z)), points);
  const err = points.map((p, i) => Math.abs(p.y - api[i]!));
  const spread = Math.max(...points.map((p) => p.y)) - Math.min(...points.map((p) => p.y));
  console.log(`drawn against seaHeightAt at 20 pixels: largest difference ${(Math.max(...err) * 100).toFixed(2)} cm, mean ${((err.reduce((a, b) => a + b, 0) / err.length) * 100).toFixed(2)} cm; the heights span ${spread.toFixed(2)} m; distances from the boat ${points.map((p) => Math.hypot(p.x - boat.x, p.z - boat.z).toFixed(0)).join(' ')} m`);
  // A sea with waves in it (not a test that passes on flat water).
  expect(spread).toBeGreaterThan(0.2);
  for (const e of err) expect(e).toBeLessThan(0.02);
});

test('under a wind sea the wake is drawn box-filtered to the grid\'s spacing, as a trilinear tap of its mip chain, and seaHeightAt reads it so', async ({ page, open }) => {
  // A 1 m spike in one cell, 10 m abeam of the boat, against calm water, both at the same
  // instant (so the wind sea cancels out): seaHeightAt's difference is the drawn wake, which at
  // 'low' is level 2.5 of the surface's box-filtered chain (1 m grid / 0.5 m cells = 4 cells, half
  // a level more: src/render/drawn-wake.ts, drawnWakeLod), a blend of 4×4 and 8×8 means, bilinear.
  test.setTimeout(120_000);
  await open({ clock: 'manual', quality: 'low', hud: false, controls: false, wind: 5, simSize: 128 });
  await expectReady(page);
  const r = await run(page, (wf) => {
    wf.step(1);
    const w = wf.readWater();
    const n = w.size;
    const ci = Math.round((wf.boat.x + 10 - w.originX) / w.cellSizeM), cj = Math.round((wf.boat.z - w.originZ) / w.cellSizeM);
    const pts: { x: number; z: number }[] = [];
    for (let k = 0; k < 24; k++) pts.push({ x: w.originX + (ci + ((k * 7) % 13) * 0.37 - 2.2) * w.cellSizeM, z: w.originZ + (cj + ((k * 5) % 11) * 0.41 - 2.1) * w.cellSizeM });
    const at = () => pts.map((p) => wf.seaHeightAt(p.x, p.z));
    w.height.fill(0);
    w.velocity.fill(0);
    w.spray.fill(0);
    wf.writeWater(w);
    const calm = at();
    w.height[cj * n + ci] = 1;
    wf.writeWater(w);
    const spiked = at();
    return { n, cell: w.cellSizeM, originX: w.originX, originZ: w.originZ, ci, cj, pts, drawn: spiked.map((v, k) => v - calm[k]!) };
  });
  // The same on the CPU: level l's texel (I, J) is the mean of the 2^l × 2^l cells from
  // (I·2^l, J·2^l); a tap is bilinear between texel centres (clamped at the edge).
  const level = (l: number) => {
    const m = r.n >> l, b = 1 << l;
    return (I: number, J: number) => {
      const i = Math.min(Math.max(I, 0), m - 1), j = Math.min(Math.max(J, 0), m - 1);
      return r.ci >= i * b && r.ci < (i + 1) * b && r.cj >= j * b && r.cj < (j + 1) * b ? 1 / (b * b) : 0;
    };
  };
  const tap = (l: number, u: number, v: number) => {
    const m = r.n >> l, f = level(l);
    const x = u * m - 0.5, y = v * m - 0.5, i = Math.floor(x), j = Math.floor(y), a = x - i, c = y - j;
    return (1 - c) * ((1 - a) * f(i, j) + a * f(i + 1, j)) + c * ((1 - a) * f(i, j + 1) + a * f(i + 1, j + 1));
  };
  const expected = r.pts.map((p) => {
    const u = ((p.x - r.originX) / r.cell + 0.5) / r.n, v = ((p.z - r.originZ) / r.cell + 0.5) / r.n;
    return 0.5 * tap(2, u, v) + 0.5 * tap(3, u, v);
  });
  const err = r.drawn.map((d, k) => Math.abs(d - expected[k]!));
  console.log(`drawn wake of a 1 m one-cell spike at 24 points: ${r.drawn.map((d) => d.toFixed(4)).join(' ')}; largest difference from the box-filtered level 2.5 ${Math.max(...err).toExponential(1)} m`);
  // Half floats: 1/16 and 1/64 m are exact, the blends within 1e-4 m (measured: 3e-8 m).
  for (const e of err) expect(e).toBeLessThan(2e-4);
  // Smoothed, not the cell itself (1 m): no point sees more than the 4×4 mean; and there.
  expect(Math.max(...r.drawn)).toBeLessThan(1 / 16 + 1e-4);
  expect(Math.max(...r.drawn)).toBeGreaterThan(0.01);
});

test.describe('pictures', () => {
  for (const wind of [0, 5, 15]) {
    test(`wind ${wind}: chase and first person`, async ({ page, open }) => {
      test.setTimeout(180_000);
      await open({ clock: 'manual', quality: 'low', hud: false, controls: false, wind, seed: 2 });
      await expectReady(page);
      await run(page, (wf) => {
        wf.setBoat({ throttle: 0.5 });
        wf.step(240);
        wf.setCamera({ mode: 'chase', yawRad: 0.5, pitchRad: -0.2, distanceM: 12 });
        wf.step(1);
      });
      await expect(page.locator('canvas')).toHaveScreenshot(`wind${wind}-chase.png`);
      await run(page, (wf) => {
        wf.setCamera({ mode: 'first', yawRad: 0.3, pitchRad: -0.08 });
        wf.step(1);
      });
      await expect(page.locator('canvas')).toHaveScreenshot(`wind${wind}-first.png`);
    });
  }

  test('wind 12: down the wind to the horizon, no repeated pattern', async ({ page, open }) => {
    test.setTimeout(180_000);
    await page.setViewportSize({ width: 640, height: 360 });
    await open({ clock: 'manual', quality: 'low', hud: false, controls: false, wind: 12, seed: 2 });
    await expectReady(page);
    await run(page, (wf) => {
      // The wind from 225° blows toward (+x, −z); heading −π/4 points the bow (and the camera) that way.
      wf.setBoat({ headingRad: -Math.PI / 4 });
      wf.step(60);
      wf.setCamera({ mode: 'chase', yawRad: 0, pitchRad: -0.06, distanceM: 8 });
      wf.step(1);
    });
    await expect(page.locator('canvas')).toHaveScreenshot('wind12-downwind-horizon.png');
  });
});
