import { test, expect } from '@playwright/test';
import { CpuWater, WAVE_MODES, type Read, type WaveMode } from '../cpu-water.ts';
import { defaultSimParams } from '../../src/sim/params.ts';
import { GRAVITY_MPS2 } from '../../src/math/physics.ts';

// The sim's behaviour over time, in Node on the CPU twin of each wave mode (tests/cpu-water.ts),
// which tests/browser/sim.spec.ts holds the GPU step to: waves behind and calm ahead, settling,
// scrolling far, the volume.

type Snap = Read['field'] & { boat: Read['boat'] };

function snap(w: CpuWater): Snap {
  const r = w.read();
  return { ...r.field, boat: r.boat };
}

function run(w: CpuWater, steps: number, boat?: Partial<Record<'throttle' | 'rudder' | 'speedMps' | 'headingRad', number>>): void {
  if (boat) w.setBoat(boat);
  w.step(steps);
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
      m = Math.max(m, Math.abs(s.height[j * s.size + i]!));
    }
  }
  return m;
}

/**
 * Discrete wave energy per unit density (cell area factored out). Springs: ½Σv² + ½c²Σ|∇h|².
 * Deep water: a wave carries as much kinetic energy (in the whole column below it, which the
 * surface velocity alone does not give) as potential, ½gΣh², so the total is gΣh².
 */
function energy(s: Snap, mode: WaveMode): number {
  const n = s.size;
  const c = defaultSimParams(n).waveSpeedMps;
  let e = 0;
  for (let j = 0; j < n - 1; j++) {
    for (let i = 0; i < n - 1; i++) {
      const k = j * n + i;
      if (mode === 'dispersive') {
        e += GRAVITY_MPS2 * s.height[k]! ** 2;
        continue;
      }
      const gx = (s.height[k + 1]! - s.height[k]!) / s.cellSizeM;
      const gz = (s.height[k + n]! - s.height[k]!) / s.cellSizeM;
      e += 0.5 * s.velocity[k]! ** 2 + 0.5 * c * c * (gx * gx + gz * gz);
    }
  }
  return e;
}

const volume = (s: Snap): number => s.height.reduce((a, h) => a + h, 0) * s.cellSizeM * s.cellSizeM;

for (const mode of WAVE_MODES) test.describe(`water simulation over time (${mode})`, () => {
  test('a moving boat leaves waves behind it and calm water far ahead', () => {
    const w = new CpuWater(mode, 128);
    run(w, 480, { throttle: 1 });
    const s = snap(w);
    const { x, z } = s.boat;
    expect(s.boat.speedMps).toBeGreaterThan(10);
    // Heading 0 runs along −z: behind is +z.
    const behind = Math.max(maxAbsNear(s, x, z + 8, 3), maxAbsNear(s, x + 2, z + 15, 3));
    const ahead = maxAbsNear(s, x, z - 20, 6);
    console.log(`behind ${behind.toFixed(4)} m, ahead ${ahead.toExponential(2)} m`);
    expect(behind).toBeGreaterThan(0.02);
    // Springs: no wave runs faster than 3.6 m/s, so nothing is ahead. Deep water: no wave either
    // (tests/unit/physics-*.spec.ts measure the energy), but a pressure moving over deep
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

  test('a boat at rest settles to calm: the energy decays', () => {
    const w = new CpuWater(mode, 128);
    run(w, 120, { throttle: 1 });
    run(w, 1, { throttle: 0, speedMps: 0 });
    const energies: number[] = [];
    for (let i = 0; i < 8; i++) {
      energies.push(energy(snap(w), mode));
      run(w, 300);
    }
    const last = energy(snap(w), mode);
    console.log(`energy every 5 s: ${[...energies, last].map((e) => e.toExponential(2)).join(', ')}`);
    expect(energies[0]).toBeGreaterThan(0);
    for (let i = 1; i < energies.length; i++) expect(energies[i]).toBeLessThan(energies[i - 1]);
    // The absorbing band takes what reaches the border; the springs' damping (0.12/s) takes
    // energy at e^(−γt) as well (×0.008 in 40 s). Deep water's damping is its viscosity's
    // (0.002/s, src/sim/params.ts): its waves leave at their group speed, half their phase
    // speed, the slowest the grid holds (2 m) at 0.9 m/s, 36 s over the 32 m to the border.
    expect(last).toBeLessThan(energies[0] * (mode === 'springs' ? 0.01 : 0.05));
    const s = snap(w);
    // What is left is the slowest of deep water's waves on their way out: under a centimetre
    // (the wake's crests were 0.2 m and more).
    expect(s.height.reduce((m, h) => Math.max(m, Math.abs(h)), 0)).toBeLessThan(mode === 'springs' ? 5e-3 : 1e-2);
  });

  test('after three domain-widths the wake just behind the boat still follows its path', () => {
    const size = 64; // 32 m across: the boat crosses it three times in ~100 m
    const w = new CpuWater(mode, size);
    // A diagonal course scrolls the domain along both axes.
    w.setBoat({ headingRad: 0.7, throttle: 1 });
    const trail: [number, number][] = [];
    while (Math.hypot(w.boat.x, w.boat.z) < 100) {
      w.step(1);
      trail.push([w.boat.x, w.boat.z]);
    }
    // A turn at the end, so the path behind is not a straight line.
    w.setBoat({ rudder: -1 });
    for (let i = 0; i < 60; i++) {
      w.step(1);
      trail.push([w.boat.x, w.boat.z]);
    }
    const s = snap(w);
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

  test('total water volume stays constant within the stated tolerance', () => {
    const w = new CpuWater(mode, 128);
    // The hull displaces about 0.9 m³. The forcing hands every cubic metre it pushes down to the
    // cells around, and the wave step conserves the sum, so while the waves are inside the
    // domain the volume is constant to float rounding.
    run(w, 0, { throttle: 1, rudder: 0.5 });
    const early: number[] = [];
    for (let i = 0; i < 4; i++) {
      run(w, 45);
      early.push(volume(snap(w)));
    }
    // Later, what reaches the absorbing band is taken out, as a wave leaving an open sea would:
    // a crest entering the band carries volume with it. That drift is bounded, not growing.
    const late: number[] = [];
    for (let i = 0; i < 8; i++) {
      run(w, 150);
      late.push(volume(snap(w)));
    }
    console.log(`volume (m³) every 0.75 s: ${early.map((v) => v.toExponential(2)).join(', ')}; then every 2.5 s: ${late.map((v) => v.toExponential(2)).join(', ')}`);
    expect(Math.max(...early.map(Math.abs))).toBeLessThan(1e-3);
    const area = (128 * 0.5) ** 2;
    // Stated tolerance: the mean level stays within 0.05 mm of still water (0.2 m³ over 64 m × 64 m).
    expect(Math.max(...late.map(Math.abs)) / area).toBeLessThan(5e-5);
  });
});
