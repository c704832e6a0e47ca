import { test, expect } from '@playwright/test';
import { Fft2 } from '../../src/math/fft.ts';
import { cascadeTiles, FINEST_RATIO, GRAVITY, pmPeak, WindSea, windToward } from '../../src/sea/wind-sea.ts';
import { sumFinest } from '../../src/render/wind-sea-textures.ts';
import { VERTEX_SLOPE_SPACINGS, vertexSlopeCascades } from '../../src/render/wind-sea-shading.ts';
import { seaGridConfig } from '../../src/render/sea-grid.ts';
import { QUALITY_PROFILES } from '../../src/options.ts';

// The wind sea's statistics against Pierson–Moskowitz's closed forms (docs/physics.md, "The
// wind sea"): Hs ≈ 0.21·U²/g, Tp ≈ 0.73·U, Tz ≈ 0.71·Tp. Bounds ±20 %.

const sea = (windMps: number, seed = 7, windFromDeg = 225, geoWavelengthM = 8) => new WindSea({ windMps, windFromDeg, seed, geoWavelengthM });

// Sizes of odd and even log2, and one of several column blocks (src/math/fft.ts's BLOCK is 32).
for (const n of [8, 16, 64]) {
  test(`the FFT matches a direct sum, both ways, at ${n}²`, () => {
    const f = new Fft2(n);
    const re = new Float64Array(n * n), im = new Float64Array(n * n);
    for (let k = 0; k < n * n; k++) {
      re[k] = Math.sin(k * 1.3) + (0.2 * k) / n;
      im[k] = Math.cos(k * 0.7);
    }
    const r0 = re.slice(), i0 = im.slice();
    f.transform(re, im, 1);
    for (const [u, v] of [[1, 2], [5, 0], [7, 7], [n - 1, n / 2 + 1], [0, n - 3]] as const) {
      let sr = 0, si = 0;
      for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
        const a = (2 * Math.PI * (u * i + v * j)) / n;
        sr += r0[j * n + i]! * Math.cos(a) - i0[j * n + i]! * Math.sin(a);
        si += r0[j * n + i]! * Math.sin(a) + i0[j * n + i]! * Math.cos(a);
      }
      expect(re[v * n + u]).toBeCloseTo(sr, 8);
      expect(im[v * n + u]).toBeCloseTo(si, 8);
    }
    f.transform(re, im, -1);
    // The round trip, every cell (one expect: thousands of them cost seconds).
    let worst = 0;
    for (let k = 0; k < n * n; k++) worst = Math.max(worst, Math.abs(re[k]! / (n * n) - r0[k]!), Math.abs(im[k]! / (n * n) - i0[k]!));
    expect(worst).toBeLessThan(1e-12);
  });
}

test('the peak is Pierson–Moskowitz’s: Tp = 0.73·U, Hs = 0.21·U²/g', () => {
  for (const u of [5, 8, 15]) {
    const p = pmPeak(u);
    expect(p.periodS / u).toBeCloseTo(0.73, 2);
    expect(p.hsM / ((u * u) / GRAVITY)).toBeCloseTo(0.209, 2);
  }
});

test('wind 0 is no sea at all; the compass is as the options say', () => {
  const s = sea(0);
  expect(s.active).toBe(false);
  s.update(3);
  expect(s.heightAt(12, -40)).toBe(0);
  const [x0, z0] = windToward(0);
  expect([x0, z0].map((v) => Math.round(v * 1e9) / 1e9)).toEqual([-0, 1]); // from −z: toward +z
  const [x90, z90] = windToward(90);
  expect(Math.round(x90 * 1e9) / 1e9).toBe(-1); // from +x: toward −x
  expect(Math.abs(z90)).toBeLessThan(1e-9);
});

test('the cascades: largest tile 16 peak wavelengths, each 4.3 times the next but the finest exactly 4, at most four', () => {
  expect(cascadeTiles(0)).toEqual([]);
  for (const u of [3, 5, 8, 15, 25]) {
    const t = cascadeTiles(u);
    expect(t[0]).toBeCloseTo(16 * pmPeak(u).wavelengthM, 6);
    expect(t.length).toBeGreaterThanOrEqual(2);
    for (let i = 1; i < t.length - 1; i++) expect(t[i - 1]! / t[i]!).toBeCloseTo(4.3, 9);
    // Exactly: the sum texture of the two finest repeats with the larger of them.
    expect(t[t.length - 2]! / t[t.length - 1]!).toBe(4);
  }
  expect(cascadeTiles(25).length).toBe(4);
});

for (const u of [8, 12]) {
  test(`wind ${u}: the drawn variance gives Hs within 20 % of 0.21·U²/g, over seeds`, () => {
    const want = (0.21 * u * u) / GRAVITY;
    for (const seed of [1, 2, 3]) {
      const s = sea(u, seed);
      const hs = 4 * Math.sqrt(s.heightVariance);
      console.log(`wind ${u} seed ${seed}: spectrum Hs ${hs.toFixed(3)} m, 0.21·U²/g ${want.toFixed(3)} m (ratio ${(hs / want).toFixed(3)})`);
      expect(Math.abs(hs / want - 1)).toBeLessThan(0.05);
    }
  });

  test(`wind ${u}: 4σ of heightAt over 200 m squares and the zero up-crossing period at a point`, () => {
    const want = (0.21 * u * u) / GRAVITY;
    const s = sea(u, 11);
    // The 200 m square at one instant, 2 m apart, at several places and times (one square holds
    // only a few peak wavelengths, so single squares scatter; their pooled σ is the measure).
    let sum = 0, sum2 = 0, count = 0;
    for (const [t, cx, cz] of [[0, 0, 0], [37, 500, -300], [81, -900, 1200], [140, 2000, 40]] as const) {
      s.update(t);
      for (let j = 0; j < 100; j++) for (let i = 0; i < 100; i++) {
        const h = s.heightAt(cx + i * 2, cz + j * 2);
        sum += h;
        sum2 += h * h;
        count++;
      }
    }
    const mean = sum / count;
    const hs = 4 * Math.sqrt(sum2 / count - mean * mean);
    console.log(`wind ${u}: 4σ over four 200 m squares ${hs.toFixed(3)} m against ${want.toFixed(3)} m (ratio ${(hs / want).toFixed(3)})`);
    expect(Math.abs(hs / want - 1)).toBeLessThan(0.2);
    // 120 s at a fixed point, every 1/60 s step.
    const tp = pmPeak(u).periodS;
    let last = 0, ups = 0, first = -1, lastUp = -1;
    for (let k = 0; k <= 7200; k++) {
      s.update(k / 60);
      const h = s.heightAt(3.7, -12.1);
      if (k > 0 && last < 0 && h >= 0) {
        ups++;
        if (first < 0) first = k;
        lastUp = k;
      }
      last = h;
    }
    const tz = (lastUp - first) / 60 / (ups - 1);
    console.log(`wind ${u}: Tz ${tz.toFixed(2)} s over ${ups} up-crossings; 0.71·Tp = ${(0.71 * tp).toFixed(2)} s (ratio ${(tz / (0.71 * tp)).toFixed(3)})`);
    expect(Math.abs(tz / (0.71 * tp) - 1)).toBeLessThan(0.2);
  });
}

test('heightAt is the height of the displaced point: p0 + D(p0) lands where asked', () => {
  const s = sea(10, 3);
  s.update(12.5);
  const c = s.cascades.filter((k) => k.geometry);
  for (const [x, z] of [[0, 0], [13.2, -7.7], [-250, 91]] as const) {
    const h = s.heightAt(x, z);
    // Search the rest point by brute force on a fine grid around (x, z).
    let best = Infinity, bh = 0;
    for (let j = -200; j <= 200; j++) for (let i = -200; i <= 200; i++) {
      const px = x + i * 0.02, pz = z + j * 0.02;
      let dx = 0, dz = 0, hh = 0;
      for (const k of c) {
        dx += k.sample(px, pz, 0);
        dz += k.sample(px, pz, 2);
        hh += k.sample(px, pz, 1);
      }
      const e = Math.hypot(px + dx - x, pz + dz - z);
      if (e < best) {
        best = e;
        bh = hh;
      }
    }
    expect(best).toBeLessThan(0.02);
    expect(Math.abs(h - bh)).toBeLessThan(0.01);
  }
});

test('the same seed gives the same sea; another seed another', () => {
  const a = sea(8, 5), b = sea(8, 5), c = sea(8, 6);
  a.update(4); b.update(4); c.update(4);
  expect(a.heightAt(10, 20)).toBe(b.heightAt(10, 20));
  expect(a.heightAt(10, 20)).not.toBe(c.heightAt(10, 20));
});

// The sea's fragments read the finest two cascades' slopes from one texture of their sum
// (src/render/wind-sea-textures.ts): texel p of the sum is the larger tile bilinearly at world
// p·L/(4n) plus the finer tile's texel p mod n, as bytes over the stated range.
test('the sum of the two finest cascades: each texel the larger tile blended plus the finer, within a byte', () => {
  const s = sea(5);
  s.update(3.25, true);
  const [coarse, fine] = s.cascades.slice(-2) as [typeof s.cascades[0], typeof s.cascades[0]];
  expect(coarse.tileM / fine.tileM).toBe(FINEST_RATIO);
  const n = coarse.n, size = n * FINEST_RATIO;
  const range = (ch: number[]) => [coarse, fine].reduce((a, c) => a + Math.max(...Array.from({ length: n * n }, (_, p) => Math.max(...ch.map((k) => Math.abs(c.slope[p * 4 + k]!))))), 0);
  const slopeRange = range([0, 1]), squeezeRange = range([2]);
  const bytes = sumFinest(coarse.slope, fine.slope, n, slopeRange, squeezeRange, new Uint8Array(size * size * 4));
  let worst = 0;
  for (let j = 0; j < size; j += 7) {
    for (let i = 0; i < size; i += 5) {
      // World (x, z) of the texel, in the larger tile's cells: between cells ⌊u⌋ and ⌊u⌋ + 1.
      const u = i / FINEST_RATIO, v = j / FINEST_RATIO;
      const i0 = Math.floor(u), j0 = Math.floor(v), fu = u - i0, fv = v - j0;
      const at = (ii: number, jj: number, ch: number) => coarse.slope[(((jj % n) * n) + (ii % n)) * 4 + ch]!;
      for (let ch = 0; ch < 3; ch++) {
        const big = (at(i0, j0, ch) * (1 - fu) + at(i0 + 1, j0, ch) * fu) * (1 - fv) + (at(i0, j0 + 1, ch) * (1 - fu) + at(i0 + 1, j0 + 1, ch) * fu) * fv;
        const want = big + fine.slope[((j % n) * n + (i % n)) * 4 + ch]!;
        const r = ch < 2 ? slopeRange : squeezeRange;
        const got = ((bytes[(j * size + i) * 4 + ch]! - 127) / 127) * r;
        // Half a byte's step, and float32's rounding.
        worst = Math.max(worst, Math.abs(got - want) / (r / 254));
      }
    }
  }
  expect(worst).toBeLessThanOrEqual(1.001);
  // The slopes are resolved: a byte's step is well under the field's spread.
  expect(slopeRange / 127).toBeLessThan(0.01);
});

test('which cascades shade per vertex on the 2 m grid: those whose shortest wave is 6 spacings or more, never the finest', () => {
  const cfg = seaGridConfig(QUALITY_PROFILES.low.seaPatchWind);
  const spacing = cfg.leafSizeM / cfg.patch;
  expect(spacing).toBe(2);
  for (const u of [1, 3, 5, 8, 15, 25]) {
    const s = sea(u);
    const v = vertexSlopeCascades(s, cfg);
    expect(v).toBeLessThan(Math.max(1, s.cascades.length));
    s.cascades.forEach((c, i) => expect(i < v).toBe(c.shortestM >= VERTEX_SLOPE_SPACINGS * spacing && i < s.cascades.length - 1));
  }
  expect(vertexSlopeCascades(sea(5), cfg)).toBe(1);
  expect(vertexSlopeCascades(sea(8), cfg)).toBe(2);
});
