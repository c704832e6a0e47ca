import { describeValue, numberIn, type Range } from '../validate.ts';
import type { WaterSnapshot } from '../types.ts';


/**
 * What writeWater accepts in a cell. A wake stays within a metre or two and a few m/s; these
 * bounds are generous for any water a sim made, and keep a written copy from overflowing the
 * float state (3e38 in one cell became thousands of NaN cells within a second).
 */
export const SNAPSHOT_RANGES: Record<'height' | 'velocity' | 'spray' | 'slick' | 'origin', Range> = {
  height: { min: -20, max: 20, unit: 'm' },
  velocity: { min: -100, max: 100, unit: 'm/s' },
  spray: { min: 0, max: 1 },
  slick: { min: 0, max: 1 },
  // The boat's own range, plus the most a domain's corner lies behind it (2048 cells of 0.5 m, halved).
  origin: { min: -1e6 - 512, max: 1e6 + 512, unit: 'm' },
};

/**
 * Checks that `water` is a copy that fits a sim of `size`² cells of `cellSizeM`, every value
 * within SNAPSHOT_RANGES (its slick, when it has one, too); nothing is changed.
 * @throws {TypeError} for a wrong shape or a non-finite value; {RangeError} for a value outside.
 */
export function checkSnapshot(call: string, water: unknown, size: number, cellSizeM: number): asserts water is WaterSnapshot {
  if (water === null || typeof water !== 'object') throw new TypeError(`${call}: expected a copy from readWater() (got ${describeValue(water)}).`);
  const w = water as Partial<WaterSnapshot>;
  if (w.size !== size || w.cellSizeM !== cellSizeM) {
    throw new TypeError(`${call}: the copy is ${String(w.size)}² cells of ${String(w.cellSizeM)} m; this water is ${size}² cells of ${cellSizeM} m.`);
  }
  numberIn(call, 'originX', w.originX, SNAPSHOT_RANGES.origin);
  numberIn(call, 'originZ', w.originZ, SNAPSHOT_RANGES.origin);
  for (const name of ['height', 'velocity', 'spray', 'slick'] as const) {
    const a = w[name];
    // The slick may be left out (a copy without it is water with no slick).
    if (name === 'slick' && a === undefined) continue;
    if (!(a instanceof Float32Array) || a.length !== size * size) throw new TypeError(`${call}: ${name} must be a Float32Array of ${size * size} values.`);
    const { min, max, unit } = SNAPSHOT_RANGES[name];
    for (let k = 0; k < a.length; k++) {
      const v = a[k];
      // One comparison per cell in the common case; the messages only when something is off.
      if (v >= min && v <= max) continue;
      if (!Number.isFinite(v)) throw new TypeError(`${call}: ${name}[${k}] is ${v}, not a finite number.`);
      throw new RangeError(`${call}: ${name}[${k}] is ${v}; it must be from ${min} … ${max}${unit ? ` ${unit}` : ''}.`);
    }
  }
}

/**
 * The water as the GPU holds it: RGBA texels (height, velocity, spray, slick), row-major, and where
 * texel (0,0)'s centre is. The context-loss copy is kept so: it comes from the GPU and goes
 * back to it without being taken apart and put together again.
 */
export interface RawWater {
  texels: Float32Array;
  originX: number;
  originZ: number;
}

/** A snapshot's arrays as texels, into `into` when it has room. */
export function packSnapshot(s: WaterSnapshot, into?: RawWater | null): RawWater {
  const n = s.size * s.size;
  const texels = into && into.texels.length === n * 4 ? into.texels : new Float32Array(n * 4);
  const slick = s.slick;
  for (let k = 0; k < n; k++) {
    texels[k * 4] = s.height[k];
    texels[k * 4 + 1] = s.velocity[k];
    texels[k * 4 + 2] = s.spray[k];
    texels[k * 4 + 3] = slick ? slick[k] : 0;
  }
  return { texels, originX: s.originX, originZ: s.originZ };
}

/** Texels as a snapshot of `size`² cells of `cellSizeM`, with new arrays. */
export function unpackRaw(r: RawWater, size: number, cellSizeM: number): WaterSnapshot {
  const n = size * size;
  const height = new Float32Array(n);
  const velocity = new Float32Array(n);
  const spray = new Float32Array(n);
  const slick = new Float32Array(n);
  const t = r.texels;
  for (let k = 0; k < n; k++) {
    height[k] = t[k * 4];
    velocity[k] = t[k * 4 + 1];
    spray[k] = t[k * 4 + 2];
    slick[k] = t[k * 4 + 3];
  }
  return { size, cellSizeM, originX: r.originX, originZ: r.originZ, height, velocity, spray, slick };
}
