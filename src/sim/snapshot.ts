import { describeValue, numberIn, type Range } from '../validate.ts';
import type { WaterSnapshot } from '../types.ts';


/**
 * What writeWater accepts in a cell. A wake stays within a metre or two and a few m/s; these
 * bounds are generous for any water a sim made, and keep a written copy from overflowing the
 * float state (3e38 in one cell became thousands of NaN cells within a second).
 */
export const SNAPSHOT_RANGES: Record<'height' | 'velocity' | 'spray' | 'origin', Range> = {
  height: { min: -20, max: 20, unit: 'm' },
  velocity: { min: -100, max: 100, unit: 'm/s' },
  spray: { min: 0, max: 1 },
  origin: { min: -1e6, max: 1e6, unit: 'm' },
};

/**
 * Checks that `water` is a copy that fits a sim of `size`² cells of `cellSizeM`, every value
 * within SNAPSHOT_RANGES; nothing is changed.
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
  for (const name of ['height', 'velocity', 'spray'] as const) {
    const a = w[name];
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

/** A deep copy (the arrays too), into `into`'s arrays when it has the same size. */
export function cloneSnapshot(s: WaterSnapshot, into?: WaterSnapshot | null): WaterSnapshot {
  if (into && into.size === s.size) {
    into.cellSizeM = s.cellSizeM;
    into.originX = s.originX;
    into.originZ = s.originZ;
    into.height.set(s.height);
    into.velocity.set(s.velocity);
    into.spray.set(s.spray);
    return into;
  }
  return { ...s, height: s.height.slice(), velocity: s.velocity.slice(), spray: s.spray.slice() };
}
