/**
 * Scalar helpers: clamping, angle wrapping and a small deterministic random generator.
 * Angles are in radians.
 */

const TWO_PI = Math.PI * 2;

/** x limited to [lo, hi]. */
export function clamp(x: number, lo: number, hi: number): number {
  return x < lo ? lo : x > hi ? hi : x;
}

/** The angle equivalent to a, in (-π, π] (so -π maps to π). */
export function wrapAngle(a: number): number {
  if (a > -Math.PI && a <= Math.PI) return a;
  let r = a - TWO_PI * Math.ceil((a - Math.PI) / TWO_PI);
  // Guard against rounding at the ends of the interval.
  if (r <= -Math.PI) r += TWO_PI;
  else if (r > Math.PI) r -= TWO_PI;
  return r;
}

/** A deterministic pseudo-random generator (mulberry32) returning floats in [0, 1). */
export function mulberry32(seed: number): () => number {
  let s = seed | 0;
  return () => {
    s = (s + 0x6d2b79f5) | 0;
    let t = Math.imul(s ^ (s >>> 15), s | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
