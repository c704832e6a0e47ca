import { test, expect, expectReady, expectView, calmWater } from './fixtures.ts';

// The wake as a person sees it, each picture a baseline that was looked at against what
// photographs of small boats' wakes show (docs/wake.md): at 1280×720 and 'low', straight at
// throttle 0.6 (about 9 m/s) and then 4 s of a full-throttle turn, at wind 0 and at wind 5, from
// the chase camera looking back, from above, from the helm looking back, and over the turn; at
// wind 0 also the sea away from the boat with the water cleared, a mirror of the sky. The wind-0
// run is 40 s, so it also checks the far wake (src/sim/far-field.ts) as seaHeightAt (the drawn
// surface) gives it. Then the white water at 'medium', straight and turning: churned white
// behind the stern that opens into lace, one curved band in the turn.

/** Steps straight before the pictures: 40 s at wind 0 (the far wake's check), 10 s at wind 5. */
const STRAIGHT_STEPS = { 0: 2400, 5: 600 } as const;
const TURN_STEPS = 240;

/**
 * The far wake after the wind-0 run: seaHeightAt's rms inside the wedge 150–300 m behind
 * against 20–60 m behind, the sea ahead, and what readWater covers.
 */
async function farWake(page: import('@playwright/test').Page) {
  return page.evaluate(() => {
    const wf = window.wakefield!;
    const b = wf.boat;
    // Behind is +(sin h, cos h); across is its normal.
    const bx = Math.sin(b.headingRad), bz = Math.cos(b.headingRad);
    const tan = Math.tan((19.47 * Math.PI) / 180);
    const rms = (from: number, to: number, step: number) => {
      let s = 0, n = 0;
      for (let d = from; d <= to; d += step) {
        for (let a = -d * tan; a <= d * tan; a += step) {
          const h = wf.seaHeightAt(b.x + d * bx + a * bz, b.z + d * bz - a * bx);
          s += h * h;
          n++;
        }
      }
      return { rms: Math.sqrt(s / n), n };
    };
    const near = rms(20, 60, 1);
    const far = rms(150, 300, 3);
    // Ahead of the boat, outside any wake: calm, here and in the far field alike.
    const ahead = [40, 100, 150].map((d) => wf.seaHeightAt(b.x - d * bx, b.z - d * bz));
    const w = wf.readWater();
    return { near, far, ahead, speed: b.speedMps, extent: w.size * w.cellSizeM };
  });
}

for (const wind of [0, 5] as const) {
  const title = wind === 0
    ? "wind 0, 40 s at 9 m/s: seaHeightAt 150–300 m behind, inside the wedge, keeps at least 20 % of the wake's rms 20–60 m behind; readWater stays the fine domain; the pictures (1280×720)"
    : 'wind 5, 10 s at 9 m/s: the pictures (1280×720)';
  test(`${title}: chase camera, above, the helm, then a full-throttle turn`, async ({ page, open }) => {
    test.setTimeout(300_000);
    await page.setViewportSize({ width: 1280, height: 720 });
    await open({ clock: 'manual', quality: 'low', hud: false, controls: false, wind, seed: 1 });
    await expectReady(page);
    await page.evaluate((n) => {
      const wf = window.wakefield!;
      wf.setBoat({ throttle: 0.6 });
      wf.step(n);
    }, STRAIGHT_STEPS[wind]);
    if (wind === 0) {
      const r = await farWake(page);
      console.log(
        `at ${r.speed.toFixed(2)} m/s after 40 s: rms ${r.near.rms.toExponential(2)} m 20–60 m behind (${r.near.n} points), ${r.far.rms.toExponential(2)} m 150–300 m behind (${r.far.n} points): ` +
          `${(100 * r.far.rms / r.near.rms).toFixed(1)} %; ahead ${r.ahead.map((h) => h.toExponential(1)).join(', ')} m; readWater covers ${r.extent} m`,
      );
      expect(r.speed).toBeGreaterThan(8.5);
      expect(r.far.rms / r.near.rms).toBeGreaterThanOrEqual(0.2);
      for (const h of r.ahead) expect(Math.abs(h)).toBeLessThan(0.1 * r.far.rms + 1e-4);
      // readWater is the fine simulation's square, which the far wake lies beyond.
      expect(r.extent / 2).toBeLessThan(150);
    }
    await expectView(page, `wind${wind}-chase-back.png`, { mode: 'chase', yawRad: Math.PI - 0.45, pitchRad: -0.45, distanceM: 30 });
    await expectView(page, `wind${wind}-top-down.png`, { mode: 'chase', yawRad: 0, pitchRad: -1.45, distanceM: 40 });
    await expectView(page, `wind${wind}-helm-back.png`, { mode: 'first', yawRad: Math.PI - 0.2, pitchRad: -0.15 });
    await page.evaluate((n) => {
      const wf = window.wakefield!;
      wf.setBoat({ throttle: 1, rudder: -0.6 });
      wf.step(n);
    }, TURN_STEPS);
    await expectView(page, `wind${wind}-turn.png`, { mode: 'chase', yawRad: 2.4, pitchRad: -0.7, distanceM: 40 });
    if (wind === 0) {
      // The water cleared: nothing but the sky mirrored, its clouds sharp, no ripples or blotches.
      await calmWater(page);
      await expectView(page, 'wind0-mirror.png', { mode: 'chase', yawRad: 0.9, pitchRad: -0.3, distanceM: 14 });
    }
  });
}

test("the white water at 'medium': churned behind the stern, opening into lace; one curved band in a full-throttle turn", async ({ page, open }) => {
  test.setTimeout(300_000);
  await page.setViewportSize({ width: 640, height: 360 });
  // A 256² sim holds the 60 m of lane these views show (the 512² step costs four times as much).
  await open({ clock: 'manual', quality: 'medium', simSize: 256, hud: false, controls: false, seed: 1 });
  await expectReady(page);
  await page.evaluate(() => {
    const wf = window.wakefield!;
    wf.setBoat({ throttle: 1 });
    wf.step(480);
  });
  await expectView(page, 'foam-straight-helm.png', { mode: 'first', yawRad: Math.PI - 0.2, pitchRad: -0.2 });
  await expectView(page, 'foam-straight-top.png', { mode: 'chase', yawRad: 0, pitchRad: -1.45, distanceM: 30 });
  await page.evaluate(() => {
    const wf = window.wakefield!;
    wf.setBoat({ rudder: -0.7 });
    wf.step(240);
  });
  await expectView(page, 'foam-turn-top.png', { mode: 'chase', yawRad: 0, pitchRad: -1.45, distanceM: 40 });
  await expectView(page, 'foam-turn-helm.png', { mode: 'first', yawRad: 2.45, pitchRad: -0.35 });
});
