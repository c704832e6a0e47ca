import { test, expect } from '@playwright/test';
import { SimulationError } from '../../src/errors.ts';
import { Domain, displacementKernel } from '../../src/sim/domain.ts';
import { DEFAULT_HULL, hullDepth, hullDepthAt } from '../../src/sim/hull.ts';
import { defaultSimParams, validateSimParams } from '../../src/sim/params.ts';
import { ReferenceSim } from '../../src/sim/reference.ts';
import { SpectralReference } from '../../src/sim/spectral-reference.ts';
import { fftSize, rotationTable, splitStages } from '../../src/sim/spectral-grid.ts';

test('the CFL bound is checked: an unstable wave speed is refused with a sentence', () => {
  const ok = defaultSimParams(256);
  expect(() => validateSimParams(ok)).not.toThrow();
  // dx = 0.5 m, dt = 1/60 s: c·dt/dx ≤ 1/√2 allows c up to ~21.2 m/s.
  expect(() => validateSimParams({ ...ok, waveSpeedMps: 21 })).not.toThrow();
  let err: unknown;
  try {
    validateSimParams({ ...ok, waveSpeedMps: 22 });
  } catch (e) {
    err = e;
  }
  expect(err).toBeInstanceOf(SimulationError);
  expect((err as Error).message).toContain('Courant number');
  expect((err as Error).message).toContain('up to 21.2 m/s');
  expect(() => validateSimParams({ ...ok, cellSizeM: 0 })).toThrow(SimulationError);
  expect(() => validateSimParams({ ...ok, dampingPerS: Number.NaN })).toThrow(SimulationError);
  expect(() => new ReferenceSim({ ...ok, waveSpeedMps: 40 })).toThrow(SimulationError);
});

test('an unstable scheme really does blow up (the bound is the real one)', () => {
  // Past the bound the checkerboard mode grows; under it, it stays bounded.
  const grow = (c: number): number => {
    const p = { ...defaultSimParams(16), waveSpeedMps: c, dampingPerS: 0, spongeRatePerS: 0, spongeCells: 1 };
    const n = 16;
    const h = new Float64Array(n * n), v = new Float64Array(n * n);
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) h[j * n + i] = (i + j) % 2 ? 0.01 : -0.01;
    const K = (c * c * p.dtS) / (p.cellSizeM * p.cellSizeM);
    for (let s = 0; s < 400; s++) {
      for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
        const at = (a: number, b: number) => h[((b + n) % n) * n + ((a + n) % n)];
        const k = j * n + i;
        v[k] += K * (at(i + 1, j) + at(i - 1, j) + at(i, j + 1) + at(i, j - 1) - 4 * h[k]);
      }
      for (let k = 0; k < n * n; k++) h[k] += p.dtS * v[k];
    }
    return Math.max(...h.map(Math.abs));
  };
  expect(grow(20)).toBeLessThan(0.05);
  expect(grow(23)).toBeGreaterThan(1);
});

test('the hull footprint: deepest at the keel, zero outside, pointed bow', () => {
  const hull = DEFAULT_HULL;
  expect(hullDepth(hull, 0, 0)).toBeCloseTo(hull.draftM, 6);
  expect(hullDepth(hull, hull.halfLengthM + 0.01, 0)).toBe(0);
  expect(hullDepth(hull, 0, hull.halfBeamM + 0.01)).toBe(0);
  // Narrower toward the bow than toward the stern at the same distance from midships.
  expect(hullDepth(hull, 1.8, 0.4)).toBeLessThan(hullDepth(hull, -1.8, 0.4));
  // A pose turned by heading h: forward is (−sin h, −cos h).
  const pose = { x: 10, z: 5, headingRad: Math.PI / 2 }; // bow toward −x
  expect(hullDepthAt(hull, pose, 10 - 1.5, 5)).toBeCloseTo(hullDepth(hull, 1.5, 0), 9);
  expect(hullDepthAt(hull, pose, 10, 5 - 0.5)).toBeCloseTo(hullDepth(hull, 0, 0.5), 9); // starboard is −z
});

test('the displacement kernel sums to one and is symmetric', () => {
  const k = displacementKernel(1.2);
  expect(k.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 6);
  for (let i = 0; i < 25; i++) expect(k[i]).toBeCloseTo(k[24 - i], 7);
  expect(k[12]).toBe(Math.max(...k));
});

test('the domain stays centred on the boat and scrolls by whole cells', () => {
  const d = new Domain(64, 0.5);
  d.reset(0, 0);
  expect([d.originX, d.originZ]).toEqual([-16, -16]);
  expect(d.update(0.2, -0.2)).toBe(false);
  expect(d.update(0.3, -0.3)).toBe(true);
  expect([d.shiftX, d.shiftZ]).toEqual([1, -1]);
  d.update(100, 0);
  expect(d.shiftX).toBe(199);
  expect(d.originX + 32 * 0.5).toBe(100);
});

test('reference: forcing conserves volume while the waves are inside the domain', () => {
  const p = defaultSimParams(64);
  const sim = new ReferenceSim(p);
  const d = new Domain(64, p.cellSizeM);
  d.reset(0, 0);
  const now = { x: 0, z: 0, headingRad: 0 };
  const prev = { x: 0, z: 0, headingRad: 0 };
  let x = 0;
  for (let s = 0; s < 60; s++) {
    const px = x;
    x += 4 * p.dtS;
    d.update(x, 0);
    d.toLocal(now, x, 0, Math.PI / 2);
    d.toLocal(prev, px, 0, Math.PI / 2);
    sim.step(d.shiftX, d.shiftZ, DEFAULT_HULL, now, prev);
  }
  const vol = sim.height.reduce((a, b) => a + b, 0) * p.cellSizeM ** 2;
  const peak = Math.max(...sim.height.map(Math.abs));
  expect(peak).toBeGreaterThan(0.01);
  expect(Math.abs(vol)).toBeLessThan(1e-5);
});

test('the dispersive FFT: stages split into passes of at most the radix the GPU allows', () => {
  expect(splitStages(8, 3)).toEqual([3, 3, 2]);
  expect(splitStages(7, 3)).toEqual([3, 2, 2]);
  expect(splitStages(10, 3)).toEqual([3, 3, 2, 2]);
  expect(splitStages(7, 2)).toEqual([2, 2, 2, 1]);
  for (let n = 1; n <= 12; n++) for (const max of [1, 2, 3]) {
    const s = splitStages(n, max);
    expect(s.reduce((a, b) => a + b, 0)).toBe(n);
    expect(Math.max(...s)).toBeLessThanOrEqual(max);
  }
});

test('the spectral pass\'s table: every mode\'s mirror is its mirror\'s, the turns are rotations that decay', () => {
  const p = defaultSimParams(64);
  const m = fftSize(p.size);
  let wrongMirrors = 0, worst = 0, least = 1;
  for (const rr of [2, 4, 8]) {
    const t = rotationTable(p, m, rr);
    const layer = m * (m / 4) * 4;
    for (let h = 0; h < 2; h++) {
      for (let y = 0; y < m / 4; y++) {
        for (let xf = 0; xf < m; xf++) {
          const b = ((2 * h + 1) * (m / 4) + y) * m * 4 + xf * 4;
          const a = b - layer;
          const mirror = t[b + 2]!;
          const mx = mirror % m, mq = Math.floor(mirror / m);
          // The mirror's own entry (column index mq: half mq ≥ M/4) points back here.
          const mh = mq >= m / 4 ? 1 : 0;
          const back = t[((2 * mh + 1) * (m / 4) + (mq - mh * (m / 4))) * m * 4 + mx * 4 + 2]!;
          if (back !== xf + m * (y + h * (m / 4))) wrongMirrors++;
          // (d·cos)² + (d·sin/ω)·(d·ω·sin) = d²: at most 1, and near it (little damping).
          for (const d2 of [t[a]! ** 2 + t[a + 1]! * t[a + 2]!, t[a + 3]! ** 2 + t[b]! * t[b + 1]!]) {
            worst = Math.max(worst, d2);
            least = Math.min(least, d2);
          }
        }
      }
    }
  }
  expect(wrongMirrors).toBe(0);
  expect(worst).toBeLessThanOrEqual(1 + 1e-6);
  expect(least).toBeGreaterThan(0.85);
});

test('the dispersive step turns each mode by √(g·k)·dt a step (deep water\'s dispersion, ω² = g·k)', () => {
  // Undamped, no absorbing band, no hull in the domain: a standing wave cos(k·x) on the grid is
  // the step's own mode, and one step turns (h, v/ω) by ωΔt.
  const n = 64;
  const p = { ...defaultSimParams(n), dampingPerS: 0, spongeRatePerS: 0, shortWaveDampingPerS: 0 };
  const away = { x: 1e4, z: 1e4, headingRad: 0 };
  const dx = p.cellSizeM;
  for (const [mx, mz] of [[1, 0], [0, 3], [5, 2], [8, 8], [16, 0], [3, 11]] as const) {
    const ref = new SpectralReference(p);
    const kx = (2 * Math.PI * mx) / (n * dx), kz = (2 * Math.PI * mz) / (n * dx);
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) ref.height[j * n + i] = 0.1 * Math.cos(kx * i * dx + kz * j * dx);
    ref.volume = ref.height.reduce((a, h) => a + h, 0);
    ref.step(0, 0, DEFAULT_HULL, away, away);
    const k = Math.hypot(kx, kz), omega = Math.sqrt(p.gravityMps2 * k);
    // Project the new state on the mode: h = A cos φ·cos(k·x), v = −A ω sin φ·cos(k·x).
    let hh = 0, vv = 0, norm = 0;
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
      const c = Math.cos(kx * i * dx + kz * j * dx);
      hh += ref.height[j * n + i]! * c;
      vv += ref.velocity[j * n + i]! * c;
      norm += c * c;
    }
    const phase = Math.atan2(-vv / omega, hh);
    expect(Math.hypot(hh, vv / omega) / norm).toBeCloseTo(0.1, 5);
    expect(phase / (omega * p.dtS)).toBeCloseTo(1, 4);
  }
});
