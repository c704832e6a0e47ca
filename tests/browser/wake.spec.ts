import { test, expect, expectReady, expectView, drawnPixels, type DrawnPixels } from './fixtures.ts';
import { createScene } from '../../src/world/scene.ts';

// Pictures of the deep-water wake, each a baseline that was looked at: chase and
// top-down views with the boat held at 3, 6 and 12 m/s (hull Froude numbers 0.46, 0.91 and 1.8
// for the 4.4 m waterline), and the view back from the helm seat at 12 m/s. 'low' quality at
// 480×270 (a 240×135 drawing buffer, 256² sim): small for software rendering, large enough to
// show the pattern, the trail and the spray. tests/browser/wake-physics.spec.ts measures what
// these show.

/** The throttle that holds `u` m/s (the drag balance of src/world/boat.ts's BOAT_TUNING). */
const holding = (u: number): number => (0.06 * u + 0.016 * u * u) / 3.2;

for (const speed of [3, 6, 12]) {
  test(`the wake at ${speed} m/s: chase and top-down${speed === 12 ? ', and from the helm looking back' : ''}`, async ({ page, open }) => {
    test.setTimeout(300_000);
    await page.setViewportSize({ width: 480, height: 270 });
    await open({ clock: 'manual', quality: 'low', hud: false, controls: false });
    await expectReady(page);
    // Long enough for the pattern to fill the views behind the boat: 60 m of track.
    await page.evaluate(([u, throttle]) => {
      const wf = window.wakefield!;
      wf.setBoat({ speedMps: u, throttle });
      wf.step(Math.round((60 / u) * 60));
    }, [speed, holding(speed)] as const);
    const shot = (name: string, camera: Record<string, unknown>) => expectView(page, name, camera, 1);
    await shot(`wake-${speed}mps-chase.png`, { mode: 'chase', yawRad: 0.35, pitchRad: -0.3, distanceM: 14 });
    await shot(`wake-${speed}mps-top.png`, { mode: 'chase', yawRad: 0, pitchRad: -1.45, distanceM: 40 });
    if (speed === 12) await shot('wake-12mps-helm-back.png', { mode: 'first', yawRad: Math.PI - 0.25, pitchRad: -0.12 });
  });
}

test('spray: at planing speed droplets fly off the bow; below it, none', async ({ page, open }) => {
  // The same frame drawn again (step(0) runs no step) with only the boat's speed changed: the
  // spray is all that depends on it, so the pixels that differ are the droplets.
  await page.setViewportSize({ width: 480, height: 270 });
  await open({ clock: 'manual', quality: 'low', hud: false, controls: false });
  await expectReady(page);
  await page.evaluate((throttle) => {
    const wf = window.wakefield!;
    wf.setBoat({ speedMps: 12, throttle });
    wf.step(120);
    wf.setCamera({ mode: 'chase', yawRad: 0.9, pitchRad: -0.15, distanceM: 12 });
  }, holding(12));
  const at = async (speedMps: number): Promise<DrawnPixels> => {
    await page.evaluate((u) => window.wakefield!.setBoat({ speedMps: u }), speedMps);
    return drawnPixels(page);
  };
  const differ = (a: DrawnPixels, b: DrawnPixels) => {
    let n = 0, bright = 0;
    const lums: number[] = [];
    const box = [Infinity, Infinity, -Infinity, -Infinity];
    for (let k = 0; k < a.data.length; k += 4) {
      if (Math.abs(a.data[k]! - b.data[k]!) + Math.abs(a.data[k + 1]! - b.data[k + 1]!) + Math.abs(a.data[k + 2]! - b.data[k + 2]!) < 24) continue;
      n++;
      const l = 0.3 * a.data[k]! + 0.59 * a.data[k + 1]! + 0.11 * a.data[k + 2]!;
      lums.push(l);
      if (l > 190) bright++;
      const x = (k / 4) % a.w, y = Math.floor(k / 4 / a.w);
      box[0] = Math.min(box[0]!, x);
      box[1] = Math.min(box[1]!, y);
      box[2] = Math.max(box[2]!, x);
      box[3] = Math.max(box[3]!, y);
    }
    return { n, bright, spanX: (box[2]! - box[0]! + 1) / a.w, spanY: (box[3]! - box[1]! + 1) / a.h, lums };
  };
  const planing = await at(12);
  const exposure = await page.evaluate(() => window.wakefield!.stats.exposure);
  await expect(page.locator('canvas')).toHaveScreenshot('spray-12mps-chase.png');
  const slow = await at(5);
  const slower = await at(3);
  const spray = differ(planing, slow);
  const none = differ(slow, slower);
  console.log(`spray at 12 m/s: ${spray.n} pixels of ${planing.w}×${planing.h} changed, ${spray.bright} of them near white; at 5 m/s against 3 m/s: ${none.n}`);
  expect(spray.n).toBeGreaterThan(20);
  expect(spray.bright / spray.n).toBeGreaterThan(0.8);
  // Around the hull, 12 m away: not strewn across the picture.
  console.log(`the droplets span ${(100 * spray.spanX).toFixed(0)} % of the width, ${(100 * spray.spanY).toFixed(0)} % of the height`);
  expect(spray.spanX).toBeLessThan(0.35);
  expect(spray.spanY).toBeLessThan(0.35);
  expect(none.n).toBe(0);
  // Drawn as white water, tone-mapped at the camera's exposure like the rest of the picture
  // (shaders/spray.frag): each droplet's grey lies between its shades' (0.85 … 1), a level or
  // two for the 8-bit rounding.
  const scene = createScene(1);
  const grey = (shade: number): number => {
    const rgb = [0.82, 0.86, 0.9].map((a, i) => a * shade * scene.sunColor[i]! + 0.125 * (scene.zenith[i]! + scene.horizon[i]!));
    const disp = rgb.map((c) => 255 * Math.pow(1 - Math.exp(-c * exposure), 1 / 2.2));
    return 0.3 * disp[0]! + 0.59 * disp[1]! + 0.11 * disp[2]!;
  };
  console.log(`droplets' grey ${Math.min(...spray.lums).toFixed(1)} … ${Math.max(...spray.lums).toFixed(1)} at exposure ${exposure.toFixed(2)}; their shades' ${grey(0.85).toFixed(1)} … ${grey(1).toFixed(1)}`);
  for (const l of spray.lums) {
    expect(l).toBeGreaterThan(grey(0.85) - 2.5);
    expect(l).toBeLessThan(grey(1) + 2.5);
  }
});
