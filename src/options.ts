import { OptionError } from './errors.ts';
import type { WakefieldOptions, WavesMode } from './types.ts';


/** What createWakefield runs with: every option set, 'auto' quality already chosen. */
export interface ResolvedOptions {
  clock: 'realtime' | 'manual';
  seed: number;
  camera: 'first' | 'chase';
  quality: 'low' | 'medium' | 'high';
  simSize: number;
  model: string;
  controls: boolean;
  hud: boolean;
  debug: 'none' | 'sim' | 'surface-xz' | 'surface-y';
  waves: WavesMode;
  wind: number;
  windFromDeg: number;
  /** Engine and water sound: 'on' plays after the user's first gesture (src/audio/). */
  sound: 'on' | 'off';
  /** What the chosen quality means, resolved once here and passed down. */
  profile: QualityProfile;
  /**
   * Quality 'auto' with no simSize given: the first real-time frames may halve the sim, down
   * to AUTO_MIN_SIM_SIZE, where they show the machine cannot run it (src/auto-size.ts).
   */
  autoSim: boolean;
}

/** The smallest sim 'auto' steps down to: 64 m of water at 0.5 m cells. */
export const AUTO_MIN_SIM_SIZE = 128;

/**
 * Everything a quality setting changes, in one table: the rest of the code reads a profile and
 * never compares quality names.
 */
export interface QualityProfile {
  readonly name: 'low' | 'medium' | 'high';
  /** Simulation cells per side unless `simSize` is given. */
  readonly simSize: number;
  /** Internal render resolution relative to the canvas's CSS pixels × devicePixelRatio. */
  readonly renderScale: number;
  /**
   * Multisampling. Off at 'low': in software rendering 4× MSAA nearly doubles the frame
   * (docs/performance.md), and 'low' is the setting for machines that cannot afford it.
   */
  readonly antialias: boolean;
  /** Pixels per side of the baked sky's faces (the sky drawn around the camera; the sea's dome is twice as wide). */
  readonly skyFaceSize: number;
  /**
   * Quads per side of a sea-grid node. 'low': 2 m between vertices at the finest level; the
   * normals still come per fragment from the 0.5 m sim, and in software rendering the triangles
   * themselves are what costs.
   */
  readonly seaPatch: number;
  /**
   * The same with a wind sea (wind > 0): the grid then carries waves at least 4 of its finest
   * spacings long as geometry (`geoWavelengthM` in src/render/sea.ts), 8 m at 'low' (2 m
   * between vertices) and 4 m above it, and `seaHeightAt` matches the drawn surface near the
   * eye. Shorter waves only shade. 'low' keeps the calm grid: in software rendering a 1 m grid's
   * vertices cost about 8 ms a frame whatever the resolution (docs/performance.md).
   */
  readonly seaPatchWind: number;
  /** Most sea triangles a frame may draw (checked over many views in the unit tests). */
  readonly seaTriangleBudget: number;
  readonly seaTriangleBudgetWind: number;
  /** Spray droplets drawn at planing speed (src/render/spray.ts): points, a few hundred at 'low'. */
  readonly sprayDroplets: number;
}

export const QUALITY_PROFILES: Readonly<Record<QualityProfile['name'], QualityProfile>> = {
  low: { name: 'low', simSize: 256, renderScale: 0.5, antialias: false, skyFaceSize: 256, seaPatch: 4, seaPatchWind: 4, seaTriangleBudget: 6000, seaTriangleBudgetWind: 6000, sprayDroplets: 400 },
  medium: { name: 'medium', simSize: 512, renderScale: 0.75, antialias: true, skyFaceSize: 512, seaPatch: 16, seaPatchWind: 16, seaTriangleBudget: 80000, seaTriangleBudgetWind: 80000, sprayDroplets: 1500 },
  high: { name: 'high', simSize: 1024, renderScale: 1, antialias: true, skyFaceSize: 512, seaPatch: 16, seaPatchWind: 16, seaTriangleBudget: 80000, seaTriangleBudgetWind: 80000, sprayDroplets: 3000 },
};
/** devicePixelRatio is capped here: beyond 2 the extra pixels cost more than they show. */
export const MAX_PIXEL_RATIO = 2;
export const SIM_SIZE_MIN = 32;
export const SIM_SIZE_MAX = 2048;
export const DEFAULT_MODEL = 'models/boat.obj';

type Kind =
  | { type: 'enum'; values: readonly string[] }
  | { type: 'int'; min: number; max: number; multipleOf?: number }
  | { type: 'number'; min: number; max: number; unit: string }
  | { type: 'bool' }
  | { type: 'url' };

type OptionName = Exclude<keyof ResolvedOptions, 'profile' | 'autoSim'>;

const SCHEMA: Record<OptionName, Kind> = {
  clock: { type: 'enum', values: ['realtime', 'manual'] },
  seed: { type: 'int', min: 0, max: 0xffffffff },
  camera: { type: 'enum', values: ['first', 'chase'] },
  quality: { type: 'enum', values: ['auto', 'low', 'medium', 'high'] },
  simSize: { type: 'int', min: SIM_SIZE_MIN, max: SIM_SIZE_MAX, multipleOf: 16 },
  model: { type: 'url' },
  controls: { type: 'bool' },
  hud: { type: 'bool' },
  debug: { type: 'enum', values: ['none', 'sim', 'surface-xz', 'surface-y'] },
  waves: { type: 'enum', values: ['dispersive', 'springs'] },
  wind: { type: 'number', min: 0, max: 25, unit: 'm/s' },
  windFromDeg: { type: 'number', min: 0, max: 360, unit: '°' },
  sound: { type: 'enum', values: ['on', 'off'] },
};

/** Option names, in the order the README lists them. */
export const OPTION_NAMES = Object.keys(SCHEMA) as OptionName[];

function allowed(kind: Kind): string {
  switch (kind.type) {
    case 'enum': return `one of ${kind.values.map((v) => `'${v}'`).join(', ')}`;
    case 'int': return `an integer from ${kind.min} to ${kind.max}${kind.multipleOf ? ` and a multiple of ${kind.multipleOf}` : ''}`;
    case 'number': return `a number from ${kind.min} to ${kind.max} (${kind.unit})`;
    case 'bool': return `true or false`;
    case 'url': return `a non-empty URL`;
  }
}

function fail(name: string, got: unknown): never {
  const shown = typeof got === 'string' ? `"${got}"` : String(got);
  throw new OptionError(name, `Option "${name}" must be ${allowed(SCHEMA[name as OptionName])} (got ${shown}).`);
}

function unknown(name: string): never {
  throw new OptionError(name, `Unknown option "${name}". Known options: ${OPTION_NAMES.join(', ')}.`);
}

/** Checks one value given as JS (createWakefield) or as text (URL, attribute) and returns it typed. */
function coerce(name: OptionName, value: unknown, fromText: boolean): unknown {
  const kind = SCHEMA[name];
  switch (kind.type) {
    case 'enum': {
      // As text (a URL, an attribute) a value ignores case and the spaces around it, as HTML's
      // enumerated attributes do (quality="Low"); in JavaScript it is the exact string.
      const v = fromText && typeof value === 'string' ? value.trim().toLowerCase() : value;
      if (typeof v === 'string' && kind.values.includes(v)) return v;
      return fail(name, value);
    }
    case 'int': {
      let n: number;
      if (typeof value === 'number') n = value;
      else if (fromText && typeof value === 'string' && /^\s*[+]?\d+\s*$/.test(value)) n = Number(value);
      else return fail(name, value);
      if (!Number.isInteger(n) || n < kind.min || n > kind.max || (kind.multipleOf && n % kind.multipleOf !== 0)) return fail(name, value);
      return n;
    }
    case 'number': {
      let n: number;
      if (typeof value === 'number') n = value;
      else if (fromText && typeof value === 'string' && /^\s*[+-]?(\d+(\.\d*)?|\.\d+)\s*$/.test(value)) n = Number(value);
      else return fail(name, value);
      if (!Number.isFinite(n) || n < kind.min || n > kind.max) return fail(name, value);
      return n;
    }
    case 'bool':
      if (typeof value === 'boolean') return value;
      // An attribute present with no value (<wake-field hud>) means true, as HTML booleans do.
      if (fromText && typeof value === 'string') {
        const v = value.trim().toLowerCase();
        if (v === 'true' || v === '' || v === '1') return true;
        if (v === 'false' || v === '0') return false;
      }
      return fail(name, value);
    case 'url':
      if (typeof value === 'string' && value.trim() !== '') return value.trim();
      return fail(name, value);
  }
}

/** Options while being resolved: quality may still be 'auto'. */
type Draft = Omit<ResolvedOptions, 'quality' | 'profile' | 'autoSim'> & { quality: ResolvedOptions['quality'] | 'auto' };

function defaults(): Draft {
  return {
    clock: 'realtime',
    seed: 1,
    camera: 'chase',
    quality: 'auto',
    simSize: 0,
    model: DEFAULT_MODEL,
    controls: true,
    hud: true,
    debug: 'none',
    waves: 'dispersive',
    wind: 5,
    windFromDeg: 225,
    // The library is silent unless asked; the page asks (src/main.ts), except under the manual clock.
    sound: 'off',
  };
}

function finish(draft: Draft, simSizeGiven: boolean, softwareRenderer: () => boolean): ResolvedOptions {
  // A software renderer takes 5–7 times as long for a 'medium' frame as for a 'low' one
  // (docs/performance.md): 'auto' starts from what the renderer's name says the machine can draw
  // (the context's antialias attribute depends on it), and the first real-time frames then
  // step the sim down where even that is too dear (autoSim).
  const quality = draft.quality === 'auto' ? (softwareRenderer() ? 'low' : 'medium') : draft.quality;
  const profile = QUALITY_PROFILES[quality];
  const out: ResolvedOptions = { ...draft, quality, profile, autoSim: draft.quality === 'auto' && !simSizeGiven };
  if (!simSizeGiven) out.simSize = profile.simSize;
  return out;
}

/**
 * Validates options given in JavaScript; `undefined` values mean "the default".
 * `softwareRenderer` is asked only when quality is 'auto' (the app passes a probe of the GPU).
 */
export function resolveOptions(options: WakefieldOptions | undefined, softwareRenderer: () => boolean = () => false): ResolvedOptions {
  const out = defaults();
  if (options === undefined || options === null) return finish(out, false, softwareRenderer);
  if (typeof options !== 'object') {
    throw new OptionError('options', `Options must be an object (got ${typeof options}).`);
  }
  let simSizeGiven = false;
  for (const [name, value] of Object.entries(options)) {
    if (!(name in SCHEMA)) unknown(name);
    if (value === undefined) continue;
    (out as unknown as Record<string, unknown>)[name] = coerce(name as OptionName, value, false);
    if (name === 'simSize') simSizeGiven = true;
  }
  return finish(out, simSizeGiven, softwareRenderer);
}

/** Turns text options (URL parameters, element attributes) into WakefieldOptions, validating each. */
export function parseTextOptions(entries: Iterable<[string, string]>, ignore: readonly string[] = []): WakefieldOptions {
  const out: Record<string, unknown> = {};
  for (const [rawName, value] of entries) {
    if (ignore.includes(rawName)) continue;
    // Names match without case, as HTML's attributes do (simsize), URL parameters' too.
    const name = OPTION_NAMES.find((n) => n === rawName || n.toLowerCase() === rawName.toLowerCase());
    if (!name) unknown(rawName);
    out[name] = coerce(name, value, true);
  }
  return out as WakefieldOptions;
}
