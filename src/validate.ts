/**
 * Argument checks for the public API, in one place. A bad value is refused with an error that
 * names the call, the field and what it must be; the callers check a whole call before they
 * apply any of it, so a refused call changes nothing.
 */

/** A closed range of finite numbers, with the unit shown in messages. */
export interface Range {
  readonly min: number;
  readonly max: number;
  readonly unit?: string;
}

function describeRange(r: Range): string {
  const u = r.unit ? ` ${r.unit}` : '';
  return `${r.min} … ${r.max}${u}`;
}

/**
 * `value` as a finite number within `range`.
 * @throws {TypeError} when it is not a finite number; {RangeError} when it is outside the range.
 */
export function numberIn(call: string, field: string, value: unknown, range: Range): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new TypeError(`${call}: ${field} must be a finite number from ${describeRange(range)} (got ${describeValue(value)}).`);
  }
  if (value < range.min || value > range.max) {
    throw new RangeError(`${call}: ${field} must be from ${describeRange(range)} (got ${String(value)}).`);
  }
  return value;
}

/**
 * `value` as a plain object whose keys are all among `fields`.
 * @throws {TypeError} naming the argument (null, not an object) or the unknown field.
 */
export function objectArg<T extends object>(call: string, arg: string, value: unknown, fields: readonly string[]): Partial<T> {
  if (value === null || typeof value !== 'object' || Array.isArray(value)) {
    throw new TypeError(`${call}: ${arg} must be an object with some of ${fields.join(', ')} (got ${describeValue(value)}).`);
  }
  for (const key of Object.keys(value)) {
    if (!fields.includes(key)) {
      throw new TypeError(`${call}: '${key}' is not a field of ${arg}; the fields are ${fields.join(', ')}.`);
    }
  }
  return value as Partial<T>;
}

/** A world coordinate (m): a finite number. @throws {TypeError} naming the call and argument. */
export function coordinateArg(call: string, arg: string, value: unknown): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new TypeError(`${call}: ${arg} must be a finite number of metres (got ${describeValue(value)}).`);
  }
  return value;
}

/** A short, safe description of any value for an error message. */
export function describeValue(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  if (typeof value === 'string') return JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}…` : value);
  if (typeof value === 'object') return `a ${(value as object).constructor?.name ?? 'object'}`;
  return String(value);
}

/**
 * A step(frames) count: a whole number from 0 to `max`.
 * @throws {TypeError} for anything else than a whole number; {RangeError} outside 0 … max.
 */
export function stepCount(frames: unknown, max: number): number {
  if (typeof frames !== 'number' || !Number.isInteger(frames)) {
    throw new TypeError(`step(frames): frames must be a whole number from 0 to ${max} (got ${describeValue(frames)}).`);
  }
  if (frames < 0 || frames > max) {
    throw new RangeError(`step(frames): frames must be from 0 to ${max} (one minute) per call (got ${frames}); call it again for longer runs.`);
  }
  return frames;
}

/**
 * The canvas createWakefield was given.
 * @throws {TypeError} naming the argument when it is not a canvas on a page.
 */
export function canvasArg(canvas: unknown): HTMLCanvasElement {
  const c = canvas as Partial<HTMLCanvasElement> | null;
  if (!c || typeof c.getContext !== 'function' || !c.ownerDocument) {
    throw new TypeError(`createWakefield(canvas): canvas must be an HTMLCanvasElement on a page (got ${describeValue(canvas)}).`);
  }
  return canvas as HTMLCanvasElement;
}
