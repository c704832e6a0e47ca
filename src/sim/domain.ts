import type { HullPose } from './hull.ts';
import { TrackBehind } from './track.ts';

/**
 * Where the fine simulation's square lies: its centre this share of its width back along the
 * boat's track. The water ahead of a boat stays flat at every speed while its wake fills the
 * wedge behind, so placed, at 'low' (128 m) the square holds the wake clear of its absorbing
 * band to 77 m astern and 35 m ahead; centred on the boat it would end 56 m astern.
 */
export const FINE_BEHIND = 1 / 6;

/**
 * A simulated square that follows the boat, its centre `behind` of its width back along the
 * boat's track (src/sim/track.ts; 0: on the boat). It moves by scrolling in whole cells, so
 * the water never resamples and the wake stays put in world space. Texel (i, j)'s centre is at
 * world (originCellX + i, originCellZ + j) × cellSize.
 */
export class Domain {
  readonly size: number;
  readonly cellSizeM: number;
  originCellX = 0;
  originCellZ = 0;
  /** Whole cells moved by the last update() (the step reads old texel ij + shift). */
  shiftX = 0;
  shiftZ = 0;
  private readonly behindM: number;
  private readonly track = new TrackBehind();
  /** The centre the last reset() or update() placed the domain on (reused). */
  private readonly at: [number, number] = [0, 0];

  constructor(size: number, cellSizeM: number, behind = 0) {
    this.size = size;
    this.cellSizeM = cellSizeM;
    this.behindM = behind * size * cellSizeM;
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

  /** Where the centre goes for a boat at (x, z) heading `headingRad`. */
  private centre(x: number, z: number, headingRad: number): [number, number] {
    if (this.behindM > 0) return this.track.behind(x, z, headingRad, this.behindM, this.at);
    this.at[0] = x;
    this.at[1] = z;
    return this.at;
  }

  /** Places the domain for a boat at (x, z) heading `headingRad`, forgetting its track, without carrying the water (start-up). */
  reset(x: number, z: number, headingRad = 0): void {
    this.track.reset();
    const [cx, cz] = this.centre(x, z, headingRad);
    this.originCellX = this.target(cx);
    this.originCellZ = this.target(cz);
    this.shiftX = this.shiftZ = 0;
  }

  /** Follows a boat now at (x, z) heading `headingRad`; returns whether the domain moved. */
  update(x: number, z: number, headingRad = 0): boolean {
    if (this.behindM > 0) this.track.add(x, z, headingRad);
    const [x0, z0] = this.centre(x, z, headingRad);
    const cx = this.target(x0);
    const cz = this.target(z0);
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
