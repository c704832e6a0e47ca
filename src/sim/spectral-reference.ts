import { SNAPSHOT_RANGES } from './snapshot.ts';
import { forcingBox, hullDepthAt, type HullPose, type HullShape } from './hull.ts';
import { validateSimParams, type SimParams } from './params.ts';
import { fftSize, shortWaveK } from './spectral-grid.ts';

/**
 * The dispersive step (src/sim/spectral.ts and its four shaders) on the CPU, in double
 * precision and a plain FFT: the reference the GPU is tested against, and the scheme in plain
 * code (docs/physics.md, "The dispersive step"). Arrays are row-major, i along +x, j along +z.
 */
export class SpectralReference {
  readonly p: SimParams;
  readonly m: number;
  height: Float32Array;
  velocity: Float32Array;
  spray: Float32Array;
  /** Σ height over the cells (m), which the step keeps: set it after changing `height`. */
  volume = 0;
  private readonly re: Float64Array;
  private readonly im: Float64Array;

  constructor(p: SimParams) {
    validateSimParams(p);
    this.p = p;
    this.m = fftSize(p.size);
    const n = p.size * p.size;
    this.height = new Float32Array(n);
    this.velocity = new Float32Array(n);
    this.spray = new Float32Array(n);
    this.re = new Float64Array(this.m * this.m);
    this.im = new Float64Array(this.m * this.m);
  }

  /** One step. Poses are relative to the new domain's texel (0,0) centre; shift as in Domain. */
  step(shiftX: number, shiftZ: number, hull: HullShape, now: HullPose, prev: HullPose): void {
    this.forward(shiftX, shiftZ, hull, now, prev);
    this.back(shiftX, shiftZ, hull, now, prev);
  }

  /** Real space in (scroll, band, the forcing from `from` to `now`) and the forward transform. */
  private forward(shiftX: number, shiftZ: number, hull: HullShape, now: HullPose, from: HullPose): void {
    const { size: n, cellSizeM: dx } = this.p;
    const dt = this.p.dtS;
    const m = this.m;
    const H = this.height, V = this.velocity;
    const at = (a: Float32Array, i: number, j: number): number => (i < 0 || j < 0 || i >= n || j >= n ? 0 : a[j * n + i]!);
    const maxH = SNAPSHOT_RANGES.height.max, maxV = SNAPSHOT_RANGES.velocity.max;
    this.re.fill(0);
    this.im.fill(0);
    const q = 0.25 * dx;
    const footprint = (pose: HullPose, x: number, z: number): number =>
      0.25 * (hullDepthAt(hull, pose, x - q, z - q) + hullDepthAt(hull, pose, x + q, z - q) + hullDepthAt(hull, pose, x - q, z + q) + hullDepthAt(hull, pose, x + q, z + q));
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const h0 = clampTo(at(H, i + shiftX, j + shiftZ), maxH);
        const v0 = clampTo(at(V, i + shiftX, j + shiftZ), maxV);
        const edge = Math.min(i, j, n - 1 - i, n - 1 - j);
        const band = Math.min(Math.max(1 - edge / Math.max(this.p.spongeCells, 1), 0), 1);
        const keep = 1 - this.p.spongeRatePerS * band * band * dt;
        const x = i * dx, z = j * dx;
        this.re[j * m + i] = h0 * keep + footprint(now, x, z) - footprint(from, x, z);
        this.im[j * m + i] = v0 * keep;
      }
    }
    fft2(this.re, this.im, m, -1);
  }

  /** Every mode's turn, the inverse transform and real space out (the old state's cell at (i, j) + shift). */
  private back(shiftX: number, shiftZ: number, hull: HullShape, now: HullPose, prev: HullPose): void {
    const { size: n, cellSizeM: dx } = this.p;
    const dt = this.p.dtS;
    const m = this.m;
    const H = this.height, S = this.spray;
    const at = (a: Float32Array, i: number, j: number): number => (i < 0 || j < 0 || i >= n || j >= n ? 0 : a[j * n + i]!);
    const maxH = SNAPSHOT_RANGES.height.max, maxV = SNAPSHOT_RANGES.velocity.max;
    const diffusion = this.p.sprayDiffusion;
    this.rotate(dt);
    fft2(this.re, this.im, m, 1);
    const box: [number, number, number, number] = [0, 0, 0, 0];
    const inBox = forcingBox(n, dx, hull, now, prev, box);
    const nh = new Float32Array(n * n), nv = new Float32Array(n * n), ns = new Float32Array(n * n);
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const si = i + shiftX, sj = j + shiftZ;
        const h = this.re[j * m + i]! / (m * m);
        const v = this.im[j * m + i]! / (m * m);
        const s0 = at(S, si, sj);
        const mean = 0.25 * (at(S, si + 1, sj) + at(S, si - 1, sj) + at(S, si, sj + 1) + at(S, si, sj - 1));
        let s = s0 + diffusion * (mean - s0);
        s += dt * this.p.sprayGrowthPerS * Math.max(Math.abs(v) - this.p.sprayThresholdMps, 0);
        const slope = Math.hypot(at(H, si + 1, sj) - at(H, si - 1, sj), at(H, si, sj + 1) - at(H, si, sj - 1)) / (2 * dx);
        s += dt * this.p.foamGrowthPerS * Math.max(slope - this.p.foamSlope, 0) * Math.min(Math.max(at(H, si, sj) * 100, 0), 1);
        if (inBox && i >= box[0] && j >= box[1] && i < box[0] + box[2] && j < box[1] + box[3]) s += dt * this.hullWhiteWater(i * dx, j * dx, hull, now, prev);
        s *= 1 - this.p.foamDecayPerS * dt;
        const k = j * n + i;
        nh[k] = clampTo(h, maxH);
        nv[k] = clampTo(v, maxV);
        ns[k] = Number.isNaN(s) ? 0 : Math.min(Math.max(s, 0), 1);
      }
    }
    this.height = nh;
    this.velocity = nv;
    this.spray = ns;
  }

  /** The hull's white water at (x, z): the stern's trail and the bow's spray (spectral-post.frag). */
  private hullWhiteWater(x: number, z: number, hull: HullShape, now: HullPose, prev: HullPose): number {
    const dt = this.p.dtS;
    const speed = Math.hypot(now.x - prev.x, now.z - prev.z) / dt;
    const sn = Math.sin(now.headingRad), cs = Math.cos(now.headingRad);
    const rx = x - now.x, rz = z - now.z;
    const fwd = -rx * sn - rz * cs;
    const stb = rx * cs - rz * sn;
    const aft = (fwd + hull.halfLengthM) / Math.max(0.35 * hull.halfLengthM, 1e-3);
    const across = stb / Math.max(0.8 * hull.halfBeamM, 1e-3);
    const trail = this.p.trailGrowthPerS * smoothstep(2, 7, speed) * Math.exp(-aft * aft - across * across);
    const rise = Math.max(hullDepthAt(hull, now, x, z) - hullDepthAt(hull, prev, x, z), 0) / dt;
    return trail + this.p.bowSprayGrowth * smoothstep(5, 9, speed) * rise;
  }

  /** shaders/spectral-rotate.frag, mode by mode (without its packing), over dt. */
  private rotate(dt: number): void {
    const m = this.m;
    const { cellSizeM: dx, gravityMps2: g, dampingPerS: gamma, shortWaveDampingPerS: extra } = this.p;
    const k4 = shortWaveK(this.p);
    const re = this.re, im = this.im;
    const outRe = new Float64Array(m * m), outIm = new Float64Array(m * m);
    const wn = (idx: number): number => (2 * Math.PI * (idx < m / 2 ? idx : idx - m)) / (m * dx);
    for (let b = 0; b < m; b++) {
      for (let a = 0; a < m; a++) {
        const k = a + b * m;
        const mk = ((m - a) % m) + ((m - b) % m) * m;
        // H = (X + conj Xm)/2, V = (X − conj Xm)/(2i).
        const hr = 0.5 * (re[k] + re[mk]), hi = 0.5 * (im[k] - im[mk]);
        const vr = 0.5 * (im[k] + im[mk]), vi = -0.5 * (re[k] - re[mk]);
        const kk = Math.hypot(wn(a), wn(b));
        const omega = Math.sqrt(g * kk);
        const c = Math.cos(omega * dt), s = Math.sin(omega * dt);
        const sOverOmega = omega > 1e-6 ? s / omega : dt;
        const over = Math.min(Math.max((kk - k4) / k4, 0), 1);
        const decay = Math.exp(-(0.5 * gamma + extra * over * over) * dt);
        const h2r = decay * (c * hr + sOverOmega * vr), h2i = decay * (c * hi + sOverOmega * vi);
        const v2r = decay * (-omega * s * hr + c * vr), v2i = decay * (-omega * s * hi + c * vi);
        if (kk === 0) {
          // The volume, kept exactly (shaders/spectral-rotate.frag).
          outRe[k] = this.volume;
          outIm[k] = 0;
          continue;
        }
        outRe[k] = h2r - v2i;
        outIm[k] = h2i + v2r;
      }
    }
    re.set(outRe);
    im.set(outIm);
  }
}

/** In-place 2-D complex FFT of an m × m grid (m a power of two), unnormalised; sign −1 forward. */
export function fft2(re: Float64Array, im: Float64Array, m: number, sign: number): void {
  const rowRe = new Float64Array(m), rowIm = new Float64Array(m);
  for (let pass = 0; pass < 2; pass++) {
    for (let r = 0; r < m; r++) {
      for (let c = 0; c < m; c++) {
        const k = pass === 0 ? r * m + c : c * m + r;
        rowRe[c] = re[k];
        rowIm[c] = im[k];
      }
      fft1(rowRe, rowIm, sign);
      for (let c = 0; c < m; c++) {
        const k = pass === 0 ? r * m + c : c * m + r;
        re[k] = rowRe[c];
        im[k] = rowIm[c];
      }
    }
  }
}

/** In-place iterative radix-2 FFT (bit reversal, then butterflies), unnormalised. */
export function fft1(re: Float64Array, im: Float64Array, sign: number): void {
  const n = re.length;
  for (let i = 1, j = 0; i < n; i++) {
    let bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) {
      [re[i], re[j]] = [re[j], re[i]];
      [im[i], im[j]] = [im[j], im[i]];
    }
  }
  for (let len = 2; len <= n; len *= 2) {
    const ang = (sign * 2 * Math.PI) / len;
    for (let i = 0; i < n; i += len) {
      for (let k = 0; k < len / 2; k++) {
        const wr = Math.cos(ang * k), wi = Math.sin(ang * k);
        const a = i + k, b = a + len / 2;
        const tr = re[b] * wr - im[b] * wi, ti = re[b] * wi + im[b] * wr;
        re[b] = re[a] - tr;
        im[b] = im[a] - ti;
        re[a] += tr;
        im[a] += ti;
      }
    }
  }
}

function clampTo(x: number, r: number): number {
  return Number.isFinite(x) ? Math.min(Math.max(x, -r), r) : 0;
}

function smoothstep(a: number, b: number, x: number): number {
  const t = Math.min(Math.max((x - a) / (b - a), 0), 1);
  return t * t * (3 - 2 * t);
}
