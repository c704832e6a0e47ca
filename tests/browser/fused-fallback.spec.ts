import { test, expect, expectReady } from './fixtures.ts';

// A GPU that advertises eight draw buffers but refuses eight RGBA32F outputs (128 bytes a pixel
// is past some GPUs' limit): the dispersive step fuses fewer FFT stages a pass and computes the
// same water (src/sim/water-sim.ts, spectralStepper).

const drive = () => {
  const wf = window.wakefield!;
  wf.setBoat({ throttle: 1, rudder: 0.3 });
  wf.step(90);
  const w = wf.readWater();
  return { height: Array.from(w.height), live: wf.stats.liveObjects };
};

test('refused eight-output targets: the dispersive step falls back to fewer fused stages, same water', async ({ page, open }) => {
  test.setTimeout(180_000);
  await open({ clock: 'manual', quality: 'low', simSize: 128, hud: false, controls: false });
  await expectReady(page);
  const normal = await page.evaluate(drive);
  await page.addInitScript(() => {
    const P = WebGL2RenderingContext.prototype;
    const drawBuffers = P.drawBuffers;
    const check = P.checkFramebufferStatus;
    let outputs = 1;
    P.drawBuffers = function (this: WebGL2RenderingContext, b: GLenum[]) {
      outputs = b.length;
      return drawBuffers.call(this, b);
    };
    P.checkFramebufferStatus = function (this: WebGL2RenderingContext, target: GLenum) {
      return outputs > 4 ? this.FRAMEBUFFER_UNSUPPORTED : check.call(this, target);
    };
  });
  await open({ clock: 'manual', quality: 'low', simSize: 128, hud: false, controls: false });
  await expectReady(page);
  const fallback = await page.evaluate(drive);
  let maxH = 0, maxDiff = 0;
  for (let k = 0; k < normal.height.length; k++) {
    maxH = Math.max(maxH, Math.abs(normal.height[k]!));
    maxDiff = Math.max(maxDiff, Math.abs(fallback.height[k]! - normal.height[k]!));
  }
  console.log(`fused fallback: largest height ${maxH.toExponential(2)} m, largest difference ${maxDiff.toExponential(2)} m; live objects ${normal.live} and ${fallback.live}`);
  expect(maxH).toBeGreaterThan(0.01);
  expect(maxDiff).toBeLessThan(1e-4);
});
