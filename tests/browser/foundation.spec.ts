import { test, expect, expectReady, noCanvasExpected } from './fixtures.ts';

test.describe('foundation', () => {
  test('the sky, looking up toward the sun', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false });
    await expectReady(page);
    await page.evaluate(() => {
      window.wakefield!.setCamera({ mode: 'chase', yawRad: 0.45, pitchRad: 0.35 });
      window.wakefield!.step(1);
    });
    await expect(page.locator('canvas')).toHaveScreenshot('sky-toward-sun.png');
  });

  test('the sky, looking the other way and higher', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false });
    await page.evaluate(() => {
      window.wakefield!.setCamera({ mode: 'chase', yawRad: Math.PI, pitchRad: 0.9 });
      window.wakefield!.step(1);
    });
    await expect(page.locator('canvas')).toHaveScreenshot('sky-away-high.png');
  });

  test('the sky is bluer overhead and brightest toward the sun', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false });
    const px = await page.evaluate(() => {
      const wf = window.wakefield!;
      const gl = wf.canvas.getContext('webgl2')!;
      // The clear sky in a block about the centre: its bluest pixel (a cloud may cover part of
      // it; the sky's colour is what lies between the clouds), and at the sun the brightest.
      const read = (yaw: number, pitch: number, pick: (p: number[]) => number) => {
        wf.setCamera({ yawRad: yaw, pitchRad: pitch });
        wf.step(0);
        const n = 24;
        const p = new Uint8Array(n * n * 4);
        gl.readPixels((gl.drawingBufferWidth - n) >> 1, (gl.drawingBufferHeight >> 1) - (n >> 1), n, n, gl.RGBA, gl.UNSIGNED_BYTE, p);
        let best: number[] = [0, 0, 0];
        for (let k = 0; k < n * n * 4; k += 4) {
          const c = [p[k]!, p[k + 1]!, p[k + 2]!];
          if (pick(c) > pick(best)) best = c;
        }
        return best;
      };
      const blue = (c: number[]) => c[2]! - c[0]!;
      const bright = (c: number[]) => Math.min(c[0]!, c[1]!, c[2]!);
      return { zenith: read(2.0, 1.4, blue), horizon: read(2.0, 0.02, blue), sun: read(-0.49, 0.42, bright) };
    });
    // Overhead: blue dominates; at the horizon: paler (smaller blue-red gap); the sun: near white.
    expect(px.zenith[2]! - px.zenith[0]!).toBeGreaterThan(60);
    expect(px.horizon[2]! - px.horizon[0]!).toBeLessThan(px.zenith[2]! - px.zenith[0]!);
    expect(Math.min(px.sun[0]!, px.sun[1]!, px.sun[2]!)).toBeGreaterThan(235);
  });

  test('destroy() frees every GL object and stops the loop', async ({ page, open }) => {
    await open({ quality: 'low', hud: false });
    await expectReady(page);
    const r = await page.evaluate(async () => {
      const wf = window.wakefield!;
      await new Promise((res) => setTimeout(res, 300));
      const before = wf.stats;
      wf.destroy();
      wf.destroy(); // idempotent
      const frames = wf.stats.frames;
      await new Promise((res) => setTimeout(res, 300));
      return { liveBefore: before.liveObjects, framesBefore: before.frames, liveAfter: wf.stats.liveObjects, framesGrew: wf.stats.frames - frames };
    });
    expect(r.liveBefore).toBeGreaterThan(3);
    expect(r.framesBefore).toBeGreaterThan(1);
    expect(r.liveAfter).toBe(0);
    expect(r.framesGrew).toBe(0);
    noCanvasExpected('destroy() released the only context');
  });

  test('an invalid option shows the error panel, in words', async ({ page, open }) => {
    await open({ quality: 'ultra' });
    await expect(page.locator('.wf-error')).toBeVisible();
    await expect(page.locator('.wf-error')).toContainText(`Option "quality" must be one of 'auto', 'low', 'medium', 'high' (got "ultra").`);
    await expect(page.locator('.wf-error')).toHaveScreenshot('error-panel.png', { maxDiffPixelRatio: 0.02 });
    const unknown = await page.evaluate(() => (window.wakefieldError as Error).message);
    expect(unknown).toContain('quality');
    await open({ simSzie: 'big' });
    await expect(page.locator('.wf-error')).toContainText('Unknown option "simSzie"');
    noCanvasExpected('options are checked before a context is made');
  });

  test("quality 'auto' picks 'low' on this software renderer and 'medium' on a GPU", async ({ page, open }) => {
    await page.setViewportSize({ width: 320, height: 180 });
    await open({ clock: 'manual', hud: false });
    const sw = await page.evaluate(() => {
      const wf = window.wakefield!;
      const gl = wf.canvas.getContext('webgl2')!;
      return { quality: wf.options.quality, simSize: wf.options.simSize, antialias: gl.getContextAttributes()!.antialias, buffer: wf.canvas.width };
    });
    // SwiftShader here: half the pixels and no MSAA, the 256² sim.
    expect(sw).toEqual({ quality: 'low', simSize: 256, antialias: false, buffer: 160 });
    // The same page where the renderer's name is a real GPU's.
    await page.addInitScript(() => {
      const get = WebGL2RenderingContext.prototype.getParameter;
      WebGL2RenderingContext.prototype.getParameter = function (p: number) {
        return p === 0x9246 ? 'ANGLE (NVIDIA, NVIDIA H100 Direct3D11 vs_5_0 ps_5_0)' : get.call(this, p); // UNMASKED_RENDERER_WEBGL
      };
    });
    await open({ clock: 'manual', hud: false, quality: 'auto' });
    const hw = await page.evaluate(() => ({ quality: window.wakefield!.options.quality, simSize: window.wakefield!.options.simSize }));
    expect(hw).toEqual({ quality: 'medium', simSize: 512 });
  });

  test('the canvas follows the window size, capped pixel ratio, at the quality scale', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false });
    await page.setViewportSize({ width: 300, height: 200 });
    // The ResizeObserver reports after the next layout; a frame then applies the new size.
    await expect
      .poll(() =>
        page.evaluate(() => {
          window.wakefield!.step(0);
          const s = window.wakefield!.stats;
          return [s.width, s.height];
        }),
      )
      .toEqual([150, 100]);
  });

  test('a stopped instance draws a resize at once, without a step', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false });
    await page.evaluate(() => {
      window.wakefield!.setBoat({ throttle: 1 });
      window.wakefield!.step(60);
    });
    await page.setViewportSize({ width: 300, height: 200 });
    await expect.poll(() => page.evaluate(() => [window.wakefield!.stats.width, window.wakefield!.stats.height])).toEqual([150, 100]);
    expect(await page.evaluate(() => window.wakefield!.stats.simSteps)).toBe(60);
    const drawnOnResize = await page.locator('canvas').screenshot();
    // The same state drawn by a render of its own (step(0) runs no step): the same pixels.
    await page.evaluate(() => window.wakefield!.step(0));
    expect((await page.locator('canvas').screenshot()).equals(drawnOnResize)).toBe(true);
    expect(await page.evaluate(() => window.wakefield!.stats.simSteps)).toBe(60);
  });
});
