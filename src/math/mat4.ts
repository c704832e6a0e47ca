/**
 * 4x4 matrices, COLUMN-MAJOR as WebGL wants (element (row r, column c) is m[c * 4 + r], the
 * translation is m[12..14]), gl-matrix style: every function writes into `out` (which may alias
 * an input) and returns it; only create() allocates. Transforms such as translate() and rotateX()
 * post-multiply: out = a·T, so T applies to points before a does.
 */
/** A 4x4 column-major matrix, length 16. */
export type Mat4 = Float32Array;
/** A 3-component vector (x, y, z), as lookAt, translate and fromTranslation take it. */
export type Vec3 = ArrayLike<number>;

/** A new identity matrix. */
export function create(): Mat4 {
  const out = new Float32Array(16);
  out[0] = 1;
  out[5] = 1;
  out[10] = 1;
  out[15] = 1;
  return out;
}

/** out = the identity. */
function identity(out: Mat4): Mat4 {
  out.fill(0);
  out[0] = 1;
  out[5] = 1;
  out[10] = 1;
  out[15] = 1;
  return out;
}

/** out = a. */
export function copy(out: Mat4, a: Mat4): Mat4 {
  if (out !== a) out.set(a);
  return out;
}

/** out = a·b (b applies to points first). */
export function multiply(out: Mat4, a: Mat4, b: Mat4): Mat4 {
  const a00 = a[0], a01 = a[1], a02 = a[2], a03 = a[3];
  const a10 = a[4], a11 = a[5], a12 = a[6], a13 = a[7];
  const a20 = a[8], a21 = a[9], a22 = a[10], a23 = a[11];
  const a30 = a[12], a31 = a[13], a32 = a[14], a33 = a[15];

  // Column by column: out's column c is a times b's column c. `a` is read whole first, so
  // out may be a or b.
  for (let c = 0; c < 16; c += 4) {
    const b0 = b[c], b1 = b[c + 1], b2 = b[c + 2], b3 = b[c + 3];
    out[c] = b0 * a00 + b1 * a10 + b2 * a20 + b3 * a30;
    out[c + 1] = b0 * a01 + b1 * a11 + b2 * a21 + b3 * a31;
    out[c + 2] = b0 * a02 + b1 * a12 + b2 * a22 + b3 * a32;
    out[c + 3] = b0 * a03 + b1 * a13 + b2 * a23 + b3 * a33;
  }
  return out;
}

/**
 * out = a perspective projection to WebGL clip space (z from -1 at near to +1 at far); the view
 * looks down −z. far may be Infinity.
 */
export function perspective(out: Mat4, fovy: number, aspect: number, near: number, far: number): Mat4 {
  const f = 1 / Math.tan(fovy / 2);
  out.fill(0);
  out[0] = f / aspect;
  out[5] = f;
  out[11] = -1;
  if (Number.isFinite(far)) {
    const nf = 1 / (near - far);
    out[10] = (far + near) * nf;
    out[14] = 2 * far * near * nf;
  } else {
    out[10] = -1;
    out[14] = -2 * near;
  }
  return out;
}

/** unit()'s result: (x, y, z) scaled to length 1, or zero when it has none. Reused. */
const unitV = new Float64Array(3);
function unit(x: number, y: number, z: number): void {
  let len = x * x + y * y + z * z;
  if (len > 0) {
    len = 1 / Math.sqrt(len);
    unitV[0] = x * len;
    unitV[1] = y * len;
    unitV[2] = z * len;
  } else {
    unitV[0] = unitV[1] = unitV[2] = 0;
  }
}

/** out = a view matrix at eye looking at center (center ends up on −z, up roughly on +y). */
export function lookAt(out: Mat4, eye: Vec3, center: Vec3, up: Vec3): Mat4 {
  const ex = eye[0], ey = eye[1], ez = eye[2];
  let z0 = ex - center[0], z1 = ey - center[1], z2 = ez - center[2];
  let len = z0 * z0 + z1 * z1 + z2 * z2;
  if (len < 1e-12) return identity(out);
  len = 1 / Math.sqrt(len);
  z0 *= len;
  z1 *= len;
  z2 *= len;

  const ux = up[0], uy = up[1], uz = up[2];
  unit(uy * z2 - uz * z1, uz * z0 - ux * z2, ux * z1 - uy * z0);
  const x0 = unitV[0], x1 = unitV[1], x2 = unitV[2];
  unit(z1 * x2 - z2 * x1, z2 * x0 - z0 * x2, z0 * x1 - z1 * x0);
  const y0 = unitV[0], y1 = unitV[1], y2 = unitV[2];

  out[0] = x0; out[1] = y0; out[2] = z0; out[3] = 0;
  out[4] = x1; out[5] = y1; out[6] = z1; out[7] = 0;
  out[8] = x2; out[9] = y2; out[10] = z2; out[11] = 0;
  out[12] = -(x0 * ex + x1 * ey + x2 * ez);
  out[13] = -(y0 * ex + y1 * ey + y2 * ez);
  out[14] = -(z0 * ex + z1 * ey + z2 * ez);
  out[15] = 1;
  return out;
}

/** out = a·T(v). */
export function translate(out: Mat4, a: Mat4, v: Vec3): Mat4 {
  const x = v[0], y = v[1], z = v[2];
  if (out !== a) out.set(a);
  out[12] = a[0] * x + a[4] * y + a[8] * z + a[12];
  out[13] = a[1] * x + a[5] * y + a[9] * z + a[13];
  out[14] = a[2] * x + a[6] * y + a[10] * z + a[14];
  out[15] = a[3] * x + a[7] * y + a[11] * z + a[15];
  return out;
}

/** out = a·Rx(rad). */
export function rotateX(out: Mat4, a: Mat4, rad: number): Mat4 {
  return rotateColumns(out, a, 1, 2, Math.sin(rad), Math.cos(rad));
}

/** out = a·Ry(rad) (a positive angle turns +x towards −z). */
export function rotateY(out: Mat4, a: Mat4, rad: number): Mat4 {
  return rotateColumns(out, a, 0, 2, -Math.sin(rad), Math.cos(rad));
}

/** out = a·Rz(rad). */
export function rotateZ(out: Mat4, a: Mat4, rad: number): Mat4 {
  return rotateColumns(out, a, 0, 1, Math.sin(rad), Math.cos(rad));
}

/**
 * out = a post-multiplied by a rotation in the plane of axes p < q (sine s, cosine c): column p
 * becomes c·p + s·q, column q becomes c·q − s·p, the other two are a's. Ry turns the other way
 * round (z to x), so it passes −sin.
 */
function rotateColumns(out: Mat4, a: Mat4, p: number, q: number, s: number, c: number): Mat4 {
  const P = p * 4, Q = q * 4;
  for (let r = 0; r < 4; r++) {
    const ap = a[P + r], aq = a[Q + r];
    out[P + r] = ap * c + aq * s;
    out[Q + r] = aq * c - ap * s;
  }
  if (out !== a) {
    for (let k = 0; k < 16; k++) if (k >> 2 !== p && k >> 2 !== q) out[k] = a[k];
  }
  return out;
}

/** out = T(v). */
export function fromTranslation(out: Mat4, v: Vec3): Mat4 {
  identity(out);
  out[12] = v[0];
  out[13] = v[1];
  out[14] = v[2];
  return out;
}

/**
 * out9 = the inverse-transpose of m's upper 3x3, column-major, for transforming normals; null
 * (out9 untouched) when that 3x3 is singular.
 */
export function normalMatrix3(out9: Float32Array, m: Mat4): Float32Array | null {
  const a0 = m[0], a1 = m[1], a2 = m[2];
  const b0 = m[4], b1 = m[5], b2 = m[6];
  const c0 = m[8], c1 = m[9], c2 = m[10];
  // The inverse-transpose's columns are the cross products of the columns, over the determinant.
  const bc0 = b1 * c2 - b2 * c1, bc1 = b2 * c0 - b0 * c2, bc2 = b0 * c1 - b1 * c0;
  const ca0 = c1 * a2 - c2 * a1, ca1 = c2 * a0 - c0 * a2, ca2 = c0 * a1 - c1 * a0;
  const ab0 = a1 * b2 - a2 * b1, ab1 = a2 * b0 - a0 * b2, ab2 = a0 * b1 - a1 * b0;
  let det = a0 * bc0 + a1 * bc1 + a2 * bc2;
  if (det === 0 || !Number.isFinite(det)) return null;
  det = 1 / det;
  out9[0] = bc0 * det; out9[1] = bc1 * det; out9[2] = bc2 * det;
  out9[3] = ca0 * det; out9[4] = ca1 * det; out9[5] = ca2 * det;
  out9[6] = ab0 * det; out9[7] = ab1 * det; out9[8] = ab2 * det;
  return out9;
}

/**
 * out = the 6 frustum planes of a view-projection matrix, 4 floats each (a, b, c, d with
 * a·x + b·y + c·z + d ≥ 0 inside, (a, b, c) unit length), in the order left, right, bottom, top,
 * near, far. An infinite far plane comes out as (0, 0, 0, d > 0): everything is inside it.
 */
export function frustumPlanes(out: Float32Array, viewProj: Mat4): Float32Array {
  const m = viewProj;
  // Rows of the column-major matrix.
  const r00 = m[0], r01 = m[4], r02 = m[8], r03 = m[12];
  const r10 = m[1], r11 = m[5], r12 = m[9], r13 = m[13];
  const r20 = m[2], r21 = m[6], r22 = m[10], r23 = m[14];
  const r30 = m[3], r31 = m[7], r32 = m[11], r33 = m[15];
  setPlane(out, 0, r30 + r00, r31 + r01, r32 + r02, r33 + r03); // left:   w + x ≥ 0
  setPlane(out, 4, r30 - r00, r31 - r01, r32 - r02, r33 - r03); // right:  w − x ≥ 0
  setPlane(out, 8, r30 + r10, r31 + r11, r32 + r12, r33 + r13); // bottom: w + y ≥ 0
  setPlane(out, 12, r30 - r10, r31 - r11, r32 - r12, r33 - r13); // top:   w − y ≥ 0
  setPlane(out, 16, r30 + r20, r31 + r21, r32 + r22, r33 + r23); // near:  w + z ≥ 0
  setPlane(out, 20, r30 - r20, r31 - r21, r32 - r22, r33 - r23); // far:   w − z ≥ 0
  return out;
}

function setPlane(out: Float32Array, i: number, a: number, b: number, c: number, d: number): void {
  const len2 = a * a + b * b + c * c;
  if (len2 > 1e-24) {
    const inv = 1 / Math.sqrt(len2);
    out[i] = a * inv;
    out[i + 1] = b * inv;
    out[i + 2] = c * inv;
    out[i + 3] = d * inv;
  } else {
    // A degenerate plane (an infinite far plane): keep only the sign of d.
    out[i] = 0;
    out[i + 1] = 0;
    out[i + 2] = 0;
    out[i + 3] = d;
  }
}
