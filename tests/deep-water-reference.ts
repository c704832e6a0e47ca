/**
 * Exact linear deep-water solutions on a periodic grid, computed by FFT: what a perfect
 * dispersive solver (ω² = g·k for every wavenumber the grid holds) would show. The unit tests
 * run tests/wake-analysis.ts on them to check that the physics tests' thresholds are met by the
 * right physics at the sim's resolution (0.5 m cells), not only by idealised formulas.
 *
 * Fields come in readWater()'s layout (row-major, i along +x, j along +z).
 */
import { G, type Pose, type WaterField } from './wake-analysis.ts';
import { hullDepth, type HullShape } from '../src/sim/hull.ts';
import { displacementKernel } from '../src/sim/domain.ts';
import { Fft2 } from '../src/math/fft.ts';
import { shortWaveDecay } from '../src/sim/spectral-grid.ts';

const transforms = new Map<number, Fft2>();

/** 2-D FFT of an n × n row-major array, in place (src/math/fft.ts); `inverse` includes the 1/n². */
export function fft2(re: Float64Array, im: Float64Array, n: number, inverse = false): void {
  let f = transforms.get(n);
  if (!f) transforms.set(n, (f = new Fft2(n)));
  f.transform(re, im, inverse ? 1 : -1);
  if (!inverse) return;
  const s = 1 / (n * n);
  for (let i = 0; i < re.length; i++) {
    re[i] *= s;
    im[i] *= s;
  }
}

/** The wavenumber (rad/m) of FFT bin m of n at spacing dx. */
const waveNumber = (m: number, n: number, dx: number): number => ((m < n / 2 ? m : m - n) * 2 * Math.PI) / (n * dx);

export interface ReferenceField extends WaterField {
  height: Float32Array;
  velocity: Float32Array;
}

/**
 * Cauchy–Poisson: a Gaussian hump h₀ = A·exp(−r²/2σ²) let go from rest at cell (ci, cj), t
 * seconds later: every Fourier mode is ĥ₀(k)·cos(√(g|k|)·t). The domain is periodic, so keep t
 * short enough that what matters has not come round (the long waves, faint, go first).
 */
export function cauchyPoissonField(o: { size: number; cellSizeM: number; amplitudeM: number; sigmaM: number; tS: number; ci: number; cj: number }): ReferenceField {
  const { size: n, cellSizeM: dx } = o;
  const re = new Float64Array(n * n), im = new Float64Array(n * n);
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const r2 = ((i - o.ci) ** 2 + (j - o.cj) ** 2) * dx * dx;
      re[j * n + i] = o.amplitudeM * Math.exp(-r2 / (2 * o.sigmaM * o.sigmaM));
    }
  }
  fft2(re, im, n);
  const vr = new Float64Array(n * n), vi = new Float64Array(n * n);
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const k = j * n + i;
      const w = Math.sqrt(G * Math.hypot(waveNumber(i, n, dx), waveNumber(j, n, dx)));
      const c = Math.cos(w * o.tS), s = Math.sin(w * o.tS);
      vr[k] = -w * s * re[k];
      vi[k] = -w * s * im[k];
      re[k] *= c;
      im[k] *= c;
    }
  }
  fft2(re, im, n, true);
  fft2(vr, vi, n, true);
  return { size: n, cellSizeM: dx, originX: -o.ci * dx, originZ: -o.cj * dx, height: Float32Array.from(re), velocity: Float32Array.from(vr) };
}

/**
 * The steady wake of a hull-shaped pressure patch moving at U on deep water, in the frame that
 * moves with it: the boat at world (0, 0), heading 0 (moving along −z), at cell (size/2, boatJ).
 * The pressure (over density) is g × the hull's depth, which alone would press a hull-shaped
 * dent; Fourier mode k then answers as a damped oscillator forced at the frequency U·k_z at
 * which the moving patch passes it:
 *   ĥ = −|k|·P̂ / (g|k| − U²k_z² + 2iμU·k_z),   v̂ = iU·k_z·ĥ,
 * μ a small damping rate (1/s) that stands for the radiation condition (waves trail the source)
 * and keeps what leaves the periodic domain behind from coming back in ahead.
 *
 * This is the dispersive step's hull (docs/physics.md, "The dispersive step"): it keeps w = h + d
 * and adds the change of d to w, so w' = v + d', v' = −g|k|·w, which is h'' = −g|k|·h − g|k|·d for
 * h = w − d: the pressure g·d. Behind the hull (d = 0) what readWater reports is this h. To hold
 * the sim to it as its grid carries it, `footprint: 'cell'` takes d as the step does (the mean of
 * four sub-samples a cell) and `shortWave` adds the step's extra decay of waves under 4 cells, so
 * μ becomes μ(k) = dampingPerS + shortWaveDecay(|k|) (the step's amplitude decay is half its
 * dampingPerS, src/sim/params.ts).
 *
 * `forcing: 'displacement'` forces the water as the springs' step does instead (shaders/sim-step.frag):
 * the hull's depth d pushes the surface down and hands the volume to the cells around through
 * the 5×5 kernel K, an imposed displacement q = K∗d − d carried along with the hull. With
 * h' = v + q', v' = −g|k|·h − 2μv, a mode answers as
 *   ĥ = q̂·s(s + 2μ) / (s² + 2μs + g|k|),   s = iU·k_z,
 * the same waves as the pressure's on the resonance curve (g|k| = U²k_z²) but weighted by
 * K̂ − 1, which takes out the long waves and favours those of a few cells.
 */
export function steadyWakeField(o: {
  size: number;
  cellSizeM: number;
  speedMps: number;
  hull: HullShape;
  dampingPerS: number;
  boatJ: number;
  forcing?: 'pressure' | 'displacement';
  /** 'cell': the depth averaged over four sub-samples a cell, as the dispersive step takes it. */
  footprint?: 'point' | 'cell';
  /** Extra amplitude decay (1/s) of the short waves, as the dispersive step's (src/sim/spectral-grid.ts, shortWaveDecay). */
  shortWave?: { fromK: number; ratePerS: number };
}): { field: ReferenceField; boat: Pose } {
  const { size: n, cellSizeM: dx, speedMps: U } = o;
  const displacement = o.forcing === 'displacement';
  const bi = n / 2, bj = o.boatJ;
  const depth = new Float64Array(n * n);
  // Heading 0: forward is −z, starboard +x.
  const q = o.footprint === 'cell' ? [-0.25 * dx, 0.25 * dx] : [0];
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      let s = 0;
      for (const a of q) for (const b of q) s += hullDepth(o.hull, -(j - bj) * dx + a, (i - bi) * dx + b);
      depth[j * n + i] = s / (q.length * q.length);
    }
  }
  // The forcing's field: g·d (pressure over density) or q = K∗d − d (displacement).
  const pr = new Float64Array(n * n), pi = new Float64Array(n * n);
  if (displacement) {
    const kern = displacementKernel(1.2);
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        let s = 0;
        for (let q = 0; q < 25; q++) s += kern[q] * depth[((j + Math.floor(q / 5) - 2 + n) % n) * n + ((i + (q % 5) - 2 + n) % n)];
        pr[j * n + i] = s - depth[j * n + i];
      }
    }
  } else {
    for (let k = 0; k < n * n; k++) pr[k] = G * depth[k];
  }
  fft2(pr, pi, n);
  const hr = new Float64Array(n * n), hi = new Float64Array(n * n);
  const vr = new Float64Array(n * n), vi = new Float64Array(n * n);
  for (let j = 0; j < n; j++) {
    const kz = waveNumber(j, n, dx);
    for (let i = 0; i < n; i++) {
      const k = j * n + i;
      const kk = Math.hypot(waveNumber(i, n, dx), kz);
      if (kk === 0) continue;
      const mu = o.dampingPerS + (o.shortWave ? shortWaveDecay(kk, o.shortWave.fromK, o.shortWave.ratePerS) : 0);
      // numerator / (a + ib): −kk·P̂, or q̂·s(s + 2μ) = q̂·(−U²kz² + 2iμU·kz)
      const a = G * kk - U * U * kz * kz, b = 2 * mu * U * kz;
      const den = a * a + b * b;
      const nr = displacement ? -U * U * kz * kz * pr[k] - b * pi[k] : -kk * pr[k];
      const ni = displacement ? -U * U * kz * kz * pi[k] + b * pr[k] : -kk * pi[k];
      hr[k] = (nr * a + ni * b) / den;
      hi[k] = (ni * a - nr * b) / den;
      // v̂ = iU·kz·ĥ
      vr[k] = -U * kz * hi[k];
      vi[k] = U * kz * hr[k];
    }
  }
  fft2(hr, hi, n, true);
  fft2(vr, vi, n, true);
  const field: ReferenceField = { size: n, cellSizeM: dx, originX: -bi * dx, originZ: -bj * dx, height: Float32Array.from(hr), velocity: Float32Array.from(vr) };
  return { field, boat: { x: 0, z: 0, headingRad: 0 } };
}
