import { test, expect, expectReady } from './fixtures.ts';

test.describe('the boat', () => {
  test.beforeEach(async ({ page, open }) => {
    // 'medium' for the boat's detail in the picture; a 256² sim (128 m) is all these scenes reach,
    // at a quarter of the 512² sim's cost a step.
    await open({ clock: 'manual', quality: 'medium', simSize: 256, hud: false, controls: false });
    await expectReady(page);
  });

  for (const [name, yaw] of [
    ['from-astern', 0.35],
    ['from-port', -Math.PI / 2 + 0.2],
    ['from-ahead', Math.PI - 0.4],
  ] as const) {
    test(`at rest, seen ${name}`, async ({ page }) => {
      await page.evaluate((yaw) => {
        const wf = window.wakefield!;
        wf.setCamera({ mode: 'chase', yawRad: yaw, pitchRad: -0.3, distanceM: 7 });
        wf.step(1);
      }, yaw);
      await expect(page.locator('canvas')).toHaveScreenshot(`boat-${name}.png`);
    });
  }

  test('rudder hard over turns the motor and tiller about the transom', async ({ page }) => {
    await page.evaluate(() => {
      const wf = window.wakefield!;
      wf.setBoat({ rudder: 1 });
      wf.setCamera({ mode: 'chase', yawRad: 0.25, pitchRad: -0.8, distanceM: 6 });
      wf.step(1);
    });
    await expect(page.locator('canvas')).toHaveScreenshot('boat-rudder-hard-over.png');
  });

  test('the clip plane keeps the sea out of the hull, seen from above', async ({ page }) => {
    // From straight above, waves running through: the water under the hull stands above its
    // floor (y = −0.12 m) everywhere, so without the depth-only plane it would fill the boat.
    const r = await page.evaluate(() => {
      const wf = window.wakefield!;
      wf.setBoat({ throttle: 1 });
      wf.step(200);
      wf.setBoat({ throttle: 0, speedMps: 0, x: wf.boat.x, z: wf.boat.z });
      wf.step(20);
      wf.setCamera({ mode: 'chase', yawRad: 0, pitchRad: -1.45, distanceM: 9 });
      wf.step(1);
      const w = wf.readWater();
      const b = wf.boat;
      let under = -1;
      const i0 = Math.round((b.x - w.originX) / w.cellSizeM);
      const j0 = Math.round((b.z - w.originZ) / w.cellSizeM);
      for (let dj = -3; dj <= 3; dj++) for (let di = -1; di <= 1; di++) under = Math.max(under, w.height[(j0 + dj) * w.size + i0 + di]);
      const gl = wf.canvas.getContext('webgl2')!;
      // The floor forward of midships, between the thwarts (the bow is up the picture): the
      // average colour of a block there, so plank seams do not decide it.
      const W = gl.drawingBufferWidth, H = gl.drawingBufferHeight;
      const bw = Math.round(W * 0.06), bh = Math.round(H * 0.08);
      const px = new Uint8Array(bw * bh * 4);
      gl.readPixels(Math.round(W * 0.5 - bw / 2), Math.round(H * 0.58 - bh / 2), bw, bh, gl.RGBA, gl.UNSIGNED_BYTE, px);
      const avg = [0, 1, 2].map((c) => px.filter((_, k) => k % 4 === c).reduce((a, b) => a + b, 0) / (bw * bh));
      return { under, avg };
    });
    expect(r.under).toBeGreaterThan(-0.12);
    // There the picture shows the boat's varnished floor (warm: red over blue), not sea.
    expect(r.avg[0], `floor colour ${r.avg.map(Math.round)}`).toBeGreaterThan(r.avg[2] + 15);
    await expect(page.locator('canvas')).toHaveScreenshot('boat-from-above.png');
  });
});
