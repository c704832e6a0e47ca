import { test, expect } from '@playwright/test';
import { PLAN, humpVolume, measureDispersion } from '../wake-physics-plan.ts';
import { CpuWater, WAVE_MODES, steps } from '../cpu-water.ts';
import { SPRINGS_C, f1 } from '../physics-checks.ts';
import { defaultSimParams } from '../../src/sim/params.ts';

// A hump let go from rest, and the volume, in Node on the CPU twins of both wave modes
// (tests/physics-checks.ts).

test.describe.configure({ timeout: 600_000 });

for (const mode of WAVE_MODES) {
  test(`deep-water dispersion (Cauchy–Poisson, ${mode}): a hump let go from rest spreads in rings with λ = 8πr²/(g t²)`, () => {
    // The springs make one ring running out at c instead, which this test tells apart.
    const d = PLAN.dispersion;
    const w = new CpuWater(mode, PLAN.simSize, { whiteWater: false });
    // First the calm sea with the boat at rest: does the boat alone make waves?
    w.step(60);
    let quiet = 0;
    for (const h of w.read().field.height) quiet = Math.max(quiet, Math.abs(h));
    // The hump, added to the water as it is, centred on a cell 40 m to port of the boat.
    const { field: f0, boat: b0 } = w.read();
    const ci = Math.round((b0.x - d.offsetM - f0.originX) / f0.cellSizeM), cj = Math.round((b0.z - f0.originZ) / f0.cellSizeM);
    const h = f0.height;
    for (let j = 0; j < f0.size; j++) {
      for (let i = 0; i < f0.size; i++) {
        const r2 = ((i - ci) ** 2 + (j - cj) ** 2) * f0.cellSizeM ** 2;
        if (r2 < 100 * d.sigmaM * d.sigmaM) h[j * f0.size + i] += d.amplitudeM * Math.exp(-r2 / (2 * d.sigmaM * d.sigmaM));
      }
    }
    w.writeHeight(h);
    const centre = { x: f0.originX + ci * f0.cellSizeM, z: f0.originZ + cj * f0.cellSizeM };
    console.log(`[${mode}] boat at rest on a calm sea, 1 s: max |h| ${quiet.toExponential(2)} m; hump ${d.amplitudeM} m, σ ${d.sigmaM} m at (${centre.x}, ${centre.z})`);
    let t = 0;
    const seen: number[] = [];
    for (const T of d.times) {
      w.step(steps(T - t));
      t = T;
      const { field, boat } = w.read();
      expect(Math.hypot(boat.x, boat.z)).toBe(0); // the boat stayed put
      const m = measureDispersion(field, centre, T);
      const off = m.spans.filter((s) => Math.abs(s.ratio - 1) > d.tolerance);
      console.log(
        `[${mode}] t = ${T} s: ${m.spans.length ? m.spans.map((s) => `λ ${f1(s.wavelengthM)} m at r ${f1(s.rM)} m (×${s.ratio.toFixed(2)})`).join(', ') : 'no full wave with 2 m ≤ 8πr²/(gt²) ≤ 20 m'}; ` +
          `largest |h| ${m.peak.heightM.toExponential(2)} m at r ${f1(m.peak.rM)} m, highest crest ${m.crest.heightM.toExponential(2)} m at r ${f1(m.crest.rM)} m, ` +
          `nothing over 5 % beyond ${f1(m.frontM)} m (c·t = ${f1(SPRINGS_C * T)} m)`,
      );
      if (mode === 'dispersive') {
        expect(m.spans.length, `full waves at t = ${T} s`).toBeGreaterThanOrEqual(3);
        expect(off, `waves off 8πr²/(g t²) by more than ${d.tolerance * 100} % at t = ${T} s`).toEqual([]);
        seen.push(...m.spans.map((s) => s.expectedM));
      } else {
        // One ring, running out at c: its crest within 10 % of c·t, calm beyond it, and no train
        // of waves obeying deep water's relation inside it.
        expect(Math.abs(m.crest.rM / (SPRINGS_C * T) - 1), 'the crest against c·t').toBeLessThan(0.1);
        expect(m.frontM / (SPRINGS_C * T), 'where the water is calm again, over c·t').toBeLessThan(1.1);
        const holds = m.spans.length >= 3 && off.length === 0;
        expect(holds, `the springs at t = ${T} s should not follow deep water's rings`).toBe(false);
      }
    }
    if (mode === 'dispersive') {
      // The waves measured cover 2 to 20 m.
      expect(Math.min(...seen)).toBeLessThan(3);
      expect(Math.max(...seen)).toBeGreaterThan(15);
    }
  });

  test(`volume (${mode}): the mean level drifts less than 0.1 mm while a hump's waves are inside the domain`, () => {
    const v = PLAN.volume;
    const w = new CpuWater(mode, v.simSize);
    const n = v.simSize, c = n / 2; // the boat's cell: the domain is centred on it
    const h = new Float32Array(n * n);
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const r2 = ((i - c) ** 2 + (j - c) ** 2) * w.p.cellSizeM ** 2;
        h[j * n + i] = v.amplitudeM * Math.exp(-r2 / (2 * v.sigmaM * v.sigmaM));
      }
    }
    w.writeHeight(h);
    const band = defaultSimParams(n).spongeCells;
    const levels: { mean: number; edge: number; max: number }[] = [];
    for (let r = 0; r <= Math.round(v.seconds / v.readEveryS); r++) {
      if (r) w.step(steps(v.readEveryS));
      const f = w.read().field;
      let s = 0, edge = 0, max = 0;
      for (let j = 0; j < n; j++) {
        for (let i = 0; i < n; i++) {
          const x = f.height[j * n + i]!;
          s += x;
          max = Math.max(max, Math.abs(x));
          if (Math.min(i, j, n - 1 - i, n - 1 - j) < band) edge = Math.max(edge, Math.abs(x));
        }
      }
      levels.push({ mean: s / (n * n), edge, max });
    }
    const humpMean = humpVolume(v.amplitudeM, v.sigmaM) / (n * w.p.cellSizeM) ** 2;
    const drift = levels.map((l) => l.mean - levels[0]!.mean);
    console.log(
      `[${mode}] mean level ${(levels[0]!.mean * 1000).toFixed(4)} mm at the start (the hump's ${(humpMean * 1000).toFixed(4)} mm); drift every ${v.readEveryS} s: ` +
        `${drift.map((x) => (x * 1000).toFixed(4)).join(', ')} mm; largest |h| in the absorbing band ${Math.max(...levels.map((l) => l.edge)).toExponential(1)} m (of ${levels[0]!.max.toFixed(2)} m)`,
    );
    expect(Math.abs(levels[0]!.mean / humpMean - 1)).toBeLessThan(0.01);
    for (const x of drift) expect(Math.abs(x)).toBeLessThan(v.maxDriftM);
  });
}

