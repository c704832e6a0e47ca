import { SNAPSHOT_RANGES } from './snapshot.ts';
import { displacementKernel } from './domain.ts';
import { forcingBox, hullDepthAt, type HullPose, type HullShape } from './hull.ts';
import { validateSimParams, type SimParams } from './params.ts';
import { SPRING_OPERATOR, type WaveOperator } from './wave-operator.ts';

/**
 * A CPU twin's state: height (m), vertical velocity (m/s) and spray (0..1) per cell, row-major,
 * i along +x, j along +z; a step writes the next state into `nh`, `nv`, `ns`, then swaps.
 */
export class CpuFields {
  height: Float32Array;
  velocity: Float32Array;
  spray: Float32Array;
  protected nh: Float32Array;
  protected nv: Float32Array;
  protected ns: Float32Array;

  constructor(cells: number) {
    this.height = new Float32Array(cells);
    this.velocity = new Float32Array(cells);
    this.spray = new Float32Array(cells);
    this.nh = new Float32Array(cells);
    this.nv = new Float32Array(cells);
    this.ns = new Float32Array(cells);
  }

  protected swap(): void {
    [this.height, this.nh] = [this.nh, this.height];
    [this.velocity, this.nv] = [this.nv, this.velocity];
    [this.spray, this.ns] = [this.ns, this.spray];
  }
}

/**
 * The same step as shaders/sim-step.frag, on the CPU, term for term, with the wave operator
 * taken from the same place as the GPU's (its `cpuVelocity` twin of its GLSL chunk).
 * It is the reference the GPU is tested against, and the place to read the scheme in plain code.
 * Arrays are row-major, i along +x, j along +z, each N×N.
 */
export class ReferenceSim extends CpuFields {
  readonly p: SimParams;
  private readonly kernel: Float32Array;

  private readonly operator: WaveOperator;
  private readonly box: [number, number, number, number] = [0, 0, 0, 0];
  /** By distance from the edge: the velocity's keep factor 1 − (damping + band)·Δt, the height's 1 − band·Δt. */
  private readonly keepV: Float64Array;
  private readonly keepH: Float64Array;

  /**
   * `whiteWater: false` leaves the spray field out (it stays 0): it never feeds back into the
   * waves, and the physics tests read only heights and velocities.
   */
  constructor(p: SimParams, operator: WaveOperator = SPRING_OPERATOR, readonly whiteWater = true) {
    validateSimParams(p);
    operator.validate(p);
    super(p.size * p.size);
    this.p = p;
    this.operator = operator;
    this.kernel = displacementKernel(p.displacementSigmaCells);
    this.keepV = new Float64Array(p.size);
    this.keepH = new Float64Array(p.size);
    for (let edge = 0; edge < p.size; edge++) {
      const band = Math.min(Math.max(1 - edge / p.spongeCells, 0), 1);
      const sponge = p.spongeRatePerS * band * band;
      this.keepV[edge] = 1 - (p.dampingPerS + sponge) * p.dtS;
      this.keepH[edge] = 1 - sponge * p.dtS;
    }
  }

  /** One step. Poses are relative to the new domain's texel (0,0) centre; shift as in Domain. */
  step(shiftX: number, shiftZ: number, hull: HullShape, now: HullPose, prev: HullPose): void {
    const p = this.p;
    const { size: n, dtS: dt, cellSizeM: dx } = p;
    const forceRadius = hull.halfLengthM + 3 * dx;
    const H = this.height;
    const V = this.velocity;
    const S = this.spray;
    const nh = this.nh, nv = this.nv, ns = this.ns;
    const keepV = this.keepV, keepH = this.keepH;
    const operator = this.operator;
    const maxH = SNAPSHOT_RANGES.height.max, maxV = SNAPSHOT_RANGES.velocity.max;
    const { sprayDiffusion, sprayGrowthPerS, sprayThresholdMps, sprayDecayPerS } = p;
    const white = this.whiteWater;
    const height = (i: number, j: number): number => cellAt(H, n, i, j);
    // Only the cells near the hull are forced (the displacement is zero beyond its reach).
    const inBox = forcingBox(n, dx, hull, now, prev, this.box);
    const [x0, z0, w, bh] = this.box;
    for (let j = 0; j < n; j++) {
      const sj = j + shiftZ;
      const ej = Math.min(j, n - 1 - j);
      for (let i = 0; i < n; i++) {
        const si = i + shiftX;
        const cv = cellAt(V, n, si, sj);
        const edge = Math.min(i, n - 1 - i, ej);
        let v = operator.cpuVelocity(height, si, sj, cv, p);
        v *= keepV[edge]!;
        let h = cellAt(H, n, si, sj) + dt * v;
        h *= keepH[edge]!;
        if (inBox && i >= x0 && j >= z0 && i < x0 + w && j < z0 + bh) h += this.displacement(i * dx, j * dx, dx, forceRadius, hull, now, prev);
        const k = j * n + i;
        // The GPU step's guard: nothing non-finite, nothing beyond the snapshot ranges.
        nh[k] = Number.isFinite(h) ? Math.min(Math.max(h, -maxH), maxH) : 0;
        nv[k] = Number.isFinite(v) ? Math.min(Math.max(v, -maxV), maxV) : 0;
        if (!white) continue;
        const cs = cellAt(S, n, si, sj);
        const sprayMean = 0.25 * (cellAt(S, n, si + 1, sj) + cellAt(S, n, si - 1, sj) + cellAt(S, n, si, sj + 1) + cellAt(S, n, si, sj - 1));
        let s = cs + sprayDiffusion * (sprayMean - cs);
        s += dt * sprayGrowthPerS * Math.max(Math.abs(v) - sprayThresholdMps, 0);
        s *= 1 - sprayDecayPerS * dt;
        ns[k] = Number.isNaN(s) ? 0 : Math.min(Math.max(s, 0), 1);
      }
    }
    this.swap();
  }

  private displacement(x: number, z: number, dx: number, radius: number, hull: HullShape, now: HullPose, prev: HullPose): number {
    if (Math.min(Math.hypot(x - now.x, z - now.z), Math.hypot(x - prev.x, z - prev.z)) > radius) return 0;
    const dc = hullDepthAt(hull, now, x, z) - hullDepthAt(hull, prev, x, z);
    let spread = 0;
    for (let k = 0; k < 25; k++) {
      const qx = x + ((k % 5) - 2) * dx;
      const qz = z + (Math.floor(k / 5) - 2) * dx;
      spread += this.kernel[k] * (hullDepthAt(hull, now, qx, qz) - hullDepthAt(hull, prev, qx, qz));
    }
    return spread - dc;
  }
}

/** The n × n array's cell (i, j), or 0 outside it (what scrolls in is calm water). */
export function cellAt(a: Float32Array, n: number, i: number, j: number): number {
  return i < 0 || j < 0 || i >= n || j >= n ? 0 : a[j * n + i]!;
}
