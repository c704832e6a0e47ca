import type { WindSea } from '../sea/wind-sea.ts';
import type { SeaGridConfig } from './sea-grid.ts';

// Where the wind sea's cascades shade (src/render/sea.ts, shaders/sea.vert and sea.frag): the
// long ones per vertex, the rest per fragment, the finest one or two from one texture of their
// sum (src/render/wind-sea-textures.ts). No GL here, so the unit tests read it.

/**
 * A cascade whose shortest wave spans at least this many of the grid's finest spacings shades
 * per vertex (its slopes interpolated between vertices, at the mip level of their spacing, as
 * its geometry is), not per fragment: between vertices a piecewise-linear slope of such a wave
 * misses at most 1 − cos(π/6) ≈ 13 % of it at the finest spacing. At 'low' (2 m) that is waves
 * of 12 m and up: the largest cascade at wind 5, the largest two at wind 8 and above. The
 * finest cascade always shades per fragment.
 */
export const VERTEX_SLOPE_SPACINGS = 6;

/** How many of the wind sea's cascades (largest first) shade per vertex on this grid. */
export function vertexSlopeCascades(windSea: WindSea, cfg: SeaGridConfig): number {
  const spacing = cfg.leafSizeM / cfg.patch;
  const cascades = windSea.cascades;
  let v = 0;
  while (v < cascades.length - 1 && cascades[v]!.shortestM >= VERTEX_SLOPE_SPACINGS * spacing) v++;
  return v;
}
