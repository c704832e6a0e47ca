/** Whitecaps: where the sea's fragments show foam (shaders/sea.frag), from the cascades' summed compression. */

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
