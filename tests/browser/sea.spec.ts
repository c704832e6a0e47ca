import type { Page } from '@playwright/test';
import { test, expect, expectReady } from './fixtures.ts';
import { createView, updateView } from '../../src/world/camera.ts';
import { projectPoint } from '../project-point.ts';

// Screenshots at 320×240 and quality 'low' (a 160×120 drawing buffer, 256² sim): small enough
// for software rendering, large enough to show the wake's V, the glint and the horizon.

async function scene(page: Page, script: (wf: NonNullable<Window['wakefield']>) => void): Promise<void> {
  await page.evaluate(`(${script.toString()})(window.wakefield)`);
}

test.describe('the sea', () => {
  test.beforeEach(async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false, controls: false });
    await expectReady(page);
  });

  test('open sea at rest, chase camera', async ({ page }) => {
    await scene(page, (wf) => {
      wf.setCamera({ mode: 'chase', yawRad: 0.5, pitchRad: -0.2 });
      wf.step(30);
    });
    await expect(page.locator('canvas')).toHaveScreenshot('sea-rest-chase.png');
  });

  test('a wake after 6 s at full throttle, chase camera looking down', async ({ page }) => {
    await scene(page, (wf) => {
      wf.setBoat({ throttle: 1 });
      wf.step(240);
      wf.setBoat({ rudder: 0.5 });
      wf.step(120);
      wf.setCamera({ mode: 'chase', yawRad: 2.5, pitchRad: -0.55, distanceM: 16 });
      wf.step(1);
    });
    await expect(page.locator('canvas')).toHaveScreenshot('wake-chase-down.png');
  });

  test('a wake from the helm seat, looking back at the horizon', async ({ page }) => {
    await scene(page, (wf) => {
      wf.setBoat({ throttle: 1 });
      wf.step(300);
      wf.setCamera({ mode: 'first', yawRad: Math.PI - 0.3, pitchRad: -0.05 });
      wf.step(1);
    });
    await expect(page.locator('canvas')).toHaveScreenshot('wake-first-horizon.png');
  });

  test('a wake from the helm seat, looking down over the quarter at the turn', async ({ page }) => {
    await scene(page, (wf) => {
      wf.setBoat({ throttle: 1, rudder: -0.6 });
      wf.step(300);
      wf.setCamera({ mode: 'first', yawRad: 2.45, pitchRad: -0.45 });
      wf.step(1);
    });
    await expect(page.locator('canvas')).toHaveScreenshot('wake-first-down.png');
  });

  test('the page draws the grid within its budget', async ({ page }) => {
    const s = await page.evaluate(() => {
      window.wakefield!.step(1);
      return window.wakefield!.stats;
    });
    expect(s.seaTriangles).toBeGreaterThan(1000);
    expect(s.seaTriangles).toBeLessThanOrEqual(24_000);
  });

  test('the exposure is metered for the view: the default as before, more looking down, and the sky meets the sea without a seam', async ({ page }) => {
    // src/render/exposure.ts. The default chase view is the reference scene (1.4, as the tone
    // mapper's one number was); onto the sea alone the picture's tones move up out of the
    // bottom third of the grey levels; looking up at the bright sky, less.
    const r = await page.evaluate(() => {
      const wf = window.wakefield!;
      const gl = wf.canvas.getContext('webgl2')!;
      const shot = (camera: Record<string, unknown>) => {
        wf.setCamera(camera as never);
        wf.step(0);
        const w = wf.stats.width, h = wf.stats.height;
        const px = new Uint8Array(w * h * 4);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
        const lum: number[] = [];
        for (let k = 0; k < px.length; k += 4) lum.push(0.2126 * px[k]! + 0.7152 * px[k + 1]! + 0.0722 * px[k + 2]!);
        lum.sort((a, b) => a - b);
        // Across the horizon a quarter in from the left (clear of the bow): the column, bottom to top.
        const column: number[] = [];
        for (let y = 0; y < h; y++) column.push(px[(y * w + (w >> 2)) * 4 + 2]!);
        return { exposure: wf.stats.exposure, median: lum[lum.length >> 1]!, column };
      };
      return {
        standard: shot({ mode: 'chase', yawRad: 0, pitchRad: -0.22, distanceM: 11 }),
        down: shot({ mode: 'chase', yawRad: Math.PI, pitchRad: -1.45, distanceM: 40 }),
        up: shot({ mode: 'chase', yawRad: 0, pitchRad: 0.6, distanceM: 11 }),
        level: shot({ mode: 'first', yawRad: 0, pitchRad: 0 }),
      };
    });
    console.log(`exposure: default ${r.standard.exposure.toFixed(3)}, looking down ${r.down.exposure.toFixed(3)} (median grey ${r.down.median.toFixed(0)}), up ${r.up.exposure.toFixed(3)}, first person level ${r.level.exposure.toFixed(3)}`);
    expect(r.standard.exposure).toBeGreaterThan(1.4 * 0.98);
    expect(r.standard.exposure).toBeLessThan(1.4 * 1.02);
    expect(r.down.exposure).toBeGreaterThan(2 * r.standard.exposure);
    expect(r.up.exposure).toBeLessThan(r.standard.exposure);
    // Straight down onto the sea the picture's middle tone sits above the range's bottom third.
    expect(r.down.median).toBeGreaterThan(80);
    // No step where the sky pass meets the hazed sea, in the first-person view level with the
    // horizon (the sky re-exposed from its tone-mapped cube, the sea tone-mapped directly): the
    // blue channel changes by little from row to row across the horizon's band.
    const col = r.level.column;
    const mid = col.length >> 1;
    let jump = 0;
    for (let y = mid - 12; y < mid + 12; y++) jump = Math.max(jump, Math.abs(col[y + 1]! - col[y]!));
    console.log(`largest step across the horizon: ${jump} (15 with the sky left at the base exposure)`);
    expect(jump).toBeLessThan(12);
  });

  test('a fixed point of the sea keeps its shade when the camera yaws a little (no swimming)', async ({ page }) => {
    // Project the same world points before and after a small yaw with the page's own camera
    // code, and compare the pixels there.
    const size = await page.evaluate(() => [window.wakefield!.stats.width, window.wakefield!.stats.height]);
    const [w, h] = size;
    const points = [
      [6, 0, -30],
      [-8, 0, -45],
      [3, 0, -70],
      [15, 0, -25],
    ];
    const project = (yaw: number) => {
      const view = createView();
      updateView(view, { mode: 'chase', yawRad: yaw, pitchRad: -0.25, distanceM: 11 }, 0, 0, 0, w / h);
      return points.map((p) => {
        const c = projectPoint(view.viewProj, p);
        return [Math.round(((c[0] + 1) / 2) * w - 0.5), Math.round(((c[1] + 1) / 2) * h - 0.5)];
      });
    };
    const read = async (yaw: number, px: number[][]) =>
      page.evaluate(
        ([yaw, px]) => {
          const wf = window.wakefield!;
          wf.setCamera({ mode: 'chase', yawRad: yaw, pitchRad: -0.25, distanceM: 11 });
          wf.step(0);
          const gl = wf.canvas.getContext('webgl2')!;
          const out: number[][] = [];
          const buf = new Uint8Array(9 * 4);
          for (const [x, y] of px) {
            gl.readPixels(x - 1, y - 1, 3, 3, gl.RGBA, gl.UNSIGNED_BYTE, buf);
            const avg = [0, 1, 2].map((c) => buf.filter((_, k) => k % 4 === c).reduce((a, b) => a + b, 0) / 9);
            out.push(avg);
          }
          return out;
        },
        [yaw, px] as const,
      );
    const a = await read(0, project(0));
    const b = await read(0.03, project(0.03));
    const diffs = a.map((ca, i) => Math.max(...ca.map((v, c) => Math.abs(v - b[i][c]))));
    console.log(`shade change at fixed sea points after a 0.03 rad yaw: ${diffs.map((d) => d.toFixed(1)).join(', ')} (of 255)`);
    for (const d of diffs) expect(d).toBeLessThan(8);
  });
});
