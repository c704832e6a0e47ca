import { mulberry32 } from '../math/scalar.ts';

/**
 * The scene's one light and the sky's palette (linear RGB). The sun direction is the single
 * global light of the report: the sky bakes it, the boat and the sea are lit by it.
 */
export interface Scene {
  /** Unit vector toward the sun, world space. */
  readonly sunDir: Float32Array;
  readonly sunColor: Float32Array;
  readonly zenith: Float32Array;
  readonly horizon: Float32Array;
  readonly cloudCover: number;
  /** Offsets the noise lattice so each seed has its own clouds and foam. */
  readonly seedOffset: Float32Array;
}

/** The water's own colour (linear): what deep water sends back of the light that enters it. */
export const WATER_COLOR = [0.0037, 0.0172, 0.0307] as const;
/** Distance over which the haze toward the horizon reaches 1 − 1/e (m). */
export const HAZE_M = 3500;

export function createScene(seed: number): Scene {
  // Sun 24° up, toward -z and a little to +x: in front of and to the right of a boat leaving
  // with heading 0, so the default chase view shows both the sun's glitter path and the wake.
  const elev = (24 * Math.PI) / 180;
  const azim = (-28 * Math.PI) / 180;
  const sunDir = new Float32Array([Math.sin(-azim) * Math.cos(elev), Math.sin(elev), -Math.cos(azim) * Math.cos(elev)]);
  const rnd = mulberry32(seed);
  return {
    sunDir,
    sunColor: new Float32Array([1.0, 0.9, 0.76]),
    zenith: new Float32Array([0.045, 0.16, 0.55]),
    horizon: new Float32Array([0.56, 0.69, 0.84]),
    cloudCover: 0.35,
    seedOffset: new Float32Array([Math.floor(rnd() * 1000), Math.floor(rnd() * 1000)]),
  };
}
