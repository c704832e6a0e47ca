import type { Page } from '@playwright/test';
import { test, expect, expectReady } from './fixtures.ts';
import { Boat } from '../../src/world/boat.ts';
import { Domain } from '../../src/sim/domain.ts';
import { readFileSync } from 'node:fs';
import { hullFromBounds } from '../../src/sim/hull.ts';
import { parseObj } from '../../src/model/obj.ts';
import { defaultSimParams } from '../../src/sim/params.ts';
import { ReferenceSim } from '../../src/sim/reference.ts';
import { SpectralReference } from '../../src/sim/spectral-reference.ts';

// Tests on read-back data: the water's numbers, not only its picture.

interface Snap {
  size: number;
  cellSizeM: number;
  originX: number;
  originZ: number;
  height: number[];
  velocity: number[];
  spray: number[];
  boat: { x: number; z: number; headingRad: number; speedMps: number };
}

async function snap(page: Page): Promise<Snap> {
  return page.evaluate(() => {
    const wf = window.wakefield!;
    const w = wf.readWater();
    return { ...w, height: Array.from(w.height), velocity: Array.from(w.velocity), spray: Array.from(w.spray), boat: wf.boat };
  });
}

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

/** Largest |height| (m) within `radius` metres of world point (x, z). */
function maxAbsNear(s: Snap, x: number, z: number, radius: number): number {
  let m = 0;
  const r = Math.ceil(radius / s.cellSizeM);
  const ci = Math.round((x - s.originX) / s.cellSizeM);
  const cj = Math.round((z - s.originZ) / s.cellSizeM);
  for (let j = cj - r; j <= cj + r; j++) {
    for (let i = ci - r; i <= ci + r; i++) {
      if (i < 0 || j < 0 || i >= s.size || j >= s.size) continue;
      m = Math.max(m, Math.abs(s.height[j * s.size + i]));
    }
  }
  return m;
}

/**
 * Discrete wave energy per unit density (cell area factored out). Springs: ½Σv² + ½c²Σ|∇h|².
 * Deep water: a wave carries as much kinetic energy (in the whole column below it, which the
 * surface velocity alone does not give) as potential, ½gΣh², so the total is gΣh².
 */
function energy(s: Snap, mode: Mode): number {
  const n = s.size;
  const c = defaultSimParams(n).waveSpeedMps;
  let e = 0;
  for (let j = 0; j < n - 1; j++) {
    for (let i = 0; i < n - 1; i++) {
      const k = j * n + i;
      if (mode === 'dispersive') {
        e += 9.81 * s.height[k] ** 2;
        continue;
      }
      const gx = (s.height[k + 1] - s.height[k]) / s.cellSizeM;
      const gz = (s.height[k + n] - s.height[k]) / s.cellSizeM;
      e += 0.5 * s.velocity[k] ** 2 + 0.5 * c * c * (gx * gx + gz * gz);
    }
  }
  return e;
}

type Mode = 'dispersive' | 'springs';

const volume = (s: Snap): number => s.height.reduce((a, h) => a + h, 0) * s.cellSizeM * s.cellSizeM;

for (const mode of ['dispersive', 'springs'] as const) test.describe(`water simulation (${mode})`, () => {
  test('the GPU step matches the CPU reference, scrolling and forcing included', async ({ page, open }) => {
    const size = 64;
    await open({ clock: 'manual', quality: 'low', simSize: size, hud: false, controls: false, waves: mode });
    await expectReady(page);
    // Drive the same boat on both sides: the Boat and Domain classes are the page's own code.
    const schedule = [
      { steps: 60, set: { throttle: 1 } },
      { steps: 60, set: { rudder: -0.7 } },
      { steps: 30, set: { rudder: 0.4, throttle: 0.5 } },
    ];
    const params = defaultSimParams(size);
    // The footprint the page takes from the boat model's outer hull.
    const mesh = parseObj(readFileSync('public/models/boat.obj', 'utf8'), 'boat.obj');
    const hull = hullFromBounds(mesh.groupBounds('outer_hull')!);
    const ref = mode === 'springs' ? new ReferenceSim(params) : new SpectralReference(params);
    const boat = new Boat();
    const domain = new Domain(size, params.cellSizeM);
    domain.reset(0, 0);
    const now = { x: 0, z: 0, headingRad: 0 };
    const prev = { x: 0, z: 0, headingRad: 0 };
    for (const leg of schedule) {
      await run(page, leg.steps, leg.set);
      boat.set(leg.set);
      for (let i = 0; i < leg.steps; i++) {
        const px = boat.x, pz = boat.z, ph = boat.headingRad;
        boat.step(params.dtS);
        domain.update(boat.x, boat.z);
        domain.toLocal(now, boat.x, boat.z, boat.headingRad);
        domain.toLocal(prev, px, pz, ph);
        ref.step(domain.shiftX, domain.shiftZ, hull, now, prev);
      }
    }
    const gpu = await snap(page);
    expect(gpu.originX).toBe(domain.originX);
    expect(gpu.originZ).toBe(domain.originZ);
    let maxH = 0, errH = 0, errV = 0, errS = 0;
    for (let k = 0; k < size * size; k++) {
      maxH = Math.max(maxH, Math.abs(ref.height[k]));
      errH = Math.max(errH, Math.abs(gpu.height[k] - ref.height[k]));
      errV = Math.max(errV, Math.abs(gpu.velocity[k] - ref.velocity[k]));
      errS = Math.max(errS, Math.abs(gpu.spray[k] - ref.spray[k]));
    }
    console.log(`GPU vs CPU after 150 steps: max |h| ${maxH.toFixed(4)} m, max error h ${errH.toExponential(2)} m, v ${errV.toExponential(2)} m/s, spray ${errS.toExponential(2)}`);
    expect(maxH).toBeGreaterThan(0.02); // there is a wake to compare
    expect(errH).toBeLessThan(2e-4);
    expect(errV).toBeLessThan(2e-3);
    expect(errS).toBeLessThan(2e-3);
  });

  test('a moving boat leaves waves behind it and calm water far ahead', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', simSize: 128, hud: false, controls: false, waves: mode });
    await run(page, 480, { throttle: 1 });
    const s = await snap(page);
    const { x, z } = s.boat;
    expect(s.boat.speedMps).toBeGreaterThan(10);
    // Heading 0 runs along −z: behind is +z.
    const behind = Math.max(maxAbsNear(s, x, z + 8, 3), maxAbsNear(s, x + 2, z + 15, 3));
    const ahead = maxAbsNear(s, x, z - 20, 6);
    console.log(`behind ${behind.toFixed(4)} m, ahead ${ahead.toExponential(2)} m`);
    expect(behind).toBeGreaterThan(0.02);
    // Springs: no wave runs faster than 3.6 m/s, so nothing is ahead. Deep water: no wave either
    // (tests/browser/wake-physics.spec.ts measures the energy), but a pressure moving over deep
    // water lifts the water ahead of it a little without a wave (the local, non-radiating part
    // of its response, falling off with distance): millimetres at 20 m.
    expect(ahead).toBeLessThan(mode === 'springs' ? 1e-4 : behind / 20);
    // The V: at 15 m behind, the wake's arms are near ±15·tan(asin(c/U)) and outside them it is calm.
    const outside = maxAbsNear(s, x + 12, z + 15, 2);
    expect(outside).toBeLessThan(behind / 20);
    // Spray where the bow and the wake crests move fast, none far off.
    let sprayNear = 0;
    for (let j = 0; j < s.size; j++) for (let i = 0; i < s.size; i++) {
      const wx = s.originX + i * s.cellSizeM, wz = s.originZ + j * s.cellSizeM;
      if (Math.hypot(wx - x, wz - z - 6) < 8) sprayNear = Math.max(sprayNear, s.spray[j * s.size + i]);
    }
    expect(sprayNear).toBeGreaterThan(0.1);
    expect(Math.max(...s.spray)).toBeLessThanOrEqual(1);
    expect(Math.min(...s.spray)).toBeGreaterThanOrEqual(0);
  });

  test('a boat at rest settles to calm: the energy decays', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', simSize: 128, hud: false, controls: false, waves: mode });
    await run(page, 120, { throttle: 1 });
    await run(page, 1, { throttle: 0, speedMps: 0 });
    const energies: number[] = [];
    for (let i = 0; i < 8; i++) {
      energies.push(energy(await snap(page), mode));
      await run(page, 300);
    }
    const last = energy(await snap(page), mode);
    console.log(`energy every 5 s: ${[...energies, last].map((e) => e.toExponential(2)).join(', ')}`);
    expect(energies[0]).toBeGreaterThan(0);
    for (let i = 1; i < energies.length; i++) expect(energies[i]).toBeLessThan(energies[i - 1]);
    // Velocity damping γ takes energy at about e^(−γt) (γ = 0.12/s: ×0.008 in 40 s); the
    // absorbing band takes what reaches the border.
    expect(last).toBeLessThan(energies[0] * 0.01);
    const s = await snap(page);
    expect(Math.max(...s.height.map(Math.abs))).toBeLessThan(5e-3);
  });

  test('20 000 steps circling at full throttle stay finite and bounded', async ({ page, open }) => {
    test.setTimeout(300_000);
    await open({ clock: 'manual', quality: 'low', simSize: 128, hud: false, controls: false, waves: mode });
    await run(page, 0, { throttle: 1, rudder: 0.8 });
    const peaks: { h: number; v: number; s: number; vol: number }[] = [];
    for (let i = 0; i < 10; i++) {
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
    const first = Math.max(...peaks.slice(0, 3).map((p) => p.h));
    const last = Math.max(...peaks.slice(-3).map((p) => p.h));
    expect(last).toBeLessThan(first * 1.25);
  });

  test('after three domain-widths the wake just behind the boat still follows its path', async ({ page, open }) => {
    const size = 64; // 32 m across: the boat crosses it three times in ~100 m
    await open({ clock: 'manual', quality: 'low', simSize: size, hud: false, controls: false, waves: mode });
    // A diagonal course scrolls the domain along both axes.
    const trail = await page.evaluate(() => {
      const wf = window.wakefield!;
      wf.setBoat({ headingRad: 0.7, throttle: 1 });
      const pts: [number, number][] = [];
      while (Math.hypot(wf.boat.x, wf.boat.z) < 100) {
        wf.step(1);
        pts.push([wf.boat.x, wf.boat.z]);
      }
      // A turn at the end, so the path behind is not a straight line.
      wf.setBoat({ rudder: -1 });
      for (let i = 0; i < 60; i++) {
        wf.step(1);
        pts.push([wf.boat.x, wf.boat.z]);
      }
      return pts;
    });
    const s = await snap(page);
    const travelled = Math.hypot(s.boat.x, s.boat.z);
    expect(travelled).toBeGreaterThan(3 * size * s.cellSizeM);
    // Points of the path 4–12 m behind the boat, and the same points moved 9 m sideways to the
    // outside of the turn, beyond the wake's arms, where no wake can be.
    const { x, z } = s.boat;
    let on = 0, off = 0, count = 0;
    const h = s.boat.headingRad;
    const side = [Math.cos(h), -Math.sin(h)]; // starboard
    for (let k = trail.length - 1; k >= 0; k--) {
      const [px, pz] = trail[k];
      const d = Math.hypot(px - x, pz - z);
      if (d < 4) continue;
      if (d > 12) break;
      on += maxAbsNear(s, px, pz, 1);
      off += maxAbsNear(s, px + side[0] * 9, pz + side[1] * 9, 1);
      count++;
    }
    console.log(`wake on the path ${(on / count).toFixed(4)} m, 9 m off it ${(off / count).toFixed(4)} m (${count} points)`);
    expect(count).toBeGreaterThan(10);
    expect(on / count).toBeGreaterThan(0.01);
    expect(off / count).toBeLessThan((on / count) / 4);
  });

  test('total water volume stays constant within the stated tolerance', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', simSize: 128, hud: false, controls: false, waves: mode });
    // The hull displaces about 0.9 m³. The forcing hands every cubic metre it pushes down to the
    // cells around, and the wave step conserves the sum, so while the waves are inside the
    // domain the volume is constant to float rounding.
    await run(page, 0, { throttle: 1, rudder: 0.5 });
    const early: number[] = [];
    for (let i = 0; i < 4; i++) {
      await run(page, 45);
      early.push(volume(await snap(page)));
    }
    // Later, what reaches the absorbing band is taken out, as a wave leaving an open sea would:
    // a crest entering the band carries volume with it. That drift is bounded, not growing.
    const late: number[] = [];
    for (let i = 0; i < 8; i++) {
      await run(page, 150);
      late.push(volume(await snap(page)));
    }
    console.log(`volume (m³) every 0.75 s: ${early.map((v) => v.toExponential(2)).join(', ')}; then every 2.5 s: ${late.map((v) => v.toExponential(2)).join(', ')}`);
    expect(Math.max(...early.map(Math.abs))).toBeLessThan(1e-3);
    const area = (128 * 0.5) ** 2;
    // Stated tolerance: the mean level stays within 0.05 mm of still water (0.2 m³ over 64 m × 64 m).
    expect(Math.max(...late.map(Math.abs)) / area).toBeLessThan(5e-5);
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
