/** A square of simulated water as the sea draws it: a texture and where it lies in the world. */
export interface SquareSurface {
  /** RGBA16F, LINEAR: R height (m) · G ∂h/∂x · B ∂h/∂z · A the white water, or minus the slick. */
  readonly texture: WebGLTexture | null;
  /** World x, z (m) of texel (0,0)'s centre. */
  readonly originX: number;
  readonly originZ: number;
  readonly cellSizeM: number;
  /** Cells per side. */
  readonly size: number;
  /** Cells over which the sim calms the water at its border (the sponge band). */
  readonly edgeCells: number;
}

/**
 * A square's surface over its texture and domain, read live (the domain moves as it scrolls);
 * its grid is fixed.
 */
export function squareSurface(
  texture: { readonly handle: WebGLTexture | null },
  domain: { readonly originX: number; readonly originZ: number },
  grid: { readonly cellSizeM: number; readonly size: number; readonly spongeCells: number },
): SquareSurface {
  return {
    get texture() {
      return texture.handle;
    },
    get originX() {
      return domain.originX;
    },
    get originZ() {
      return domain.originZ;
    },
    cellSizeM: grid.cellSizeM,
    size: grid.size,
    edgeCells: grid.spongeCells,
  };
}

/**
 * What the renderer may see of the water: the surface texture the sim writes once a frame and
 * where it lies in the world. Read-only; the renderer never calls into the sim.
 */
export interface WaterSurface extends SquareSurface {
  /** The far field beyond it (the dispersive mode), drawn where this one fades out; else null. */
  readonly far: FarSurface | null;
}

/**
 * The far field as the sea draws it (src/sim/far-field.ts), over a coarser square that
 * follows the boat.
 */
export type FarSurface = SquareSurface;

/**
 * The wake smoothed as the sea's vertices draw it under a wind sea (made by the renderer,
 * src/render/drawn-wake.ts, from the surface texture): what `WaterSim.heightsDrawn` samples
 * so that `seaHeightAt` is what is drawn.
 */
export interface DrawnWakeView {
  /** R16F, LINEAR: the wake's height (m) box-filtered over 2^level cells, and over twice that. */
  readonly fine: WebGLTexture | null;
  readonly coarse: WebGLTexture | null;
  /** How far (0…1) from fine to coarse: mix(fine, coarse, blend) is the wake at mip level `lod`. */
  readonly blend: number;
}
