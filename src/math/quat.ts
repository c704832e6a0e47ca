/**
 * Rotation quaternions (x, y, z, w), gl-matrix style: every function writes into `out` (which may
 * alias an input) and returns it; only create() and fromValues() allocate. multiply(a, b) rotates
 * by b first, then a.
 */
import type { Vec3 } from './vec3.ts';

/** A quaternion (x, y, z, w), length 4. */
export type Quat = Float32Array;

/** A new identity quaternion. */
export function create(): Quat {
  const out = new Float32Array(4);
  out[3] = 1;
  return out;
}

/** A new quaternion (x, y, z, w). */
export function fromValues(x: number, y: number, z: number, w: number): Quat {
  const out = new Float32Array(4);
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = w;
  return out;
}

/** out = a. */
export function copy(out: Quat, a: Quat): Quat {
  out[0] = a[0];
  out[1] = a[1];
  out[2] = a[2];
  out[3] = a[3];
  return out;
}

/** out = the identity rotation. */
export function identity(out: Quat): Quat {
  out[0] = 0;
  out[1] = 0;
  out[2] = 0;
  out[3] = 1;
  return out;
}

/** out = a rotation of rad about the unit vector axis. */
export function setAxisAngle(out: Quat, axis: Vec3, rad: number): Quat {
  const h = rad * 0.5;
  const s = Math.sin(h);
  out[0] = axis[0] * s;
  out[1] = axis[1] * s;
  out[2] = axis[2] * s;
  out[3] = Math.cos(h);
  return out;
}

/** out = a·b (the rotation b followed by a). */
export function multiply(out: Quat, a: Quat, b: Quat): Quat {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  const bx = b[0], by = b[1], bz = b[2], bw = b[3];
  out[0] = ax * bw + aw * bx + ay * bz - az * by;
  out[1] = ay * bw + aw * by + az * bx - ax * bz;
  out[2] = az * bw + aw * bz + ax * by - ay * bx;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/** out = a·qX(rad): a followed on the right by a rotation about x. */
export function rotateX(out: Quat, a: Quat, rad: number): Quat {
  const h = rad * 0.5;
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  const bx = Math.sin(h), bw = Math.cos(h);
  out[0] = ax * bw + aw * bx;
  out[1] = ay * bw + az * bx;
  out[2] = az * bw - ay * bx;
  out[3] = aw * bw - ax * bx;
  return out;
}

/** out = a·qY(rad): a followed on the right by a rotation about y. */
export function rotateY(out: Quat, a: Quat, rad: number): Quat {
  const h = rad * 0.5;
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  const by = Math.sin(h), bw = Math.cos(h);
  out[0] = ax * bw - az * by;
  out[1] = ay * bw + aw * by;
  out[2] = az * bw + ax * by;
  out[3] = aw * bw - ay * by;
  return out;
}

/** out = a·qZ(rad): a followed on the right by a rotation about z. */
export function rotateZ(out: Quat, a: Quat, rad: number): Quat {
  const h = rad * 0.5;
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  const bz = Math.sin(h), bw = Math.cos(h);
  out[0] = ax * bw + ay * bz;
  out[1] = ay * bw - ax * bz;
  out[2] = az * bw + aw * bz;
  out[3] = aw * bw - az * bz;
  return out;
}

/** out = a / |a|; a zero quaternion becomes the identity. */
export function normalize(out: Quat, a: Quat): Quat {
  const x = a[0], y = a[1], z = a[2], w = a[3];
  const len2 = x * x + y * y + z * z + w * w;
  if (len2 > 0) {
    const inv = 1 / Math.sqrt(len2);
    out[0] = x * inv;
    out[1] = y * inv;
    out[2] = z * inv;
    out[3] = w * inv;
  } else {
    identity(out);
  }
  return out;
}

/** Spherical interpolation from a (t = 0) to b (t = 1), the shorter way round. */
export function slerp(out: Quat, a: Quat, b: Quat, t: number): Quat {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  let bx = b[0], by = b[1], bz = b[2], bw = b[3];
  let cosom = ax * bx + ay * by + az * bz + aw * bw;
  if (cosom < 0) {
    cosom = -cosom;
    bx = -bx;
    by = -by;
    bz = -bz;
    bw = -bw;
  }
  let s0: number, s1: number;
  if (1 - cosom > 1e-6) {
    const omega = Math.acos(cosom);
    const sinom = Math.sin(omega);
    s0 = Math.sin((1 - t) * omega) / sinom;
    s1 = Math.sin(t * omega) / sinom;
  } else {
    // Nearly equal: linear interpolation is accurate and avoids dividing by ~0.
    s0 = 1 - t;
    s1 = t;
  }
  out[0] = s0 * ax + s1 * bx;
  out[1] = s0 * ay + s1 * by;
  out[2] = s0 * az + s1 * bz;
  out[3] = s0 * aw + s1 * bw;
  return out;
}

/** out = qYaw(about y)·qPitch(about x)·qRoll(about z): roll applied first, then pitch, then yaw. */
export function fromEuler(out: Quat, yaw: number, pitch: number, roll: number): Quat {
  const sy = Math.sin(yaw * 0.5), cy = Math.cos(yaw * 0.5);
  const sp = Math.sin(pitch * 0.5), cp = Math.cos(pitch * 0.5);
  const sr = Math.sin(roll * 0.5), cr = Math.cos(roll * 0.5);
  out[0] = cy * sp * cr + sy * cp * sr;
  out[1] = sy * cp * cr - cy * sp * sr;
  out[2] = cy * cp * sr - sy * sp * cr;
  out[3] = cy * cp * cr + sy * sp * sr;
  return out;
}
