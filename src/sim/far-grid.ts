import { DAMPING_PER_S, type SimParams } from './params.ts';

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
 * The far field's damping (1/s): deep water's, as the fine field's (src/sim/params.ts). The
 * waves it carries are 4 m and longer, whose viscous decay takes days, so over its few minutes
 * it keeps them nearly as they are.
 */
export const FAR_DAMPING_PER_S = DAMPING_PER_S.dispersive;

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
