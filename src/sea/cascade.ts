import { GRAVITY_MPS2 as GRAVITY } from '../math/physics.ts';
import { mulberry32 } from '../math/scalar.ts';
import type { Fft2 } from '../math/fft.ts';
import { pmPeak, windSpectrum } from './spectrum.ts';

/**
 * One FFT cascade of the wind sea (Tessendorf): an n×n periodic tile of side L whose modes are
 * drawn from the spectrum (src/sea/spectrum.ts) and brought to a time in double precision on
 * the CPU. The surface point that rests at p0 is drawn at p0 + D(p0) (the horizontal chop) with
 * height h(p0); heights and displacements hold only the wavelengths the sea grid's vertices
 * resolve, the slopes every wavelength the cascade holds. No GL, no DOM.
 */

/** Horizontal chop λ: D = −λ·Σ k̂·a·sin(…). */
export const CHOP = 0.8;
/** Cells per cascade side. */
export const CASCADE_CELLS = 64;
/** A cascade holds wavelengths from L/16 (4 cells) up to the next cascade's L/16. */
export const CELLS_PER_SHORTEST = 4;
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
