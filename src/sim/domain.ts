import type { HullPose } from './hull.ts';

/**
 * The simulated square follows the boat: it stays centred on the boat by scrolling in whole
 * cells (so the water never resamples and the wake stays put in world space). Texel (i, j)'s
 * centre is at world (originCellX + i, originCellZ + j) × cellSize.
 */
export class Domain {
  readonly size: number;
  readonly cellSizeM: number;
  originCellX = 0;
  originCellZ = 0;
  /** Whole cells moved by the last update() (the step reads old texel ij + shift). */
  shiftX = 0;
  shiftZ = 0;

  constructor(size: number, cellSizeM: number) {
    this.size = size;
    this.cellSizeM = cellSizeM;
  }

  /** World x, z of texel (0,0)'s centre. */
  get originX(): number {
    return this.originCellX * this.cellSizeM;
  }
  get originZ(): number {
    return this.originCellZ * this.cellSizeM;
  }

  /** The origin cell (one axis) that centres the domain on coordinate v. */
  private target(v: number): number {
    return Math.round(v / this.cellSizeM) - this.size / 2;
  }

  /** Places the domain on (x, z) without carrying the water (start-up). */
  reset(x: number, z: number): void {
    this.originCellX = this.target(x);
    this.originCellZ = this.target(z);
    this.shiftX = this.shiftZ = 0;
  }

  /** Re-centres on the boat; returns whether it moved. */
  update(x: number, z: number): boolean {
    const cx = this.target(x);
    const cz = this.target(z);
    this.shiftX = cx - this.originCellX;
    this.shiftZ = cz - this.originCellZ;
    this.originCellX = cx;
    this.originCellZ = cz;
    return this.shiftX !== 0 || this.shiftZ !== 0;
  }

  /** A world pose relative to texel (0,0)'s centre, in doubles, so far from the world origin float32 keeps its precision. */
  toLocal(out: HullPose, x: number, z: number, headingRad: number): HullPose {
    out.x = x - this.originX;
    out.z = z - this.originZ;
    out.headingRad = headingRad;
    return out;
  }
}

/** 5×5 Gaussian weights (σ in cells), normalised to sum to 1, row-major (k = (dj+2)·5 + di+2). */
export function displacementKernel(sigmaCells: number): Float32Array {
  const w = new Float64Array(25);
  let sum = 0;
  for (let k = 0; k < 25; k++) {
    const di = (k % 5) - 2;
    const dj = Math.floor(k / 5) - 2;
    w[k] = Math.exp(-(di * di + dj * dj) / (2 * sigmaCells * sigmaCells));
    sum += w[k];
  }
  const out = new Float32Array(25);
  for (let k = 0; k < 25; k++) out[k] = w[k] / sum;
  return out;
}
