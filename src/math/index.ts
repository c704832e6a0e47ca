/**
 * The allocation-free math library: gl-matrix-style vec3, mat4 (column-major) and quat, plus
 * scalar helpers. Right-handed, y up, radians.
 */
export * as vec3 from './vec3.ts';
export * as mat4 from './mat4.ts';
export * as quat from './quat.ts';
export * as scalar from './scalar.ts';
export type { Vec3 } from './vec3.ts';
export type { Mat4 } from './mat4.ts';
export type { Quat } from './quat.ts';
