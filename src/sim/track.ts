// The boat's recent track (src/sim/water-sim.ts, src/sim/far-field.ts), free of GL so Node tests
// can check it.

/** Points the track behind the boat keeps, at least TRACK_SPACING_M apart. */
const TRACK_POINTS = 512;
const TRACK_SPACING_M = 0.5;
/** A move longer than this between two records is a teleport (setBoat), not motion: the track starts again. */
const TRACK_JUMP_M = 5;

/**
 * The boat's recent track, for placing a simulated square along it: the fine domain and the far
 * one each lie a share of their width back along the path the boat took, so that in a turn the
 * square lies over the curved wake it left, not behind the new heading (where it would drop
 * that wake). On a straight run this is the point straight astern; before the track is that
 * long it goes on straight back from the track's start, along the heading the boat had there.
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
    if (this.count > 0) {
      const gap = Math.hypot(x - this.xs[this.newest]!, z - this.zs[this.newest]!);
      if (gap < TRACK_SPACING_M) return;
      if (gap > TRACK_JUMP_M) this.reset();
    }
    this.newest = (this.newest + 1) % TRACK_POINTS;
    this.xs[this.newest] = x;
    this.zs[this.newest] = z;
    this.hs[this.newest] = headingRad;
    this.count = Math.min(this.count + 1, TRACK_POINTS);
  }

  /**
   * The point `lengthM` back along the track from the boat at (x, z) heading `headingRad`,
   * into `out` (reused each step: nothing is allocated).
   */
  behind(x: number, z: number, headingRad: number, lengthM: number, out: [number, number] = [0, 0]): [number, number] {
    let cx = x, cz = z, heading = headingRad, left = lengthM;
    for (let n = 0; n < this.count; n++) {
      const k = (this.newest - n + TRACK_POINTS) % TRACK_POINTS;
      const px = this.xs[k]!, pz = this.zs[k]!;
      const seg = Math.hypot(px - cx, pz - cz);
      if (seg >= left) {
        const t = left / seg;
        out[0] = cx + (px - cx) * t;
        out[1] = cz + (pz - cz) * t;
        return out;
      }
      left -= seg;
      cx = px;
      cz = pz;
      heading = this.hs[k]!;
    }
    // Astern is +sin, +cos of the heading (a boat heading 0 moves toward −z).
    out[0] = cx + left * Math.sin(heading);
    out[1] = cz + left * Math.cos(heading);
    return out;
  }
}
