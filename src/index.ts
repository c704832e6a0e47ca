/**
 * Wakefield, the library: `createWakefield` for a canvas of your own, or the `<wake-field>`
 * element (defined on import). It adds nothing to `window`.
 */
import { defineWakeField } from './element.ts';

export { createWakefield, Wakefield, TIME_RANGE } from './app.ts';
export { WakeFieldElement, defineWakeField } from './element.ts';
export { parseObj, ObjParseError, type ObjMesh, type ObjGroup } from './model/obj.ts';
export { loadObj, type LoadObjOptions, type LoadProgress } from './model/load.ts';
export type { WakefieldOptions, WavesMode, BoatState, BoatInput, CameraState, WaterSnapshot, Stats, SoundControl, SoundState } from './types.ts';
export { WakefieldError, UnsupportedError, ShaderError, FramebufferError, OptionError, SimulationError, LoadError } from './errors.ts';

defineWakeField();
