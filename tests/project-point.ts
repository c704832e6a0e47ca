/**
 * m·(p, 1) divided by the resulting w (when it is neither 0 nor 1): where a 4×4 column-major
 * matrix takes a point. The tests' own checker for the matrices the code builds.
 */
export function projectPoint(m: ArrayLike<number>, p: ArrayLike<number>): Float32Array {
  const x = p[0], y = p[1], z = p[2];
  let w = m[3] * x + m[7] * y + m[11] * z + m[15];
  w = w === 0 ? 1 : 1 / w;
  return Float32Array.of((m[0] * x + m[4] * y + m[8] * z + m[12]) * w, (m[1] * x + m[5] * y + m[9] * z + m[13]) * w, (m[2] * x + m[6] * y + m[10] * z + m[14]) * w);
}
