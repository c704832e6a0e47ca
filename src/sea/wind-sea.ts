import { Cascade, CASCADE_CELLS, CELLS_PER_SHORTEST, cascadeTiles } from './cascade.ts';
import { Fft2 } from '../math/fft.ts';
import { pmPeak, windToward } from './spectrum.ts';

/**
 * The open sea around the wake: a seeded, directional, fully developed wind sea (the spectrum,
 * src/sea/spectrum.ts) as a few FFT cascades of different tile sizes (src/sea/cascade.ts),
 * synthesised on the CPU in double precision and sampled by the sea's shaders from textures
 * made of these same numbers (src/render/wind-sea-textures.ts). The facts and the derivation
 * are in docs/physics.md ("The wind sea"); why the CPU does the transform is in
 * docs/architecture.md. No GL, no DOM.
 *
 *     const sea = new WindSea({ windMps: 5, windFromDeg: 225, seed: 1, geoWavelengthM: 8 });
 *     sea.update(t);          // the drawn fields at t (s): what heightAt and the boat read
 *     sea.update(t, true);    // and the shading ones, once a frame
 *     sea.heightAt(x, z);     // the drawn surface's height (m) at a world point
 *
 * Heights and displacements hold only wavelengths the sea grid's vertices resolve
 * (≥ `geoWavelengthM`), the slopes every wavelength the cascades hold, so fine waves shade the
 * sea without being drawn as geometry the grid cannot carry.
 */

// What the rest of the code imports from here, each defined once in its own file.
export { GRAVITY_MPS2 as GRAVITY } from '../math/physics.ts';
export { cascadeTiles, FINEST_RATIO } from './cascade.ts';
export { pmPeak, windToward } from './spectrum.ts';
export { WHITECAP_RAMP, whitecapThreshold } from './whitecaps.ts';

/** Fixed-point iterations that find the rest point p0 drawn at a given (x, z). */
const INVERT_ITERATIONS = 6;

export interface WindSeaSpec {
  /** Wind speed at 19.5 m (m/s); 0 is a glassy sea. */
  windMps: number;
  /** The compass direction the wind blows from (deg): 0 from −z, 90 from +x. */
  windFromDeg: number;
  seed: number;
  /** Shortest wavelength (m) drawn as geometry (the rest only shades): `geoWavelengthM` in src/render/sea.ts, 4 of the sea grid's finest spacings. */
  geoWavelengthM: number;
}

/** The wind sea: its cascades, brought to a time on demand. */
export class WindSea {
  readonly spec: WindSeaSpec;
  readonly cascades: Cascade[];
  /** The geometry cascades, for heightAt. */
  private readonly drawn: Cascade[];
  private readonly fft = new Fft2(CASCADE_CELLS);
  /** The time the drawn fields hold (s), and the shading ones; NaN before the first update. */
  timeS = Number.NaN;
  private shadeTimeS = Number.NaN;
  /** Bumped on every update, so the textures know when to upload. */
  version = 0;

  constructor(spec: WindSeaSpec) {
    this.spec = spec;
    const tiles = cascadeTiles(spec.windMps);
    const [wx, wz] = windToward(spec.windFromDeg);
    const omegaP = spec.windMps > 0 ? pmPeak(spec.windMps).omegaP : 1;
    const kGeo = (2 * Math.PI) / spec.geoWavelengthM;
    const perShortest = CASCADE_CELLS / CELLS_PER_SHORTEST;
    this.cascades = tiles.map((tile, c) => {
      // Cascade c holds wavelengths from tile/16 up to the larger tile's /16 (the largest: all).
      const kHi = (2 * Math.PI * perShortest) / tile;
      const kLo = c === 0 ? 0 : (2 * Math.PI * perShortest) / tiles[c - 1]!;
      return new Cascade(tile, kLo, kHi, kGeo, omegaP, wx, wz, (spec.seed ^ Math.imul(0x9e3779b9, c + 1)) >>> 0);
    });
    this.drawn = this.cascades.filter((c) => c.geometry);
  }

  get active(): boolean {
    return this.cascades.length > 0;
  }

  /** The variance of the drawn height (m²): (Hs/4)² of the sea as drawn. */
  get heightVariance(): number {
    return this.drawn.reduce((s, c) => s + c.heightVariance, 0);
  }

  /**
   * Brings the fields to time t (s): the drawn ones (what heightAt reads: each fixed step, for
   * the boat), and with `shading` the rest too (what only the fragments need: once a frame).
   * Does nothing for what holds t already.
   */
  update(t: number, shading = false): void {
    if (shading) {
      if (t === this.shadeTimeS) return;
      for (const c of this.cascades) c.updateShading(t, this.fft);
      this.shadeTimeS = t;
    } else {
      if (t === this.timeS) return;
      for (const c of this.drawn) c.updateDrawn(t, this.fft);
    }
    this.timeS = t;
    this.version++;
  }

  /** Bounds of the drawn surface at the last update: max |h| and max horizontal shift (m). */
  get maxHeight(): number {
    return this.drawn.reduce((s, c) => s + c.maxHeight, 0);
  }

  get maxShift(): number {
    return this.drawn.reduce((s, c) => s + c.maxShift, 0);
  }

  /**
   * The drawn surface's height (m) at world (x, z) at the last update: the rest point p0 with
   * p0 + D(p0) = (x, z) by fixed-point iteration (it converges wherever the surface does not
   * fold), then h(p0).
   */
  heightAt(x: number, z: number): number {
    const drawn = this.drawn;
    if (drawn.length === 0) return 0;
    let px = x, pz = z;
    for (let it = 0; it < INVERT_ITERATIONS; it++) {
      let dx = 0, dz = 0;
      for (const c of drawn) {
        dx += c.sample(px, pz, 0);
        dz += c.sample(px, pz, 2);
      }
      px = x - dx;
      pz = z - dz;
    }
    let h = 0;
    for (const c of drawn) h += c.sample(px, pz, 1);
    return h;
  }
}
