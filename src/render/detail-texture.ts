import { mulberry32 } from '../math/scalar.ts';

/**
 * The sea's detail texture, generated once at start-up from the seed (so screenshots are
 * stable): a tileable fractal height field of small ripples and an independent foam noise.
 *   R, G  slope ∂h/∂x, ∂h/∂z of the ripple field, 0.5 = flat (scaled to ±1 over 0..1)
 *   B     the foam's lace ÷ 2: ridged noise, (1 − |2n − 1|)⁶ of an fBm n, the larger of it and
 *         0.8 × the same at four times the frequency (offset 0.37): thin threads about the noise's
 *         middle, so thinning foam keeps them and breaks into streaks and lace, not clumps;
 *         read by the same tap as the still ripple layer (sea.frag), so it costs no tap
 *   A     ripple height 0..1
 * Everything is periodic over the texture, so it tiles without seams.
 */
export function makeDetailTexels(size: number, seed: number): Uint8Array {
  const ripple = fbm(size, seed, [4, 8, 16, 32], [1, 0.55, 0.3, 0.16]);
  const foam = fbm(size, seed ^ 0x9e3779b9, [8, 16, 32, 64], [1, 0.6, 0.35, 0.2]);
  normalise(ripple);
  normalise(foam);
  const out = new Uint8Array(size * size * 4);
  // Slopes in texels; the factor makes the steepest about ±1 after encoding.
  let maxSlope = 1e-9;
  const sx = new Float32Array(size * size);
  const sz = new Float32Array(size * size);
  for (let j = 0; j < size; j++) {
    for (let i = 0; i < size; i++) {
      const k = j * size + i;
      sx[k] = (ripple[j * size + ((i + 1) % size)] - ripple[j * size + ((i + size - 1) % size)]) / 2;
      sz[k] = (ripple[((j + 1) % size) * size + i] - ripple[((j + size - 1) % size) * size + i]) / 2;
      maxSlope = Math.max(maxSlope, Math.abs(sx[k]), Math.abs(sz[k]));
    }
  }
  for (let k = 0; k < size * size; k++) {
    out[k * 4] = Math.round(127.5 + 127.5 * (sx[k] / maxSlope));
    out[k * 4 + 1] = Math.round(127.5 + 127.5 * (sz[k] / maxSlope));
    out[k * 4 + 2] = Math.round(255 * 0.5 * foamNoise(foam, size, k));
    out[k * 4 + 3] = Math.round(255 * ripple[k]);
  }
  return out;
}

/** The lace at texel k (0..1): ridges of n₁ there and of n₂ at four times the frequency, offset 0.37. */
function foamNoise(foam: Float32Array, size: number, k: number): number {
  const i = k % size;
  const j = (k - i) / size;
  const off = Math.round(0.37 * size);
  const n1 = foam[k];
  const n2 = foam[((4 * j + off) % size) * size + ((4 * i + off) % size)];
  const ridge = (n: number): number => (1 - Math.abs(2 * n - 1)) ** 6;
  return Math.max(ridge(n1), 0.8 * ridge(n2));
}

/** Periodic value-noise fBm: `cells` lattice cells across the texture per octave. */
function fbm(size: number, seed: number, cells: number[], amps: number[]): Float32Array {
  const out = new Float32Array(size * size);
  const rnd = mulberry32(seed);
  cells.forEach((c, o) => {
    const lattice = new Float32Array(c * c);
    for (let k = 0; k < lattice.length; k++) lattice[k] = rnd();
    for (let j = 0; j < size; j++) {
      const fy = (j / size) * c;
      const y0 = Math.floor(fy);
      const ty = smooth(fy - y0);
      for (let i = 0; i < size; i++) {
        const fx = (i / size) * c;
        const x0 = Math.floor(fx);
        const tx = smooth(fx - x0);
        const a = lattice[(y0 % c) * c + (x0 % c)];
        const b = lattice[(y0 % c) * c + ((x0 + 1) % c)];
        const d = lattice[((y0 + 1) % c) * c + (x0 % c)];
        const e = lattice[((y0 + 1) % c) * c + ((x0 + 1) % c)];
        out[j * size + i] += amps[o] * (a + (b - a) * tx + (d - a + (e - d - b + a) * tx) * ty);
      }
    }
  });
  return out;
}

function smooth(t: number): number {
  return t * t * t * (t * (t * 6 - 15) + 10);
}

function normalise(a: Float32Array): void {
  let lo = Infinity, hi = -Infinity;
  for (const v of a) {
    lo = Math.min(lo, v);
    hi = Math.max(hi, v);
  }
  const span = hi - lo || 1;
  for (let k = 0; k < a.length; k++) a[k] = (a[k] - lo) / span;
}
