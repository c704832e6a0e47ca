/**
 * 3-component vectors, gl-matrix style: every function writes into `out` (which may alias an
 * input) and returns it; only create() and fromValues() allocate.
 */
import type { Mat4 } from './mat4.ts';
import type { Quat } from './quat.ts';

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

/** out = (x, y, z). */
export function set(out: Vec3, x: number, y: number, z: number): Vec3 {
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

/** out = a. */
export function copy(out: Vec3, a: Vec3): Vec3 {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  return out;
}

/** out = a + b. */
export function add(out: Vec3, a: Vec3, b: Vec3): Vec3 {
  out[0] = a[0] + b[0];
  out[1] = a[1] + b[1];
  out[2] = a[2] + b[2];
  return out;
}

/** out = a − b. */
export function sub(out: Vec3, a: Vec3, b: Vec3): Vec3 {
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
  return out;
}

/** out = a·s. */
export function scale(out: Vec3, a: Vec3, s: number): Vec3 {
  out[0] = a[0] * s;
  out[1] = a[1] * s;
  out[2] = a[2] * s;
  return out;
}

/** out = a + b·s. */
export function scaleAndAdd(out: Vec3, a: Vec3, b: Vec3, s: number): Vec3 {
  out[0] = a[0] + b[0] * s;
  out[1] = a[1] + b[1] * s;
  out[2] = a[2] + b[2] * s;
  return out;
}

/** The dot product a·b. */
export function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** out = a × b (right-handed). */
export function cross(out: Vec3, a: Vec3, b: Vec3): Vec3 {
  const ax = a[0], ay = a[1], az = a[2];
  const bx = b[0], by = b[1], bz = b[2];
  out[0] = ay * bz - az * by;
  out[1] = az * bx - ax * bz;
  out[2] = ax * by - ay * bx;
  return out;
}

/** The Euclidean length |a|. */
export function length(a: Vec3): number {
  const x = a[0], y = a[1], z = a[2];
  return Math.sqrt(x * x + y * y + z * z);
}

/** The Euclidean distance |a − b|. */
export function distance(a: Vec3, b: Vec3): number {
  const x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
  return Math.sqrt(x * x + y * y + z * z);
}

/** out = a / |a|; a zero vector stays zero. */
export function normalize(out: Vec3, a: Vec3): Vec3 {
  const x = a[0], y = a[1], z = a[2];
  const len2 = x * x + y * y + z * z;
  if (len2 > 0) {
    const inv = 1 / Math.sqrt(len2);
    out[0] = x * inv;
    out[1] = y * inv;
    out[2] = z * inv;
  } else {
    out[0] = 0;
    out[1] = 0;
    out[2] = 0;
  }
  return out;
}

/** out = a + (b − a)·t. */
export function lerp(out: Vec3, a: Vec3, b: Vec3, t: number): Vec3 {
  const ax = a[0], ay = a[1], az = a[2];
  out[0] = ax + (b[0] - ax) * t;
  out[1] = ay + (b[1] - ay) * t;
  out[2] = az + (b[2] - az) * t;
  return out;
}

/** out = −a. */
export function negate(out: Vec3, a: Vec3): Vec3 {
  out[0] = -a[0];
  out[1] = -a[1];
  out[2] = -a[2];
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

/** out = m·(a, 0): the upper 3x3 applied, translation ignored (a direction). */
export function transformMat4Dir(out: Vec3, a: Vec3, m: Mat4): Vec3 {
  const x = a[0], y = a[1], z = a[2];
  out[0] = m[0] * x + m[4] * y + m[8] * z;
  out[1] = m[1] * x + m[5] * y + m[9] * z;
  out[2] = m[2] * x + m[6] * y + m[10] * z;
  return out;
}

/** out = a rotated by the unit quaternion q (q·a·q*). */
export function transformQuat(out: Vec3, a: Vec3, q: Quat): Vec3 {
  const qx = q[0], qy = q[1], qz = q[2], qw = q[3];
  const x = a[0], y = a[1], z = a[2];
  // v' = v + 2w(q × v) + 2 q × (q × v)
  let uvx = qy * z - qz * y;
  let uvy = qz * x - qx * z;
  let uvz = qx * y - qy * x;
  let uuvx = qy * uvz - qz * uvy;
  let uuvy = qz * uvx - qx * uvz;
  let uuvz = qx * uvy - qy * uvx;
  const w2 = qw * 2;
  uvx *= w2;
  uvy *= w2;
  uvz *= w2;
  uuvx *= 2;
  uuvy *= 2;
  uuvz *= 2;
  out[0] = x + uvx + uuvx;
  out[1] = y + uvy + uuvy;
  out[2] = z + uvz + uuvz;
  return out;
}

/** out = a rotated by rad about the +y axis through the origin (+x turns towards −z). */
export function rotateY(out: Vec3, a: Vec3, rad: number): Vec3 {
  const s = Math.sin(rad), c = Math.cos(rad);
  const x = a[0], z = a[2];
  out[0] = x * c + z * s;
  out[1] = a[1];
  out[2] = z * c - x * s;
  return out;
}

/** Whether every component of a and b differs by at most eps. */
export function equalsApprox(a: Vec3, b: Vec3, eps = 1e-6): boolean {
  return (
    Math.abs(a[0] - b[0]) <= eps && Math.abs(a[1] - b[1]) <= eps && Math.abs(a[2] - b[2]) <= eps
  );
}
