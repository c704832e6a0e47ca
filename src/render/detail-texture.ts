import { mulberry32 } from '../math/scalar.ts';

/**
 * The sea's detail texture, generated once at start-up from the seed (so screenshots are
 * stable): a tileable fractal height field of small ripples and an independent foam noise.
 *   R, G  slope ∂h/∂x, ∂h/∂z of the ripple field, 0.5 = flat (scaled to ±1 over 0..1)
 *   B     the foam's lace ÷ 2: a cellular network, as foam that thins opens into holes that
 *         grow until only threads between them are left (foamLace below); read by the same tap
 *         as the still ripple layer (sea.frag), so it costs no tap
 *   A     ripple height 0..1
 * Everything is periodic over the texture, so it tiles without seams.
 */
export function makeDetailTexels(size: number, seed: number): Uint8Array {
  const ripple = fbm(size, seed, [4, 8, 16, 32], [1, 0.55, 0.3, 0.16]);
  const foam = fbm(size, seed ^ 0x9e3779b9, [8, 16, 32, 64], [1, 0.6, 0.35, 0.2]);
  normalise(ripple);
  normalise(foam);
  const lace = foamLace(size, seed, foam);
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
    out[k * 4 + 2] = Math.round(255 * 0.5 * lace[k]);
    out[k * 4 + 3] = Math.round(255 * ripple[k]);
  }
  return out;
}

/**
 * The foam's lace (0..1): 1 on the edges between the cells of two periodic Voronoi networks
 * (LACE_CELLS across the texture), falling to 0 toward each cell's middle, so a threshold that
 * rises as the foam thins (sea.frag) opens holes at the cells' middles that grow into polygons
 * until only threads between them are left: how a patch of white water decays into lace. The
 * larger network carries the smaller one's threads inside its cells (0.9 of its weight); an
 * fBm `breaks` (0..1) thins the threads in places, so the last of them are streaks, not rings.
 */
const LACE_CELLS = [9, 26];

function foamLace(size: number, seed: number, breaks: Float32Array): Float32Array {
  const out = new Float32Array(size * size);
  const rnd = mulberry32(seed ^ 0x5bd1e995);
  LACE_CELLS.forEach((c, o) => {
    // One feature point per lattice cell, jittered inside it.
    const px = new Float32Array(c * c), pz = new Float32Array(c * c);
    for (let k = 0; k < c * c; k++) {
      px[k] = (k % c) + 0.1 + 0.8 * rnd();
      pz[k] = Math.floor(k / c) + 0.1 + 0.8 * rnd();
    }
    const weight = o === 0 ? 1 : 0.9;
    for (let j = 0; j < size; j++) {
      for (let i = 0; i < size; i++) {
        // The lattice bent by the fBm (periodic, so the network still tiles): curved,
        // uneven cells, not a net's.
        const w = breaks[((j + 61) % size) * size + ((i + 23) % size)] - 0.5;
        const v = breaks[((j + 143) % size) * size + ((i + 89) % size)] - 0.5;
        const x = ((i + 0.5) / size) * c + 1.4 * w, z = ((j + 0.5) / size) * c + 1.4 * v;
        const cx = Math.floor(x), cz = Math.floor(z);
        // The nearest two feature points (F1, F2) among the 3×3 cells about this one, wrapped.
        let f1 = Infinity, f2 = Infinity;
        for (let b = -1; b <= 1; b++) {
          for (let a = -1; a <= 1; a++) {
            const ia = (cx + a + c) % c, jb = (cz + b + c) % c;
            const k = jb * c + ia;
            const dx = px[k] - (ia - (cx + a)) - x, dz = pz[k] - (jb - (cz + b)) - z;
            const d = Math.sqrt(dx * dx + dz * dz);
            if (d < f1) { f2 = f1; f1 = d; } else if (d < f2) f2 = d;
          }
        }
        // The distance to the cells' edge, in cells: 0 on it, about 0.5 at a cell's middle.
        const edge = Math.min(1, (f2 - f1) / 0.5);
        const k = j * size + i;
        const thread = (1 - edge) ** 3 * (0.3 + 0.7 * breaks[(k + o * 97 * size) % (size * size)]);
        out[k] = Math.max(out[k], weight * thread);
      }
    }
  });
  return out;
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
