import type { Page } from '@playwright/test';
import { test, expect, expectReady, readWater } from './fixtures.ts';
import { CpuWater, WAVE_MODES } from '../cpu-water.ts';

// Tests on read-back data: the water's numbers, not only its picture. The parity tests tie the
// GPU step to its CPU twin (src/sim/reference.ts, src/sim/spectral-reference.ts), on which the
// Node physics tests (tests/unit/physics-*.spec.ts) prove the water's physics.

/** A small grid and the 'medium' one (the 'low' one is the end-to-end Kelvin check's). */
const PARITY_SIZES = [64, 512] as const;
/** Full throttle, a hard turn one way, then a gentler one the other at half throttle: 300 steps. */
const PARITY_LEGS = [
  { steps: 120, set: { throttle: 1 } },
  { steps: 90, set: { rudder: -0.7 } },
  { steps: 90, set: { rudder: 0.4, throttle: 0.5 } },
];

async function run(page: Page, steps: number, boat?: Partial<Record<'throttle' | 'rudder' | 'speedMps' | 'headingRad', number>>): Promise<void> {
  await page.evaluate(
    ([n, b]) => {
      const wf = window.wakefield!;
      if (b) wf.setBoat(b);
      wf.step(n);
    },
    [steps, boat] as const,
  );
}

for (const mode of WAVE_MODES) test.describe(`water simulation (${mode})`, () => {
  for (const size of PARITY_SIZES) {
    test(`the GPU step matches the CPU twin at ${size}², the hull moving and turning, scrolling and forcing included`, async ({ page, open }) => {
      test.setTimeout(240_000);
      await open({ clock: 'manual', quality: 'low', simSize: size, hud: false, controls: false, waves: mode });
      await expectReady(page);
      // The same boat on both sides: the twin steps the page's own Boat and Domain classes
      // (tests/cpu-water.ts), which the Node physics tests run at the page's grid sizes.
      const twin = new CpuWater(mode, size);
      for (const leg of PARITY_LEGS) {
        await run(page, leg.steps, leg.set);
        twin.setBoat(leg.set);
        twin.step(leg.steps);
      }
      const { field: gpu } = await readWater(page);
      const ref = twin.read().field;
      expect(gpu.originX).toBe(ref.originX);
      expect(gpu.originZ).toBe(ref.originZ);
      let maxH = 0, errH = 0, errV = 0, errS = 0;
      for (let k = 0; k < size * size; k++) {
        maxH = Math.max(maxH, Math.abs(ref.height[k]!));
        errH = Math.max(errH, Math.abs(gpu.height[k]! - ref.height[k]!));
        errV = Math.max(errV, Math.abs(gpu.velocity[k]! - ref.velocity[k]!));
        errS = Math.max(errS, Math.abs(gpu.spray[k]! - ref.spray[k]!));
      }
      const n = PARITY_LEGS.reduce((a, l) => a + l.steps, 0);
      console.log(`GPU vs CPU at ${size}² after ${n} steps: max |h| ${maxH.toFixed(4)} m, max error h ${errH.toExponential(2)} m, v ${errV.toExponential(2)} m/s, spray ${errS.toExponential(2)}`);
      expect(maxH).toBeGreaterThan(0.02); // there is a wake to compare
      expect(errH).toBeLessThan(2e-4);
      expect(errV).toBeLessThan(2e-3);
      expect(errS).toBeLessThan(2e-3);
    });
  }

  test('10 000 steps circling at full throttle stay finite and bounded', async ({ page, open }) => {
    test.setTimeout(300_000);
    await open({ clock: 'manual', quality: 'low', simSize: 128, hud: false, controls: false, waves: mode });
    await run(page, 0, { throttle: 1, rudder: 0.8 });
    const peaks: { h: number; v: number; s: number; vol: number }[] = [];
    for (let i = 0; i < 5; i++) {
      const r = await page.evaluate(() => {
        const wf = window.wakefield!;
        wf.step(2000);
        const w = wf.readWater();
        let h = 0, v = 0, s = 0, vol = 0, finite = true;
        for (let k = 0; k < w.height.length; k++) {
          if (!Number.isFinite(w.height[k]) || !Number.isFinite(w.velocity[k]) || !Number.isFinite(w.spray[k])) finite = false;
          h = Math.max(h, Math.abs(w.height[k]));
          v = Math.max(v, Math.abs(w.velocity[k]));
          s = Math.max(s, w.spray[k]);
          vol += w.height[k] * w.cellSizeM * w.cellSizeM;
        }
        return { h, v, s, vol, finite, steps: wf.stats.simSteps };
      });
      expect(r.finite, `finite after ${r.steps} steps`).toBe(true);
      peaks.push(r);
    }
    console.log(`max |h| per 2000 steps: ${peaks.map((p) => p.h.toFixed(3)).join(' ')}; volume (m³): ${peaks.map((p) => p.vol.toExponential(1)).join(' ')}`);
    for (const p of peaks) {
      expect(p.h).toBeLessThan(1);
      expect(p.v).toBeLessThan(5);
      expect(p.s).toBeLessThanOrEqual(1);
    }
    // No slow growth: the last stretch is no rougher than the first.
    const first = Math.max(...peaks.slice(0, 2).map((p) => p.h));
    const last = Math.max(...peaks.slice(-2).map((p) => p.h));
    expect(last).toBeLessThan(first * 1.25);
  });

});

test('?debug=sim shows the height and spray textures', async ({ page, open }) => {
  await page.setViewportSize({ width: 400, height: 200 });
  await open({ clock: 'manual', quality: 'high', simSize: 128, debug: 'sim', hud: false, controls: false });
  await expectReady(page);
  await run(page, 240, { throttle: 1 });
  await run(page, 90, { rudder: 0.7 });
  await expect(page.locator('canvas')).toHaveScreenshot('debug-sim.png');
});
