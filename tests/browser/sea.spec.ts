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
