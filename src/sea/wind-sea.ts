import { mulberry32 } from '../math/scalar.ts';
import { Fft2 } from '../math/fft.ts';

/**
 * The open sea around the wake: a seeded, directional, fully developed wind sea (Pierson–
 * Moskowitz, cos^2s(θ/2) spreading), as a few FFT cascades of different tile sizes
 * (Tessendorf), synthesised here on the CPU in double precision and sampled by the sea's
 * shaders from textures made of these same numbers (src/render/wind-sea-textures.ts). The
 * facts and the derivation are in docs/physics.md ("The wind sea"); why the CPU does the
 * transform is in docs/architecture.md. No GL, no DOM.
 *
 * Each cascade is an n×n periodic tile of side L. The surface point that rests at p0 is drawn at
 * p0 + D(p0) (Tessendorf's horizontal chop) with height h(p0); heights and displacements hold
 * only wavelengths the sea grid's vertices resolve (≥ `geoWavelengthM`), the slopes every
 * wavelength the cascades hold, so fine waves shade the sea without being drawn as geometry the
 * grid cannot carry. `heightAt` is that drawn surface's height at a world point.
 */

export const GRAVITY = 9.81;
/** Pierson–Moskowitz's constants (docs/physics.md): α, and ωp = PEAK·g/U. */
export const PM_ALPHA = 8.1e-3;
export const PM_PEAK = 0.877;
/** Spreading exponent s of D(θ) ∝ cos^2s(θ/2): half power about 42° either side of the wind. */
export const SPREAD_S = 5;
/** Horizontal chop λ: D = −λ·Σ k̂·a·sin(…). */
export const CHOP = 0.8;
/**
 * Whitecaps: the sea shows foam where the cascades' summed compression passes the threshold,
 * full WHITECAP_RAMP above it. The threshold falls with the wind (the steepness of the waves the
 * cascades hold hardly changes with it, the breaking does): measured on the fields (seed 1),
 * about 1 % of the surface at 8 m/s, 2 % at 12 and 6 % at 15; none at 5.
 */
export function whitecapThreshold(windMps: number): number {
  return Math.min(Math.max(0.24 - 0.006 * windMps, 0.14), 0.24);
}
export const WHITECAP_RAMP = 0.1;
/** Cells per cascade side. */
export const CASCADE_CELLS = 64;
/** A cascade holds wavelengths from L/16 (4 cells) up to the next cascade's L/16. */
const CELLS_PER_SHORTEST = 4;
/** Each cascade's tile is the next larger one's over this (not a simple ratio: tiles never line up). */
export const TILE_RATIO = 4.3;
/**
 * But the finest tile is exactly the one before it over this: the two then repeat together
 * every larger tile, and the sea's fragments read both from one texture of their sum
 * (src/render/wind-sea-textures.ts, one filtered tap instead of two). The larger cascades,
 * of other ratios, keep the whole from repeating.
 */
export const FINEST_RATIO = 4;
/** The largest tile is this many peak wavelengths: the peak then falls on the boundary between the two largest cascades. */
const TOP_TILE_PEAKS = 16;
/** Cascades stop once one reaches waves this short (m), or at MAX_CASCADES. */
const SHORTEST_M = 1.5;
export const MAX_CASCADES = 4;
/** Fixed-point iterations that find the rest point p0 drawn at a given (x, z). */
const INVERT_ITERATIONS = 6;

export interface WindSeaSpec {
  /** Wind speed at 19.5 m (m/s); 0 is a glassy sea. */
  windMps: number;
  /** The compass direction the wind blows from (deg): 0 from −z, 90 from +x. */
  windFromDeg: number;
  seed: number;
  /** Shortest wavelength (m) drawn as geometry (the rest only shades): 8 × the sea grid's finest spacing. */
  geoWavelengthM: number;
}

/** Peak angular frequency (rad/s), peak period (s), peak wavelength (m), significant height (m). */
export function pmPeak(windMps: number): { omegaP: number; periodS: number; wavelengthM: number; hsM: number } {
  const omegaP = (PM_PEAK * GRAVITY) / windMps;
  return {
    omegaP,
    periodS: (2 * Math.PI) / omegaP,
    wavelengthM: (2 * Math.PI * GRAVITY) / (omegaP * omegaP),
    hsM: 4 * Math.sqrt(PM_ALPHA / 5) * GRAVITY / (omegaP * omegaP),
  };
}

/** S(ω) (m²·s): Pierson–Moskowitz. */
export function pmOmega(omega: number, omegaP: number): number {
  if (omega <= 0) return 0;
  const r = omegaP / omega;
  // Far below the peak the exponential is 0 and ω⁻⁵ overflows: 0, not 0·∞.
  if (r > 8) return 0;
  return ((PM_ALPHA * GRAVITY * GRAVITY) / omega ** 5) * Math.exp(-1.25 * r * r * r * r);
}

/** The spreading's normalisation: 1 / ∫ cos^2s(θ/2) dθ over −π…π. */
const SPREAD_NORM = (() => {
  const n = 4096;
  let sum = 0;
  for (let i = 0; i < n; i++) {
    const th = -Math.PI + ((i + 0.5) * 2 * Math.PI) / n;
    sum += Math.cos(th / 2) ** (2 * SPREAD_S);
  }
  return 1 / ((sum * 2 * Math.PI) / n);
})();

/**
 * The directional wavenumber spectrum S(kx, kz) (m⁴): variance per unit area of wavenumber, for
 * waves travelling along k, the wind travelling along (wx, wz).
 */
export function windSpectrum(kx: number, kz: number, omegaP: number, wx: number, wz: number): number {
  const k = Math.hypot(kx, kz);
  if (k === 0) return 0;
  const omega = Math.sqrt(GRAVITY * k);
  // S(k) = S(ω)·dω/dk for deep water, ω = √(g·k); per unit area of (kx, kz): S(k)·D(θ)/k.
  const sk = pmOmega(omega, omegaP) * (GRAVITY / (2 * omega));
  const cosTheta = (kx * wx + kz * wz) / k;
  // cos²(θ/2) = (1 + cos θ)/2.
  const d = SPREAD_NORM * Math.max((1 + cosTheta) / 2, 0) ** SPREAD_S;
  return (sk * d) / k;
}

/** The direction the wind blows toward, unit (x, z), for the compass direction it blows from. */
export function windToward(windFromDeg: number): [number, number] {
  const a = (windFromDeg * Math.PI) / 180;
  // From 0° the wind comes from −z, so it blows toward +z; from 90° it comes from +x.
  return [-Math.sin(a), Math.cos(a)];
}

/** The cascades' tile sizes (m), largest first. */
export function cascadeTiles(windMps: number): number[] {
  if (!(windMps > 0)) return [];
  const top = TOP_TILE_PEAKS * pmPeak(windMps).wavelengthM;
  const tiles = [top];
  while (tiles.length < MAX_CASCADES && tiles[tiles.length - 1]! / (CASCADE_CELLS / CELLS_PER_SHORTEST) > SHORTEST_M) {
    tiles.push(tiles[tiles.length - 1]! / TILE_RATIO);
  }
  if (tiles.length > 1) tiles[tiles.length - 1] = tiles[tiles.length - 2]! / FINEST_RATIO;
  return tiles;
}

/** One tile of the sea and its fields on the CPU. */
export class Cascade {
  readonly tileM: number;
  readonly n: number;
  readonly cellM: number;
  /** Its shortest wavelength (m). */
  readonly shortestM: number;
  /** Whether any of its waves are drawn as geometry (else it only shades). */
  readonly geometry: boolean;
  /** Active modes: grid index, kx, kz, ω, the two travelling components (A e^{−iωt} + B e^{iωt}). */
  readonly modes: number;
  private readonly index: Uint32Array;
  private readonly kx: Float64Array;
  private readonly kz: Float64Array;
  private readonly kinv: Float64Array;
  private readonly omega: Float64Array;
  private readonly geo: Uint8Array;
  private readonly ar: Float64Array;
  private readonly ai: Float64Array;
  private readonly br: Float64Array;
  private readonly bi: Float64Array;
  /** Variance of the drawn height (m²), Σ a²/2 over the geometry modes. */
  readonly heightVariance: number;
  /** H̃ of each active mode at the time being made. */
  private readonly hr: Float64Array;
  private readonly hi: Float64Array;
  /** Transform scratch (three complex fields). */
  private readonly re: Float64Array[];
  private readonly im: Float64Array[];
  /**
   * The fields at the last update, row-major (j·n + i, cell (i, j) at world (i, j)·cellM mod L):
   * disp RGBA = (Dx, h, Dz, 0) m; slope RGBA = (∂h/∂x, ∂h/∂z, compression −∇·D, 0): the sum of
   * the cascades' compressions is 1 where the chopped surface folds (its Jacobian ≈ 1 − that),
   * and the sea draws whitecaps where it nears it (shaders/sea.frag).
   */
  readonly disp: Float32Array;
  readonly slope: Float32Array;
  /** The bounds of the last update: max |h| and max |D| (m). */
  maxHeight = 0;
  maxShift = 0;

  constructor(tileM: number, kLo: number, kHi: number, kGeo: number, omegaP: number, wx: number, wz: number, seed: number, n = CASCADE_CELLS) {
    this.tileM = tileM;
    this.n = n;
    this.cellM = tileM / n;
    this.shortestM = (2 * Math.PI) / kHi;
    const dk = (2 * Math.PI) / tileM;
    const rnd = mulberry32(seed);
    // Amplitude and phase of every wave vector on the grid, Nyquist lines left out (they have
    // no partner of their own). Exact amplitudes with random phases: every seed has the
    // spectrum's variance, not a Rayleigh draw about it.
    const amp = new Float64Array(n * n);
    const phase = new Float64Array(n * n);
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const k = j * n + i;
        phase[k] = rnd() * 2 * Math.PI;
        const mi = i < n / 2 ? i : i - n;
        const mj = j < n / 2 ? j : j - n;
        if (mi === -n / 2 || mj === -n / 2) continue;
        const kx = mi * dk, kz = mj * dk;
        const kk = Math.hypot(kx, kz);
        if (kk <= kLo || kk > kHi) continue;
        amp[k] = Math.sqrt(2 * windSpectrum(kx, kz, omegaP, wx, wz) * dk * dk);
      }
    }
    const list: number[] = [];
    for (let k = 0; k < n * n; k++) {
      const i = k % n, j = (k / n) | 0;
      const neg = ((n - j) % n) * n + ((n - i) % n);
      if (amp[k]! > 0 || amp[neg]! > 0) list.push(k);
    }
    const m = list.length;
    this.modes = m;
    this.index = new Uint32Array(list);
    this.kx = new Float64Array(m);
    this.kz = new Float64Array(m);
    this.kinv = new Float64Array(m);
    this.omega = new Float64Array(m);
    this.geo = new Uint8Array(m);
    this.ar = new Float64Array(m);
    this.ai = new Float64Array(m);
    this.br = new Float64Array(m);
    this.bi = new Float64Array(m);
    let variance = 0;
    let anyGeo = false;
    for (let q = 0; q < m; q++) {
      const k = list[q]!;
      const i = k % n, j = (k / n) | 0;
      const neg = ((n - j) % n) * n + ((n - i) % n);
      const mi = i < n / 2 ? i : i - n;
      const mj = j < n / 2 ? j : j - n;
      const kx = mi * dk, kz = mj * dk;
      const kk = Math.hypot(kx, kz);
      this.kx[q] = kx;
      this.kz[q] = kz;
      this.kinv[q] = 1 / kk;
      this.omega[q] = Math.sqrt(GRAVITY * kk);
      // h = Σ a_k cos(k·x − ωt + φ_k) over every grid k: at index k the e^{+ik·x} part is
      // ½a_k e^{i(φ_k − ωt)} from the wave along k and ½a_{−k} e^{−i(φ_{−k} − ωt)} from the one along −k.
      const a = amp[k]! / 2, b = amp[neg]! / 2;
      this.ar[q] = a * Math.cos(phase[k]!);
      this.ai[q] = a * Math.sin(phase[k]!);
      this.br[q] = b * Math.cos(phase[neg]!);
      this.bi[q] = -b * Math.sin(phase[neg]!);
      if (kk < kGeo) {
        this.geo[q] = 1;
        anyGeo = true;
        variance += (amp[k]! * amp[k]!) / 2;
      }
    }
    this.geometry = anyGeo;
    this.heightVariance = variance;
    this.hr = new Float64Array(m);
    this.hi = new Float64Array(m);
    this.re = [0, 1, 2].map(() => new Float64Array(n * n));
    this.im = [0, 1, 2].map(() => new Float64Array(n * n));
    this.disp = new Float32Array(n * n * 4);
    this.slope = new Float32Array(n * n * 4);
  }

  /** The time the drawn fields (disp, and ∂h/∂x) hold, and the time the shading ones do. */
  private dispTime = Number.NaN;
  private shadeTime = Number.NaN;

  /** H̃(k, t) of every active mode into (hr, hi), the same for both halves of an update. */
  private spectrumAt(t: number, hr: Float64Array, hi: Float64Array): void {
    for (let q = 0; q < this.modes; q++) {
      const w = this.omega[q]! * t;
      const c = Math.cos(w), s = Math.sin(w);
      const Ar = this.ar[q]!, Ai = this.ai[q]!, Br = this.br[q]!, Bi = this.bi[q]!;
      // H = A·e^{−iωt} + B·e^{iωt}
      hr[q] = (Ar + Br) * c + (Ai - Bi) * s;
      hi[q] = (Ai + Bi) * c + (Br - Ar) * s;
    }
  }

  /**
   * The drawn fields at time t (s): h, Dx, Dz (and ∂h/∂x, which shares their transforms), what
   * heightAt and the boat read; two transforms, nothing for a cascade that only shades.
   */
  updateDrawn(t: number, fft: Fft2): void {
    if (!this.geometry || t === this.dispTime) return;
    this.dispTime = t;
    const n = this.n;
    const [are, bre] = this.re as [Float64Array, Float64Array];
    const [aim, bim] = this.im as [Float64Array, Float64Array];
    are.fill(0); aim.fill(0); bre.fill(0); bim.fill(0);
    const hr = this.hr, hi = this.hi;
    this.spectrumAt(t, hr, hi);
    for (let q = 0; q < this.modes; q++) {
      const k = this.index[q]!;
      const r = hr[q]!, m = hi[q]!;
      const kx = this.kx[q]!;
      // (h + i·Dx) and (Dz + i·∂h/∂x), with D̃ = i·λ·(k/|k|)·H̃ and ∂̃ = i·k·H̃; the drawn parts
      // only for wavelengths the grid carries.
      const g = this.geo[q]!;
      const qx = g * CHOP * kx * this.kinv[q]!, qz = g * CHOP * this.kz[q]! * this.kinv[q]!;
      are[k] = g * r - qx * r;
      aim[k] = g * m - qx * m;
      bre[k] = -kx * r - qz * m;
      bim[k] = qz * r - kx * m;
    }
    fft.transform(are, aim, 1);
    fft.transform(bre, bim, 1);
    const disp = this.disp, slope = this.slope;
    let maxH = 0, maxD = 0;
    for (let p = 0; p < n * n; p++) {
      const h = are[p]!, dx = aim[p]!, dz = bre[p]!;
      disp[p * 4] = dx;
      disp[p * 4 + 1] = h;
      disp[p * 4 + 2] = dz;
      slope[p * 4] = bim[p]!;
      maxH = Math.max(maxH, Math.abs(h));
      maxD = Math.max(maxD, Math.abs(dx), Math.abs(dz));
    }
    this.maxHeight = maxH;
    this.maxShift = maxD;
  }

  /**
   * What only the fragments need at time t: ∂h/∂z and the compression of a drawn cascade (after
   * `updateDrawn`), both slopes of one that only shades.
   */
  updateShading(t: number, fft: Fft2): void {
    if (t === this.shadeTime) return;
    this.shadeTime = t;
    this.updateDrawn(t, fft);
    const n = this.n;
    const cre = this.re[2]!, cim = this.im[2]!;
    cre.fill(0); cim.fill(0);
    const hr = this.hr, hi = this.hi;
    this.spectrumAt(t, hr, hi);
    const geometry = this.geometry;
    for (let q = 0; q < this.modes; q++) {
      const k = this.index[q]!;
      const r = hr[q]!, m = hi[q]!;
      const kx = this.kx[q]!, kz = this.kz[q]!;
      if (geometry) {
        // ∂h/∂z + i·(the chop's compression), −∇·D = λ·|k|·H̃ (every wavelength of the cascade:
        // whitecaps are the short steep waves' too).
        const ck = CHOP / this.kinv[q]!;
        cre[k] = -kz * m - ck * m;
        cim[k] = kz * r + ck * r;
      } else {
        // ∂h/∂x + i·∂h/∂z.
        cre[k] = -kx * m - kz * r;
        cim[k] = kx * r - kz * m;
      }
    }
    fft.transform(cre, cim, 1);
    const slope = this.slope;
    if (geometry) {
      for (let p = 0; p < n * n; p++) {
        slope[p * 4 + 1] = cre[p]!;
        slope[p * 4 + 2] = cim[p]!;
      }
    } else {
      for (let p = 0; p < n * n; p++) {
        slope[p * 4] = cre[p]!;
        slope[p * 4 + 1] = cim[p]!;
      }
    }
  }

  /** Bilinear sample of disp channel c at world (x, z), as the GPU's REPEAT + LINEAR sampler does. */
  sample(x: number, z: number, c: number): number {
    const n = this.n;
    const fx = x / this.cellM, fz = z / this.cellM;
    const x0 = Math.floor(fx), z0 = Math.floor(fz);
    const tx = fx - x0, tz = fz - z0;
    const i0 = ((x0 % n) + n) % n, j0 = ((z0 % n) + n) % n;
    const i1 = (i0 + 1) % n, j1 = (j0 + 1) % n;
    const d = this.disp;
    const a = d[(j0 * n + i0) * 4 + c]!, b = d[(j0 * n + i1) * 4 + c]!;
    const e = d[(j1 * n + i0) * 4 + c]!, f = d[(j1 * n + i1) * 4 + c]!;
    return (a + (b - a) * tx) * (1 - tz) + (e + (f - e) * tx) * tz;
  }
}

/** The wind sea: its cascades, brought to a time on demand. */
export class WindSea {
  readonly spec: WindSeaSpec;
  readonly cascades: Cascade[];
  /** The geometry cascades, for heightAt. */
  private readonly drawn: Cascade[];
  private readonly fft = new Fft2(CASCADE_CELLS);
  /** The time the drawn fields hold (s), and the shading ones; NaN before the first update. */
  timeS = Number.NaN;
  private shadeTimeS = Number.NaN;
  /** Bumped on every update, so the textures know when to upload. */
  version = 0;

  constructor(spec: WindSeaSpec) {
    this.spec = spec;
    const tiles = cascadeTiles(spec.windMps);
    const [wx, wz] = windToward(spec.windFromDeg);
    const omegaP = spec.windMps > 0 ? pmPeak(spec.windMps).omegaP : 1;
    const kGeo = (2 * Math.PI) / spec.geoWavelengthM;
    const perShortest = CASCADE_CELLS / CELLS_PER_SHORTEST;
    this.cascades = tiles.map((tile, c) => {
      // Cascade c holds wavelengths from tile/16 up to the larger tile's /16 (the largest: all).
      const kHi = (2 * Math.PI * perShortest) / tile;
      const kLo = c === 0 ? 0 : (2 * Math.PI * perShortest) / tiles[c - 1]!;
      return new Cascade(tile, kLo, kHi, kGeo, omegaP, wx, wz, (spec.seed ^ Math.imul(0x9e3779b9, c + 1)) >>> 0);
    });
    this.drawn = this.cascades.filter((c) => c.geometry);
  }

  get active(): boolean {
    return this.cascades.length > 0;
  }

  /** The variance of the drawn height (m²): (Hs/4)² of the sea as drawn. */
  get heightVariance(): number {
    return this.drawn.reduce((s, c) => s + c.heightVariance, 0);
  }

  /**
   * Brings the fields to time t (s): the drawn ones (what heightAt reads: each fixed step, for
   * the boat), and with `shading` the rest too (what only the fragments need: once a frame).
   * Does nothing for what holds t already.
   */
  update(t: number, shading = false): void {
    if (shading) {
      if (t === this.shadeTimeS) return;
      for (const c of this.cascades) c.updateShading(t, this.fft);
      this.shadeTimeS = t;
    } else {
      if (t === this.timeS) return;
      for (const c of this.drawn) c.updateDrawn(t, this.fft);
    }
    this.timeS = t;
    this.version++;
  }

  /** Bounds of the drawn surface at the last update: max |h| and max horizontal shift (m). */
  get maxHeight(): number {
    return this.drawn.reduce((s, c) => s + c.maxHeight, 0);
  }

  get maxShift(): number {
    return this.drawn.reduce((s, c) => s + c.maxShift, 0);
  }

  /**
   * The drawn surface's height (m) at world (x, z) at the last update: the rest point p0 with
   * p0 + D(p0) = (x, z) by fixed-point iteration (it converges wherever the surface does not
   * fold), then h(p0).
   */
  heightAt(x: number, z: number): number {
    const drawn = this.drawn;
    if (drawn.length === 0) return 0;
    let px = x, pz = z;
    for (let it = 0; it < INVERT_ITERATIONS; it++) {
      let dx = 0, dz = 0;
      for (const c of drawn) {
        dx += c.sample(px, pz, 0);
        dz += c.sample(px, pz, 2);
      }
      px = x - dx;
      pz = z - dz;
    }
    let h = 0;
    for (const c of drawn) h += c.sample(px, pz, 1);
    return h;
  }
}
