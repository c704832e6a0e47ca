import type { DrawnWakeView } from './drawn-wake.ts';

/**
 * What the renderer may see of the water: the surface texture the sim writes once a frame and
 * where it lies in the world. Read-only; the renderer never calls into the sim.
 */
export interface WaterSurface {
  /** RGBA16F, LINEAR: R height (m) · G ∂h/∂x · B ∂h/∂z · A spray (0..1). */
  readonly texture: WebGLTexture | null;
  /** World x, z (m) of texel (0,0)'s centre. */
  readonly originX: number;
  readonly originZ: number;
  readonly cellSizeM: number;
  /** Cells per side. */
  readonly size: number;
  /** Cells over which the sim calms the water at its border (the sponge band). */
  readonly edgeCells: number;
  /** Under a wind sea: the wake smoothed as the sea's vertices draw it (src/sim/drawn-wake.ts). Null without. */
  readonly drawn: DrawnWakeView | null;
}
