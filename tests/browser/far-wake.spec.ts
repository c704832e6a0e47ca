import { test, expect, expectReady } from './fixtures.ts';

// The far wake (src/sim/far-field.ts): the wake's waves carried on past the fine simulation's
// domain, as seaHeightAt (the drawn surface) gives them.

test('40 s at 9 m/s: seaHeightAt 150–300 m behind, inside the wedge, keeps at least 20 % of the wake\'s rms 20–60 m behind; readWater stays the fine domain', async ({ page, open }) => {
  test.setTimeout(240_000);
  await open({ clock: 'manual', quality: 'low', hud: false, controls: false });
  await expectReady(page);
  const r = await page.evaluate(() => {
    const wf = window.wakefield!;
    wf.setBoat({ throttle: 0.6 });
    wf.step(2400);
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
    return { near, far, ahead, speed: b.speedMps, extent: w.size * w.cellSizeM, behindEdge: (w.size * w.cellSizeM) / 2 };
  });
  console.log(
    `at ${r.speed.toFixed(2)} m/s after 40 s: rms ${r.near.rms.toExponential(2)} m 20–60 m behind (${r.near.n} points), ${r.far.rms.toExponential(2)} m 150–300 m behind (${r.far.n} points): ` +
      `${(100 * r.far.rms / r.near.rms).toFixed(1)} %; ahead ${r.ahead.map((h) => h.toExponential(1)).join(', ')} m; readWater covers ${r.extent} m`,
  );
  expect(r.speed).toBeGreaterThan(8.5);
  expect(r.far.rms / r.near.rms).toBeGreaterThanOrEqual(0.2);
  for (const h of r.ahead) expect(Math.abs(h)).toBeLessThan(0.1 * r.far.rms + 1e-4);
  // readWater is the fine simulation's square, which the far wake lies beyond.
  expect(r.behindEdge).toBeLessThan(150);
});
