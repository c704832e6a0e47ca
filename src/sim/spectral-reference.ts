import { SNAPSHOT_RANGES } from './snapshot.ts';
import { CpuFields, cellAt } from './reference.ts';
import { forcingBox, hullDepthAt, type HullPose, type HullShape } from './hull.ts';
import { validateSimParams, type SimParams } from './params.ts';
import { fftSize, shortWaveDecay, shortWaveK } from './spectral-grid.ts';
import { Fft2 } from '../math/fft.ts';

/**
 * The dispersive step (src/sim/spectral.ts and its four shaders) on the CPU, in double
 * precision: the reference the GPU is held to by the parity tests, the scheme in plain code
 * (docs/physics.md, "The dispersive step"), and what the physics tests run in Node at the page's
 * grid sizes. Arrays are row-major, i along +x, j along +z.
 *
 * ```ts
 * const ref = new SpectralReference(defaultSimParams(512));
 * domain.update(boat.x, boat.z); domain.toLocal(now, …); domain.toLocal(prev, …);
 * ref.step(domain.shiftX, domain.shiftZ, hull, now, prev);
 * ```
 *
 * Each mode's turn over a step depends only on its wavenumber, so it is tabled once (c, s/ω,
 * ω·s with the step's decay); a step is then two transforms and three passes over the cells.
 */
export class SpectralReference extends CpuFields {
  readonly p: SimParams;
  readonly m: number;
  /** Σ height over the cells (m), which the step keeps: set it after changing `height`. */
  volume = 0;
  private readonly re: Float64Array;
  private readonly im: Float64Array;
  private readonly fft: Fft2;
  /** Per mode k = a + b·m: d·cos ωΔt, d·sin(ωΔt)/ω, d·ω·sin ωΔt (d the step's decay). */
  private readonly turnC: Float64Array;
  private readonly turnSo: Float64Array;
  private readonly turnOs: Float64Array;
  /** The absorbing band's keep factor 1 − rate·band²·Δt at each distance from the edge. */
  private readonly keepAt: Float64Array;
  private readonly box: [number, number, number, number] = [0, 0, 0, 0];

  /**
   * `whiteWater: false` leaves the spray field out (it stays 0): it never feeds back into the
   * waves, and the physics tests, which read only heights and velocities, run 15 % faster.
   */
  constructor(p: SimParams, readonly whiteWater = true) {
    validateSimParams(p);
    super(p.size * p.size);
    this.p = p;
    this.m = fftSize(p.size);
    const mm = this.m * this.m;
    this.re = new Float64Array(mm);
    this.im = new Float64Array(mm);
    this.fft = new Fft2(this.m);
    this.turnC = new Float64Array(mm);
    this.turnSo = new Float64Array(mm);
    this.turnOs = new Float64Array(mm);
    this.tableTurns();
    this.keepAt = new Float64Array(p.size);
    for (let edge = 0; edge < p.size; edge++) {
      const band = Math.min(Math.max(1 - edge / Math.max(p.spongeCells, 1), 0), 1);
      this.keepAt[edge] = 1 - p.spongeRatePerS * band * band * p.dtS;
    }
  }

  /** One step. Poses are relative to the new domain's texel (0,0) centre; shift as in Domain. */
  step(shiftX: number, shiftZ: number, hull: HullShape, now: HullPose, prev: HullPose): void {
    const inBox = forcingBox(this.p.size, this.p.cellSizeM, hull, now, prev, this.box);
    this.forward(shiftX, shiftZ, hull, now, prev, inBox);
    this.rotate();
    this.fft.transform(this.re, this.im, 1);
    this.back(shiftX, shiftZ, hull, now, prev, inBox);
  }

  /** Real space in (scroll, band, the forcing from `from` to `now`) and the forward transform. */
  private forward(shiftX: number, shiftZ: number, hull: HullShape, now: HullPose, from: HullPose, inBox: boolean): void {
    const { size: n, cellSizeM: dx } = this.p;
    const m = this.m;
    const H = this.height, V = this.velocity, re = this.re, im = this.im, keepAt = this.keepAt;
    const maxH = SNAPSHOT_RANGES.height.max, maxV = SNAPSHOT_RANGES.velocity.max;
    re.fill(0);
    im.fill(0);
    for (let j = 0; j < n; j++) {
      const sj = j + shiftZ;
      if (sj < 0 || sj >= n) continue;
      const ej = Math.min(j, n - 1 - j);
      for (let i = 0; i < n; i++) {
        const si = i + shiftX;
        if (si < 0 || si >= n) continue;
        const keep = keepAt[Math.min(i, n - 1 - i, ej)]!;
        re[j * m + i] = clampTo(H[sj * n + si]!, maxH) * keep;
        im[j * m + i] = clampTo(V[sj * n + si]!, maxV) * keep;
      }
    }
    if (inBox) {
      const [x0, z0, w, h] = this.box;
      const q = 0.25 * dx;
      const footprint = (pose: HullPose, x: number, z: number): number =>
        0.25 * (hullDepthAt(hull, pose, x - q, z - q) + hullDepthAt(hull, pose, x + q, z - q) + hullDepthAt(hull, pose, x - q, z + q) + hullDepthAt(hull, pose, x + q, z + q));
      for (let j = z0; j < z0 + h; j++) {
        for (let i = x0; i < x0 + w; i++) re[j * m + i] += footprint(now, i * dx, j * dx) - footprint(from, i * dx, j * dx);
      }
    }
    this.fft.transform(re, im, -1);
  }

  /**
   * shaders/spectral-rotate.frag, mode by mode (without its packing): h and v are split out of
   * the packed transform X = H + iV through X and its mirror, turned at ω(k), and packed back.
   * A mode and its mirror share the turn, so each pair is done at once, in place.
   */
  private rotate(): void {
    const m = this.m;
    const re = this.re, im = this.im, C = this.turnC, So = this.turnSo, Os = this.turnOs;
    for (let b = 0; b < m; b++) {
      const mb = ((m - b) % m) * m;
      for (let a = 0; a < m; a++) {
        const k = a + b * m;
        const mk = ((m - a) % m) + mb;
        if (mk < k) continue;
        const xr = re[k]!, xi = im[k]!, yr = re[mk]!, yi = im[mk]!;
        // H = (X + conj Xm)/2, V = (X − conj Xm)/(2i).
        const hr = 0.5 * (xr + yr), hi = 0.5 * (xi - yi);
        const vr = 0.5 * (xi + yi), vi = -0.5 * (xr - yr);
        const c = C[k]!, so = So[k]!, os = Os[k]!;
        const h2r = c * hr + so * vr, h2i = c * hi + so * vi;
        const v2r = c * vr - os * hr, v2i = c * vi - os * hi;
        // The mirror's H and V are the conjugates of these.
        re[k] = h2r - v2i;
        im[k] = h2i + v2r;
        re[mk] = h2r + v2i;
        im[mk] = v2r - h2i;
      }
    }
    // The volume, kept exactly (shaders/spectral-rotate.frag).
    re[0] = this.volume;
    im[0] = 0;
  }

  /** Real space out: the new height and velocity, and the spray (the old state's cell at (i, j) + shift). */
  private back(shiftX: number, shiftZ: number, hull: HullShape, now: HullPose, prev: HullPose, inBox: boolean): void {
    const { size: n, cellSizeM: dx, dtS: dt } = this.p;
    const m = this.m;
    const H = this.height, S = this.spray, re = this.re, im = this.im;
    const nh = this.nh, nv = this.nv, ns = this.ns;
    const maxH = SNAPSHOT_RANGES.height.max, maxV = SNAPSHOT_RANGES.velocity.max;
    const { sprayDiffusion: diffusion, sprayGrowthPerS, sprayThresholdMps, foamGrowthPerS, foamSlope, foamDecayPerS } = this.p;
    const norm = 1 / (m * m);
    const keepSpray = 1 - foamDecayPerS * dt;
    const [x0, z0, w, h] = this.box;
    const slopeScale = 1 / (2 * dx);
    if (!this.whiteWater) {
      for (let j = 0; j < n; j++) {
        for (let i = 0; i < n; i++) {
          nh[j * n + i] = clampTo(re[j * m + i]! * norm, maxH);
          nv[j * n + i] = clampTo(im[j * m + i]! * norm, maxV);
        }
      }
      this.swap();
      return;
    }
    for (let j = 0; j < n; j++) {
      const sj = j + shiftZ;
      for (let i = 0; i < n; i++) {
        const si = i + shiftX;
        const hh = re[j * m + i]! * norm;
        const v = im[j * m + i]! * norm;
        const s0 = cellAt(S, n, si, sj);
        const mean = 0.25 * (cellAt(S, n, si + 1, sj) + cellAt(S, n, si - 1, sj) + cellAt(S, n, si, sj + 1) + cellAt(S, n, si, sj - 1));
        let s = s0 + diffusion * (mean - s0);
        s += dt * sprayGrowthPerS * Math.max(Math.abs(v) - sprayThresholdMps, 0);
        const gx = cellAt(H, n, si + 1, sj) - cellAt(H, n, si - 1, sj), gz = cellAt(H, n, si, sj + 1) - cellAt(H, n, si, sj - 1);
        const slope = Math.sqrt(gx * gx + gz * gz) * slopeScale;
        // Foam on crests only: where the slope is steep and the water stands above the mean.
        s += dt * foamGrowthPerS * Math.max(slope - foamSlope, 0) * Math.min(Math.max(cellAt(H, n, si, sj) * 100, 0), 1);
        if (inBox && i >= x0 && j >= z0 && i < x0 + w && j < z0 + h) s += dt * this.hullWhiteWater(i * dx, j * dx, hull, now, prev);
        s *= keepSpray;
        const k = j * n + i;
        nh[k] = clampTo(hh, maxH);
        nv[k] = clampTo(v, maxV);
        ns[k] = s !== s ? 0 : Math.min(Math.max(s, 0), 1);
      }
    }
    this.swap();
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

  /** Each mode's turn over one step, ω² = g·k, with the step's damping and short-wave decay. */
  private tableTurns(): void {
    const m = this.m;
    const { cellSizeM: dx, gravityMps2: g, dampingPerS: gamma, shortWaveDampingPerS: extra, dtS: dt } = this.p;
    const k4 = shortWaveK(this.p);
    const wn = (idx: number): number => (2 * Math.PI * (idx < m / 2 ? idx : idx - m)) / (m * dx);
    for (let b = 0; b < m; b++) {
      for (let a = 0; a < m; a++) {
        const k = a + b * m;
        const kk = Math.hypot(wn(a), wn(b));
        const omega = Math.sqrt(g * kk);
        const d = Math.exp(-(0.5 * gamma + shortWaveDecay(kk, k4, extra)) * dt);
        const c = Math.cos(omega * dt), s = Math.sin(omega * dt);
        this.turnC[k] = d * c;
        this.turnSo[k] = d * (omega > 1e-6 ? s / omega : dt);
        this.turnOs[k] = d * omega * s;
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
