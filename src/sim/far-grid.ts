import type { SimParams } from './params.ts';

// The far field's grid (src/sim/far-field.ts), free of GL so Node tests can check it.

/** Fine steps per far step: the far field steps four times as long (its per-mode step is exact at any length). */
export const FAR_EVERY = 4;
/**
 * The far field spans at least this (m), its centre a sixth of it behind the boat (FAR_BEHIND):
 * at 'low', 2 m cells over 512 m, which reach 309 m astern inside its absorbing band, 139 m
 * ahead (past the fine domain's bow end at 'medium' too) and 224 m abeam.
 */
export const FAR_SPAN_M = 512;
/** Where the far domain's centre lies behind the boat, as a share of its width. */
export const FAR_BEHIND = 1 / 6;
/**
 * The far field's damping (1/s). The fine simulation's 0.12/s stands for what its grid cannot
 * hold (breaking, the short waves' losses); the waves the far field carries are 4 m and longer,
 * whose viscous decay takes days, so over its few minutes it keeps them nearly as they are.
 */
export const FAR_DAMPING_PER_S = 0.002;

/**
 * The far field's grid for a fine simulation: as many cells as the fine one (so the two share
 * the dispersive step's programs), each `ratio` fine cells across, the smallest ratio that
 * spans FAR_SPAN_M (2 m cells at 'low', 1 m at 'medium' and 'high'); null where the fine
 * domain is too small to hand it a wake. Its modes keep their amplitude up to its Nyquist
 * wavelength (no short-wave damping): what reaches it is the fine water's mean over its cells,
 * already smooth at its own scale, and the step is exact for every mode.
 */
export function farParams(fine: SimParams): { params: SimParams; ratio: number } | null {
  const span = fine.size * fine.cellSizeM;
  const ratio = Math.max(2, Math.ceil(FAR_SPAN_M / span));
  // The fine domain must hold a few far cells inside its band for the far field to take.
  if ((fine.size - 2 * (fine.spongeCells + 2)) / ratio < 8) return null;
  return {
    ratio,
    params: {
      ...fine,
      cellSizeM: fine.cellSizeM * ratio,
      dtS: fine.dtS * FAR_EVERY,
      dampingPerS: FAR_DAMPING_PER_S,
      shortWaveDampingPerS: 0,
      // The white water and slick spread as fast (m²/s) as in the fine field: its share of the
      // difference to the neighbours' mean per step scales as the step over the cell's area.
      sprayDiffusion: (fine.sprayDiffusion * FAR_EVERY) / (ratio * ratio),
    },
  };
}

/** Points the track behind the boat keeps, at least TRACK_SPACING_M apart. */
const TRACK_POINTS = 512;
const TRACK_SPACING_M = 0.5;

/**
 * The boat's recent track, for placing the far domain along it: FAR_BEHIND of its width back
 * along the path the boat took, so that in a turn the domain lies over the curved wake it
 * left, not behind the new heading (where it would drop that wake). On a straight run this is
 * the point straight astern; before the track is that long it goes on straight back from the
 * track's start, along the heading the boat had there.
 */
export class TrackBehind {
  private readonly xs = new Float64Array(TRACK_POINTS);
  private readonly zs = new Float64Array(TRACK_POINTS);
  private readonly hs = new Float64Array(TRACK_POINTS);
  /** Points held, and the newest one's index. */
  private count = 0;
  private newest = -1;

  reset(): void {
    this.count = 0;
    this.newest = -1;
  }

  /** Records the boat at (x, z) heading `headingRad`, once it is TRACK_SPACING_M from the last point. */
  add(x: number, z: number, headingRad: number): void {
    if (this.count > 0 && Math.hypot(x - this.xs[this.newest]!, z - this.zs[this.newest]!) < TRACK_SPACING_M) return;
    this.newest = (this.newest + 1) % TRACK_POINTS;
    this.xs[this.newest] = x;
    this.zs[this.newest] = z;
    this.hs[this.newest] = headingRad;
    this.count = Math.min(this.count + 1, TRACK_POINTS);
  }

  /** The point `lengthM` back along the track from the boat at (x, z) heading `headingRad`. */
  behind(x: number, z: number, headingRad: number, lengthM: number): [number, number] {
    let cx = x, cz = z, heading = headingRad, left = lengthM;
    for (let n = 0; n < this.count; n++) {
      const k = (this.newest - n + TRACK_POINTS) % TRACK_POINTS;
      const px = this.xs[k]!, pz = this.zs[k]!;
      const seg = Math.hypot(px - cx, pz - cz);
      if (seg >= left) {
        const t = left / seg;
        return [cx + (px - cx) * t, cz + (pz - cz) * t];
      }
      left -= seg;
      cx = px;
      cz = pz;
      heading = this.hs[k]!;
    }
    // Astern is +sin, +cos of the heading (a boat heading 0 moves toward −z).
    return [cx + left * Math.sin(heading), cz + left * Math.cos(heading)];
  }
}
