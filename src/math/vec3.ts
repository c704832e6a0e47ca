/**
 * 3-component vectors, gl-matrix style: transformMat4 writes into `out` (which may alias its
 * input) and returns it; only create() and fromValues() allocate. Vec3 is what mat4's lookAt,
 * translate and fromTranslation take; the browser tests project points with transformMat4.
 */
import type { Mat4 } from './mat4.ts';

/** A 3-component vector (x, y, z), length 3. */
export type Vec3 = Float32Array;

/** A new zero vector. */
export function create(): Vec3 {
  return new Float32Array(3);
}

/** A new vector (x, y, z). */
export function fromValues(x: number, y: number, z: number): Vec3 {
  const out = new Float32Array(3);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/** out = m·(a, 1), divided by the resulting w when w is neither 0 nor 1 (a point). */
export function transformMat4(out: Vec3, a: Vec3, m: Mat4): Vec3 {
  const x = a[0], y = a[1], z = a[2];
  let w = m[3] * x + m[7] * y + m[11] * z + m[15];
  w = w === 0 ? 1 : 1 / w;
  out[0] = (m[0] * x + m[4] * y + m[8] * z + m[12]) * w;
  out[1] = (m[1] * x + m[5] * y + m[9] * z + m[13]) * w;
  out[2] = (m[2] * x + m[6] * y + m[10] * z + m[14]) * w;
  return out;
}
