import { test, expect } from '@playwright/test';
import { mat4, quat, scalar, vec3 } from '../../src/math/index.ts';
import type { Mat4 } from '../../src/math/index.ts';

const { PI } = Math;

/** Asserts that every component of actual is within eps of expected. */
function expectClose(actual: ArrayLike<number>, expected: ArrayLike<number>, eps = 1e-5): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    const diff = Math.abs(actual[i] - expected[i]);
    if (!(diff <= eps)) {
      throw new Error(
        `component ${i}: ${actual[i]} vs ${expected[i]} (diff ${diff} > ${eps})\n` +
          `actual:   [${Array.from(actual).join(', ')}]\nexpected: [${Array.from(expected).join(', ')}]`,
      );
    }
  }
}

const v = (x: number, y: number, z: number) => vec3.fromValues(x, y, z);
const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/** Applies m to the point p (a fresh vector). */
function apply(m: Mat4, p: Float32Array): Float32Array {
  return vec3.transformMat4(vec3.create(), p, m);
}

/** A random matrix with entries in [-2, 2] from the given generator. */
function randomMat4(rand: () => number): Mat4 {
  const m = mat4.create();
  for (let i = 0; i < 16; i++) m[i] = rand() * 4 - 2;
  return m;
}

/** The determinant of a 4x4 matrix by cofactor expansion (test reference only). */
function det4(m: ArrayLike<number>): number {
  const at = (r: number, c: number) => m[c * 4 + r];
  const det3 = (rows: number[], cols: number[]) =>
    at(rows[0], cols[0]) * (at(rows[1], cols[1]) * at(rows[2], cols[2]) - at(rows[1], cols[2]) * at(rows[2], cols[1])) -
    at(rows[0], cols[1]) * (at(rows[1], cols[0]) * at(rows[2], cols[2]) - at(rows[1], cols[2]) * at(rows[2], cols[0])) +
    at(rows[0], cols[2]) * (at(rows[1], cols[0]) * at(rows[2], cols[1]) - at(rows[1], cols[1]) * at(rows[2], cols[0]));
  let d = 0;
  for (let c = 0; c < 4; c++) {
    const cols = [0, 1, 2, 3].filter((k) => k !== c);
    d += (c % 2 === 0 ? 1 : -1) * at(0, c) * det3([1, 2, 3], cols);
  }
  return d;
}

// ---------------------------------------------------------------------------------------------
// scalar

test.describe('scalar', () => {
  test('clamp, lerp, smoothstep', () => {
    expect(scalar.clamp(5, 0, 1)).toBe(1);
    expect(scalar.clamp(-5, 0, 1)).toBe(0);
    expect(scalar.clamp(0.25, 0, 1)).toBe(0.25);
    expect(scalar.lerp(2, 6, 0.25)).toBe(3);
    expect(scalar.lerp(2, 6, 1.5)).toBe(8);
    expect(scalar.smoothstep(0, 1, -1)).toBe(0);
    expect(scalar.smoothstep(0, 1, 0)).toBe(0);
    expect(scalar.smoothstep(0, 1, 0.5)).toBe(0.5);
    expect(scalar.smoothstep(0, 1, 0.25)).toBeCloseTo(0.15625, 12);
    expect(scalar.smoothstep(0, 1, 1)).toBe(1);
    expect(scalar.smoothstep(0, 1, 2)).toBe(1);
    expect(scalar.smoothstep(2, 4, 3)).toBe(0.5);
    expect(scalar.smoothstep(1, 1, 0.5)).toBe(0);
    expect(scalar.smoothstep(1, 1, 1)).toBe(1);
  });

  test('wrapAngle maps to (-π, π]', () => {
    expect(scalar.wrapAngle(0)).toBe(0);
    expect(scalar.wrapAngle(1)).toBe(1);
    expect(scalar.wrapAngle(PI)).toBe(PI);
    expect(scalar.wrapAngle(-PI)).toBe(PI);
    expect(scalar.wrapAngle(3 * PI)).toBeCloseTo(PI, 12);
    expect(scalar.wrapAngle(-3 * PI)).toBeCloseTo(PI, 12);
    expect(scalar.wrapAngle(2 * PI)).toBeCloseTo(0, 12);
    expect(scalar.wrapAngle(-2 * PI)).toBeCloseTo(0, 12);
    expect(scalar.wrapAngle(1.5 * PI)).toBeCloseTo(-0.5 * PI, 12);
    expect(scalar.wrapAngle(-1.5 * PI)).toBeCloseTo(0.5 * PI, 12);
    expect(scalar.wrapAngle(PI + 0.1)).toBeCloseTo(-PI + 0.1, 12);
    expect(scalar.wrapAngle(-PI - 0.1)).toBeCloseTo(PI - 0.1, 12);
    // Just past -π stays; just past +π goes to just past -π, never to -π itself.
    const justAbove = PI * (1 + Number.EPSILON);
    const w = scalar.wrapAngle(justAbove);
    expect(w).toBeGreaterThan(-PI);
    expect(w).toBeLessThan(-PI + 1e-12);
    const rand = scalar.mulberry32(7);
    let bad = 0;
    for (let i = 0; i < 10000; i++) {
      const a = (rand() - 0.5) * 2000;
      const r = scalar.wrapAngle(a);
      const ok =
        r > -PI && r <= PI && Math.abs(Math.cos(r) - Math.cos(a)) < 1e-9 && Math.abs(Math.sin(r) - Math.sin(a)) < 1e-9;
      if (!ok) bad++;
    }
    expect(bad).toBe(0);
  });

  test('angleLerp goes the short way round', () => {
    const d = scalar.degToRad;
    expect(scalar.angleLerp(d(170), d(-170), 0.5)).toBeCloseTo(PI, 9);
    expect(scalar.angleLerp(d(170), d(-170), 0.25)).toBeCloseTo(d(175), 9);
    expect(scalar.angleLerp(d(-170), d(170), 0.25)).toBeCloseTo(d(-175), 9);
    expect(scalar.angleLerp(d(10), d(350), 0.5)).toBeCloseTo(0, 9);
    expect(scalar.angleLerp(d(10), d(350), 1)).toBeCloseTo(d(-10), 9);
    expect(scalar.angleLerp(d(10), d(50), 0)).toBeCloseTo(d(10), 9);
    expect(scalar.angleLerp(d(10), d(50), 0.5)).toBeCloseTo(d(30), 9);
    expect(scalar.angleLerp(d(370), d(20), 1)).toBeCloseTo(d(20), 9);
  });

  test('degToRad and radToDeg', () => {
    expect(scalar.degToRad(180)).toBe(PI);
    expect(scalar.degToRad(90)).toBe(PI / 2);
    expect(scalar.radToDeg(PI)).toBe(180);
    expect(scalar.radToDeg(scalar.degToRad(37))).toBeCloseTo(37, 12);
  });

  test('mulberry32 is deterministic and in [0, 1)', () => {
    const a = scalar.mulberry32(12345);
    const b = scalar.mulberry32(12345);
    const c = scalar.mulberry32(12346);
    const seqA = Array.from({ length: 100 }, () => a());
    const seqB = Array.from({ length: 100 }, () => b());
    const seqC = Array.from({ length: 100 }, () => c());
    expect(seqA).toEqual(seqB);
    expect(seqA).not.toEqual(seqC);
    expect(new Set(seqA).size).toBe(100);

    for (const seed of [0, 1, -1, 0xffffffff, 2 ** 31, 3.7]) {
      const r = scalar.mulberry32(seed);
      let sum = 0;
      let min = 1;
      let max = 0;
      let outOfRange = 0;
      const n = 20000;
      for (let i = 0; i < n; i++) {
        const x = r();
        if (!(x >= 0 && x < 1)) outOfRange++;
        sum += x;
        min = Math.min(min, x);
        max = Math.max(max, x);
      }
      expect(outOfRange).toBe(0);
      expect(Math.abs(sum / n - 0.5)).toBeLessThan(0.01);
      expect(min).toBeLessThan(0.001);
      expect(max).toBeGreaterThan(0.999);
    }
  });
});

// ---------------------------------------------------------------------------------------------
// vec3

test.describe('vec3', () => {
  test('create, fromValues, set, copy', () => {
    const a = vec3.create();
    expect(a).toBeInstanceOf(Float32Array);
    expectClose(a, [0, 0, 0], 0);
    expectClose(vec3.fromValues(1, 2, 3), [1, 2, 3], 0);
    expect(vec3.set(a, 4, 5, 6)).toBe(a);
    expectClose(a, [4, 5, 6], 0);
    const b = vec3.create();
    expect(vec3.copy(b, a)).toBe(b);
    expectClose(b, [4, 5, 6], 0);
  });

  test('add, sub, scale, scaleAndAdd, negate, lerp', () => {
    const out = vec3.create();
    expect(vec3.add(out, v(1, 2, 3), v(10, 20, 30))).toBe(out);
    expectClose(out, [11, 22, 33], 0);
    expectClose(vec3.sub(out, v(1, 2, 3), v(10, 20, 30)), [-9, -18, -27], 0);
    expectClose(vec3.scale(out, v(1, -2, 3), 2), [2, -4, 6], 0);
    expectClose(vec3.scaleAndAdd(out, v(1, 2, 3), v(1, 0, -1), 0.5), [1.5, 2, 2.5], 0);
    expectClose(vec3.negate(out, v(1, -2, 3)), [-1, 2, -3], 0);
    expectClose(vec3.lerp(out, v(0, 10, -4), v(4, 20, 4), 0.25), [1, 12.5, -2], 0);
    // Aliasing: out may be an input.
    const a = v(1, 2, 3);
    vec3.add(a, a, a);
    expectClose(a, [2, 4, 6], 0);
  });

  test('dot, cross, length, distance', () => {
    expect(vec3.dot(v(1, 2, 3), v(4, -5, 6))).toBe(12);
    const out = vec3.create();
    expectClose(vec3.cross(out, v(1, 0, 0), v(0, 1, 0)), [0, 0, 1], 0);
    expectClose(vec3.cross(out, v(0, 1, 0), v(0, 0, 1)), [1, 0, 0], 0);
    expectClose(vec3.cross(out, v(0, 0, 1), v(1, 0, 0)), [0, 1, 0], 0);
    expectClose(vec3.cross(out, v(1, 2, 3), v(4, 5, 6)), [-3, 6, -3], 0);
    const a = v(1, 2, 3);
    vec3.cross(a, a, v(4, 5, 6));
    expectClose(a, [-3, 6, -3], 0);
    expect(vec3.length(v(3, 4, 0))).toBe(5);
    expect(vec3.length(v(2, 3, 6))).toBe(7);
    expect(vec3.distance(v(1, 1, 1), v(4, 5, 1))).toBe(5);
  });

  test('normalize; the zero vector stays zero', () => {
    const out = vec3.create();
    expectClose(vec3.normalize(out, v(3, 0, 4)), [0.6, 0, 0.8]);
    expect(vec3.length(vec3.normalize(out, v(-7, 2, 11)))).toBeCloseTo(1, 6);
    vec3.set(out, 9, 9, 9);
    expectClose(vec3.normalize(out, v(0, 0, 0)), [0, 0, 0], 0);
    expect(Number.isNaN(out[0])).toBe(false);
  });

  test('transformMat4 treats a point (w = 1) and divides by w', () => {
    const m = mat4.fromTranslation(mat4.create(), v(10, 20, 30));
    expectClose(apply(m, v(1, 2, 3)), [11, 22, 33]);
    // A projective matrix: w' = 2 → the result is halved.
    const p = mat4.create();
    p[15] = 2;
    expectClose(apply(p, v(2, 4, 6)), [1, 2, 3]);
    // w' = 0: no division.
    const z = mat4.create();
    z[15] = 0;
    expectClose(apply(z, v(2, 4, 6)), [2, 4, 6]);
    // Aliasing.
    const a = v(1, 2, 3);
    vec3.transformMat4(a, a, m);
    expectClose(a, [11, 22, 33]);
  });

  test('transformMat4Dir ignores translation', () => {
    const m = mat4.fromTranslation(mat4.create(), v(10, 20, 30));
    mat4.rotateY(m, m, PI / 2);
    expectClose(vec3.transformMat4Dir(vec3.create(), v(1, 0, 0), m), [0, 0, -1]);
    expectClose(apply(m, v(1, 0, 0)), [10, 20, 29]);
  });

  test('rotateY by +90° maps +x to -z (counter-clockwise seen from above)', () => {
    const out = vec3.create();
    expectClose(vec3.rotateY(out, v(1, 0, 0), PI / 2), [0, 0, -1]);
    expectClose(vec3.rotateY(out, v(0, 0, -1), PI / 2), [-1, 0, 0]);
    expectClose(vec3.rotateY(out, v(0, 0, 1), PI / 2), [1, 0, 0]);
    expectClose(vec3.rotateY(out, v(1, 7, 0), PI), [-1, 7, 0]);
    expectClose(vec3.rotateY(out, v(2, 5, 3), 0.3), apply(mat4.fromYRotation(mat4.create(), 0.3), v(2, 5, 3)));
  });

  test('transformQuat rotates like the matrix', () => {
    const q = quat.setAxisAngle(quat.create(), v(0, 1, 0), PI / 2);
    expectClose(vec3.transformQuat(vec3.create(), v(1, 0, 0), q), [0, 0, -1]);
    const axis = vec3.normalize(vec3.create(), v(1, 2, -3));
    quat.setAxisAngle(q, axis, 1.1);
    const m = mat4.fromRotationTranslation(mat4.create(), q, v(0, 0, 0));
    const p = v(0.3, -2, 5);
    expectClose(vec3.transformQuat(vec3.create(), p, q), apply(m, p));
    // The axis itself is unchanged.
    expectClose(vec3.transformQuat(vec3.create(), axis, q), axis);
  });

  test('equalsApprox', () => {
    expect(vec3.equalsApprox(v(1, 2, 3), v(1, 2, 3), 0)).toBe(true);
    expect(vec3.equalsApprox(v(1, 2, 3), v(1.001, 2, 3), 0.01)).toBe(true);
    expect(vec3.equalsApprox(v(1, 2, 3), v(1, 2, 3.1), 0.01)).toBe(false);
    expect(vec3.equalsApprox(v(1, 2, 3), v(1, 2, 3 + 1e-7))).toBe(true);
  });
});

// ---------------------------------------------------------------------------------------------
// mat4

test.describe('mat4', () => {
  test('create, identity, copy, set (column-major)', () => {
    const m = mat4.create();
    expect(m).toBeInstanceOf(Float32Array);
    expect(m.length).toBe(16);
    expectClose(m, IDENTITY, 0);
    m[3] = 5;
    expect(mat4.identity(m)).toBe(m);
    expectClose(m, IDENTITY, 0);
    const vals = Array.from({ length: 16 }, (_, i) => i + 1);
    expect(mat4.set(m, ...(vals as [number, number, number, number, number, number, number, number, number, number, number, number, number, number, number, number]))).toBe(m);
    expectClose(m, vals, 0);
    const c = mat4.create();
    expect(mat4.copy(c, m)).toBe(c);
    expectClose(c, vals, 0);
    // Column-major: the 13th..15th values are the translation.
    mat4.set(m, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 7, 8, 9, 1);
    expectClose(apply(m, v(0, 0, 0)), [7, 8, 9]);
  });

  test('multiply(a, b) applies b first', () => {
    const t = mat4.fromTranslation(mat4.create(), v(1, 2, 3));
    const s = mat4.scale(mat4.create(), mat4.create(), v(2, 3, 4));
    const ts = mat4.multiply(mat4.create(), t, s);
    // Scale then translate: (1,1,1) → (2,3,4) → (3,5,7).
    expectClose(apply(ts, v(1, 1, 1)), [3, 5, 7]);
    expectClose(ts, [2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1]);
    const st = mat4.multiply(mat4.create(), s, t);
    expectClose(apply(st, v(1, 1, 1)), [4, 9, 16]);
    // Hand-computed product of two general matrices (A·B, column-major).
    const a = mat4.set(mat4.create(), 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    const b = mat4.set(mat4.create(), 1, 0, 2, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1);
    // Column 0 of A·B = A·(1,0,2,0) = col0 + 2·col2 = (19, 22, 25, 28); column 3 = col0 + col3.
    expectClose(mat4.multiply(mat4.create(), a, b), [19, 22, 25, 28, 5, 6, 7, 8, 9, 10, 11, 12, 14, 16, 18, 20]);
    // Identity and aliasing.
    expectClose(mat4.multiply(mat4.create(), a, mat4.create()), a, 0);
    const ref = mat4.multiply(mat4.create(), a, b);
    const a2 = mat4.copy(mat4.create(), a);
    mat4.multiply(a2, a2, b);
    expectClose(a2, ref, 0);
    const b2 = mat4.copy(mat4.create(), b);
    mat4.multiply(b2, a, b2);
    expectClose(b2, ref, 0);
  });

  test('invert · m = identity for random matrices', () => {
    const rand = scalar.mulberry32(42);
    const inv = mat4.create();
    const prod = mat4.create();
    let tested = 0;
    for (let i = 0; i < 200; i++) {
      const m = randomMat4(rand);
      if (Math.abs(det4(m)) < 0.5) continue; // keep it well-conditioned for float32
      expect(mat4.invert(inv, m)).toBe(inv);
      expectClose(mat4.multiply(prod, inv, m), IDENTITY, 1e-4);
      expectClose(mat4.multiply(prod, m, inv), IDENTITY, 1e-4);
      tested++;
    }
    expect(tested).toBeGreaterThan(100);
    // Rigid transforms invert exactly enough, also in place.
    const m = mat4.fromTranslation(mat4.create(), v(5, -6, 7));
    mat4.rotateY(m, m, 0.7);
    mat4.rotateX(m, m, -0.3);
    const p = v(1, 2, 3);
    const q = apply(m, p);
    mat4.invert(m, m);
    expectClose(apply(m, q), p, 1e-5);
    expectClose(mat4.invert(mat4.create(), mat4.fromTranslation(mat4.create(), v(1, 2, 3)))!, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, -2, -3, 1]);
  });

  test('invert returns null for a singular matrix and leaves out alone', () => {
    const out = mat4.create();
    const singular = mat4.set(mat4.create(), 1, 2, 3, 4, 2, 4, 6, 8, 0, 1, 0, 0, 0, 0, 1, 0);
    expect(mat4.invert(out, singular)).toBeNull();
    expectClose(out, IDENTITY, 0);
    expect(mat4.invert(out, new Float32Array(16))).toBeNull();
  });

  test('transpose', () => {
    const a = mat4.set(mat4.create(), 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    const expected = [1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 4, 8, 12, 16];
    expectClose(mat4.transpose(mat4.create(), a), expected, 0);
    mat4.transpose(a, a);
    expectClose(a, expected, 0);
  });

  test('perspective maps near to z = -1 and far to z = +1', () => {
    const near = 0.5, far = 100, fovy = PI / 3, aspect = 1.5;
    const p = mat4.perspective(mat4.create(), fovy, aspect, near, far);
    const t = Math.tan(fovy / 2);
    expectClose(apply(p, v(0, 0, -near)), [0, 0, -1], 1e-5);
    expectClose(apply(p, v(0, 0, -far)), [0, 0, 1], 1e-5);
    // The top and right edges of the near plane map to y = 1 and x = 1.
    expectClose(apply(p, v(0, near * t, -near)), [0, 1, -1], 1e-5);
    expectClose(apply(p, v(near * t * aspect, 0, -near)), [1, 0, -1], 1e-5);
    // ... and of the far plane, too.
    expectClose(apply(p, v(-far * t * aspect, -far * t, -far)), [-1, -1, 1], 1e-4);
    // Clip w is the view-space distance -z.
    expect(p[11]).toBe(-1);
    expect(p[15]).toBe(0);
    // Infinite far: near still maps to -1, far away approaches +1.
    const inf = mat4.perspective(mat4.create(), fovy, aspect, near, Infinity);
    expectClose(apply(inf, v(0, 0, -near)), [0, 0, -1], 1e-6);
    const zFar = apply(inf, v(0, 0, -1e6))[2];
    expect(zFar).toBeLessThan(1);
    expect(zFar).toBeGreaterThan(0.9999);
  });

  test('lookAt maps eye to the origin and center to -z', () => {
    const eye = v(3, 4, 5);
    const center = v(-1, 2, 0);
    const view = mat4.lookAt(mat4.create(), eye, center, v(0, 1, 0));
    expectClose(apply(view, eye), [0, 0, 0], 1e-5);
    const dist = vec3.distance(eye, center);
    expectClose(apply(view, center), [0, 0, -dist], 1e-5);
    // World up stays in the upper half of the view; the basis is orthonormal.
    const up = vec3.transformMat4Dir(vec3.create(), v(0, 1, 0), view);
    expect(up[1]).toBeGreaterThan(0);
    expect(up[0]).toBeCloseTo(0, 6);
    const prod = mat4.multiply(mat4.create(), mat4.transpose(mat4.create(), view), view);
    // Rotation part of VᵀV is the identity.
    for (const [i, e] of [[0, 1], [1, 0], [2, 0], [5, 1], [6, 0], [10, 1]] as const) {
      expect(prod[i]).toBeCloseTo(e, 5);
    }
    // The simplest case: at +z looking at the origin is a plain translation.
    const simple = mat4.lookAt(mat4.create(), v(0, 0, 5), v(0, 0, 0), v(0, 1, 0));
    expectClose(simple, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1], 1e-6);
    // Looking along +x from the origin: +x goes to -z, +z to +x (the camera's right).
    const side = mat4.lookAt(mat4.create(), v(0, 0, 0), v(1, 0, 0), v(0, 1, 0));
    expectClose(apply(side, v(1, 0, 0)), [0, 0, -1], 1e-6);
    expectClose(apply(side, v(0, 0, 1)), [1, 0, 0], 1e-6);
    // eye == center: identity.
    expectClose(mat4.lookAt(mat4.create(), eye, eye, v(0, 1, 0)), IDENTITY, 0);
  });

  test('translate and scale post-multiply', () => {
    const base = mat4.fromYRotation(mat4.create(), 0.4);
    const t = mat4.translate(mat4.create(), base, v(1, 2, 3));
    expectClose(t, mat4.multiply(mat4.create(), base, mat4.fromTranslation(mat4.create(), v(1, 2, 3))));
    const inPlace = mat4.copy(mat4.create(), base);
    mat4.translate(inPlace, inPlace, v(1, 2, 3));
    expectClose(inPlace, t, 0);
    const s = mat4.scale(mat4.create(), base, v(2, 3, 4));
    const sm = mat4.set(mat4.create(), 2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1);
    expectClose(s, mat4.multiply(mat4.create(), base, sm));
    expectClose(apply(mat4.translate(mat4.create(), mat4.create(), v(1, 2, 3)), v(1, 1, 1)), [2, 3, 4]);
  });

  test('rotateX, rotateY, rotateZ: directions and post-multiplication', () => {
    const I = mat4.create();
    const m = mat4.create();
    // Positive rotations are counter-clockwise looking down the axis towards the origin.
    expectClose(apply(mat4.rotateY(m, I, PI / 2), v(1, 0, 0)), [0, 0, -1]);
    expectClose(apply(mat4.rotateY(m, I, PI / 2), v(0, 0, 1)), [1, 0, 0]);
    expectClose(apply(mat4.rotateX(m, I, PI / 2), v(0, 1, 0)), [0, 0, 1]);
    expectClose(apply(mat4.rotateX(m, I, PI / 2), v(0, 0, 1)), [0, -1, 0]);
    expectClose(apply(mat4.rotateZ(m, I, PI / 2), v(1, 0, 0)), [0, 1, 0]);
    expectClose(apply(mat4.rotateZ(m, I, PI / 2), v(0, 1, 0)), [-1, 0, 0]);

    const base = mat4.fromTranslation(mat4.create(), v(1, 2, 3));
    mat4.scale(base, base, v(1, 2, 0.5));
    const r = mat4.create();
    for (const [fn, axis] of [
      [mat4.rotateX, v(1, 0, 0)],
      [mat4.rotateY, v(0, 1, 0)],
      [mat4.rotateZ, v(0, 0, 1)],
    ] as const) {
      const q = quat.setAxisAngle(quat.create(), axis, 0.8);
      const rot = mat4.fromRotationTranslation(mat4.create(), q, v(0, 0, 0));
      const expected = mat4.multiply(mat4.create(), base, rot);
      expectClose(fn(r, base, 0.8), expected);
      const inPlace = mat4.copy(mat4.create(), base);
      fn(inPlace, inPlace, 0.8);
      expectClose(inPlace, expected);
    }
  });

  test('fromTranslation, fromYRotation, getTranslation', () => {
    const t = mat4.fromTranslation(mat4.create(), v(4, 5, 6));
    expectClose(t, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1], 0);
    expectClose(mat4.getTranslation(vec3.create(), t), [4, 5, 6], 0);
    const y = mat4.fromYRotation(mat4.create(), 0.9);
    expectClose(y, mat4.rotateY(mat4.create(), mat4.create(), 0.9), 0);
    expectClose(apply(mat4.fromYRotation(mat4.create(), PI / 2), v(1, 0, 0)), [0, 0, -1]);
  });

  test('fromRotationTranslation(Scale) = T·R·S', () => {
    const q = quat.fromEuler(quat.create(), 0.3, -0.5, 1.2);
    const t = v(1, -2, 3);
    const s = v(2, 0.5, 3);
    const trs = mat4.fromRotationTranslationScale(mat4.create(), q, t, s);
    const p = v(0.7, 1.1, -0.4);
    const scaled = v(p[0] * s[0], p[1] * s[1], p[2] * s[2]);
    const rotated = vec3.transformQuat(vec3.create(), scaled, q);
    expectClose(apply(trs, p), vec3.add(vec3.create(), rotated, t));
    const tr = mat4.fromRotationTranslation(mat4.create(), q, t);
    expectClose(apply(tr, p), vec3.add(vec3.create(), vec3.transformQuat(vec3.create(), p, q), t));
    expectClose(mat4.getTranslation(vec3.create(), tr), t, 0);
    // Identity quaternion: a pure translation.
    expectClose(mat4.fromRotationTranslation(mat4.create(), quat.create(), t), mat4.fromTranslation(mat4.create(), t), 0);
  });

  test('normalMatrix3 is the inverse-transpose of the upper 3x3', () => {
    const out9 = new Float32Array(9);
    // A rotation: the normal matrix is the rotation itself.
    const r = mat4.fromYRotation(mat4.create(), 0.6);
    mat4.rotateX(r, r, 0.2);
    mat4.translate(r, r, v(5, 6, 7));
    expect(mat4.normalMatrix3(out9, r)).toBe(out9);
    expectClose(out9, [r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10]]);
    // A non-uniform scale inverts.
    mat4.normalMatrix3(out9, mat4.scale(mat4.create(), mat4.create(), v(2, 4, 0.5)));
    expectClose(out9, [0.5, 0, 0, 0, 0.25, 0, 0, 0, 2]);
    // Transformed normals stay perpendicular to transformed tangents under a general matrix.
    const m = mat4.fromRotationTranslationScale(mat4.create(), quat.fromEuler(quat.create(), 0.4, 0.9, -0.3), v(1, 2, 3), v(3, 0.5, 1.5));
    mat4.rotateZ(m, m, 0.5);
    mat4.normalMatrix3(out9, m);
    const n = v(0, 1, 0);
    const tangent = v(1, 0, 2);
    const nT = v(
      out9[0] * n[0] + out9[3] * n[1] + out9[6] * n[2],
      out9[1] * n[0] + out9[4] * n[1] + out9[7] * n[2],
      out9[2] * n[0] + out9[5] * n[1] + out9[8] * n[2],
    );
    const tT = vec3.transformMat4Dir(vec3.create(), tangent, m);
    expect(Math.abs(vec3.dot(nT, tT))).toBeLessThan(1e-5);
    // The 3x3 of (inverse of m) transposed matches.
    const inv = mat4.transpose(mat4.create(), mat4.invert(mat4.create(), m)!);
    expectClose(out9, [inv[0], inv[1], inv[2], inv[4], inv[5], inv[6], inv[8], inv[9], inv[10]], 1e-5);
    // Singular.
    const before = Float32Array.from(out9);
    expect(mat4.normalMatrix3(out9, mat4.scale(mat4.create(), mat4.create(), v(1, 0, 1)))).toBeNull();
    expectClose(out9, before, 0);
  });

  test('frustumPlanes: left, right, bottom, top, near, far, normalised, ≥ 0 inside', () => {
    const near = 0.5, far = 50;
    const proj = mat4.perspective(mat4.create(), PI / 2, 1, near, far);
    const eye = v(10, 2, 0);
    const view = mat4.lookAt(mat4.create(), eye, v(10, 2, -10), v(0, 1, 0)); // looks down -z
    const vp = mat4.multiply(mat4.create(), proj, view);
    const planes = new Float32Array(24);
    expect(mat4.frustumPlanes(planes, vp)).toBe(planes);

    const dist = (i: number, p: Float32Array) =>
      planes[i * 4] * p[0] + planes[i * 4 + 1] * p[1] + planes[i * 4 + 2] * p[2] + planes[i * 4 + 3];
    const outside = (p: Float32Array) => [0, 1, 2, 3, 4, 5].filter((i) => dist(i, p) < 0);

    for (let i = 0; i < 6; i++) {
      const n = planes.subarray(i * 4, i * 4 + 3);
      expect(vec3.length(n)).toBeCloseTo(1, 5);
    }
    // In front: inside every plane, and distances are true distances.
    const front = v(10, 2, -5);
    expect(outside(front)).toEqual([]);
    expect(dist(4, front)).toBeCloseTo(5 - near, 4);
    expect(dist(5, front)).toBeCloseTo(far - 5, 3);
    // Behind the camera: excluded by the near plane.
    expect(outside(v(10, 2, 5))).toContain(4);
    // Beyond far: excluded by the far plane only.
    expect(outside(v(10, 2, -60))).toEqual([5]);
    // Off each side (90° fov: the sides are at 45°), each excluded by exactly its own plane.
    expect(outside(v(10 - 8, 2, -5))).toEqual([0]);
    expect(outside(v(10 + 8, 2, -5))).toEqual([1]);
    expect(outside(v(10, 2 - 8, -5))).toEqual([2]);
    expect(outside(v(10, 2 + 8, -5))).toEqual([3]);
    // The side planes pass through the eye.
    for (let i = 0; i < 4; i++) expect(dist(i, eye)).toBeCloseTo(0, 4);

    // A tilted, rolled camera: each plane agrees with the clip-space test -w ≤ x, y, z ≤ w on
    // random points (skipping points within a hair of a plane).
    const tilted = mat4.lookAt(mat4.create(), v(3, 5, -2), v(-4, 1, -9), v(0.3, 1, 0.2));
    const tvp = mat4.multiply(mat4.create(), mat4.perspective(mat4.create(), 1.1, 1.7, 0.3, 40), tilted);
    mat4.frustumPlanes(planes, tvp);
    const rand = scalar.mulberry32(99);
    let mismatches = 0;
    let inside = 0;
    for (let n = 0; n < 5000; n++) {
      const x = rand() * 60 - 30, y = rand() * 60 - 30, z = rand() * 60 - 30;
      const cx = tvp[0] * x + tvp[4] * y + tvp[8] * z + tvp[12];
      const cy = tvp[1] * x + tvp[5] * y + tvp[9] * z + tvp[13];
      const cz = tvp[2] * x + tvp[6] * y + tvp[10] * z + tvp[14];
      const cw = tvp[3] * x + tvp[7] * y + tvp[11] * z + tvp[15];
      const clip = [cw + cx, cw - cx, cw + cy, cw - cy, cw + cz, cw - cz];
      const p = v(x, y, z);
      for (let i = 0; i < 6; i++) {
        if (Math.abs(clip[i]) < 1e-3) continue;
        if (clip[i] >= 0 !== dist(i, p) >= 0) mismatches++;
      }
      if (clip.every((c) => c >= 0)) inside++;
    }
    expect(mismatches).toBe(0);
    expect(inside).toBeGreaterThan(10);

    // Infinite far: the far plane holds everything in front.
    const infVp = mat4.multiply(mat4.create(), mat4.perspective(mat4.create(), PI / 2, 1, near, Infinity), view);
    mat4.frustumPlanes(planes, infVp);
    expect(outside(v(10, 2, -1e5))).toEqual([]);
    expect(outside(v(10, 2, 5))).toContain(4);
  });
});

// ---------------------------------------------------------------------------------------------
// quat

test.describe('quat', () => {
  test('create, identity, setAxisAngle', () => {
    const q = quat.create();
    expect(q).toBeInstanceOf(Float32Array);
    expectClose(q, [0, 0, 0, 1], 0);
    q[0] = 3;
    expect(quat.identity(q)).toBe(q);
    expectClose(q, [0, 0, 0, 1], 0);
    quat.setAxisAngle(q, v(0, 1, 0), PI / 2);
    expectClose(q, [0, Math.SQRT1_2, 0, Math.SQRT1_2]);
    expectClose(vec3.transformQuat(vec3.create(), v(1, 0, 0), q), [0, 0, -1]);
  });

  test('multiply(a, b) rotates by b first, then a', () => {
    const a = quat.setAxisAngle(quat.create(), v(1, 0, 0), 0.7);
    const b = quat.setAxisAngle(quat.create(), v(0, 0, 1), -1.3);
    const ab = quat.multiply(quat.create(), a, b);
    const p = v(0.3, 1.5, -2);
    const step = vec3.transformQuat(vec3.create(), p, b);
    vec3.transformQuat(step, step, a);
    expectClose(vec3.transformQuat(vec3.create(), p, ab), step);
    // Same as the matrix product.
    const ma = mat4.fromRotationTranslation(mat4.create(), a, v(0, 0, 0));
    const mb = mat4.fromRotationTranslation(mat4.create(), b, v(0, 0, 0));
    expectClose(mat4.fromRotationTranslation(mat4.create(), ab, v(0, 0, 0)), mat4.multiply(mat4.create(), ma, mb));
    // Aliasing.
    const a2 = quat.copy(quat.create(), a);
    quat.multiply(a2, a2, b);
    expectClose(a2, ab, 0);
    const b2 = quat.copy(quat.create(), b);
    quat.multiply(b2, a, b2);
    expectClose(b2, ab, 0);
  });

  test('rotateX, rotateY, rotateZ post-multiply and match the matrix rotations', () => {
    const base = quat.fromEuler(quat.create(), 0.2, 0.5, -0.4);
    const baseM = mat4.fromRotationTranslation(mat4.create(), base, v(0, 0, 0));
    for (const [qfn, mfn, axis] of [
      [quat.rotateX, mat4.rotateX, v(1, 0, 0)],
      [quat.rotateY, mat4.rotateY, v(0, 1, 0)],
      [quat.rotateZ, mat4.rotateZ, v(0, 0, 1)],
    ] as const) {
      const r = qfn(quat.create(), base, 0.9);
      const expected = quat.multiply(quat.create(), base, quat.setAxisAngle(quat.create(), axis, 0.9));
      expectClose(r, expected);
      expectClose(mat4.fromRotationTranslation(mat4.create(), r, v(0, 0, 0)), mfn(mat4.create(), baseM, 0.9));
      const inPlace = quat.copy(quat.create(), base);
      qfn(inPlace, inPlace, 0.9);
      expectClose(inPlace, expected);
    }
    // +90° about y maps +x to -z, as the matrix does.
    const qy = quat.rotateY(quat.create(), quat.create(), PI / 2);
    expectClose(vec3.transformQuat(vec3.create(), v(1, 0, 0), qy), [0, 0, -1]);
  });

  test('normalize', () => {
    const q = quat.normalize(quat.create(), quat.fromValues(0, 3, 0, 4));
    expectClose(q, [0, 0.6, 0, 0.8]);
    expectClose(quat.normalize(q, quat.fromValues(0, 0, 0, 0)), [0, 0, 0, 1], 0);
  });

  test('slerp', () => {
    const a = quat.create();
    const b = quat.setAxisAngle(quat.create(), v(0, 1, 0), PI / 2);
    const out = quat.create();
    expectClose(quat.slerp(out, a, b, 0), a);
    expectClose(quat.slerp(out, a, b, 1), b);
    expectClose(quat.slerp(out, a, b, 0.5), quat.setAxisAngle(quat.create(), v(0, 1, 0), PI / 4));
    expectClose(quat.slerp(out, a, b, 1 / 3), quat.setAxisAngle(quat.create(), v(0, 1, 0), PI / 6));
    // The shorter way: -b is the same rotation as b.
    const negB = quat.fromValues(-b[0], -b[1], -b[2], -b[3]);
    const half = quat.slerp(out, a, negB, 0.5);
    expectClose(vec3.transformQuat(vec3.create(), v(1, 0, 0), half), vec3.rotateY(vec3.create(), v(1, 0, 0), PI / 4));
    // Nearly equal inputs stay finite and unit length.
    const c = quat.setAxisAngle(quat.create(), v(0, 1, 0), 1e-5);
    quat.slerp(out, a, c, 0.5);
    expect(Math.hypot(out[0], out[1], out[2], out[3])).toBeCloseTo(1, 6);
  });

  test('fromEuler = qYaw · qPitch · qRoll, matching Ry · Rx · Rz', () => {
    const yaw = 0.7, pitch = -0.4, roll = 1.1;
    const q = quat.fromEuler(quat.create(), yaw, pitch, roll);
    const qy = quat.setAxisAngle(quat.create(), v(0, 1, 0), yaw);
    const qp = quat.setAxisAngle(quat.create(), v(1, 0, 0), pitch);
    const qr = quat.setAxisAngle(quat.create(), v(0, 0, 1), roll);
    const expected = quat.multiply(quat.create(), qy, qp);
    quat.multiply(expected, expected, qr);
    expectClose(q, expected);
    const m = mat4.fromYRotation(mat4.create(), yaw);
    mat4.rotateX(m, m, pitch);
    mat4.rotateZ(m, m, roll);
    expectClose(mat4.fromRotationTranslation(mat4.create(), q, v(0, 0, 0)), m);
    // Yaw alone is a rotation about +y.
    expectClose(quat.fromEuler(quat.create(), 0.5, 0, 0), [0, Math.sin(0.25), 0, Math.cos(0.25)]);
    expectClose(quat.fromEuler(quat.create(), 0, 0, 0), [0, 0, 0, 1], 0);
    // A pitched-up nose: forward (-z) rotates towards +y for a positive pitch.
    const nose = vec3.transformQuat(vec3.create(), v(0, 0, -1), quat.fromEuler(quat.create(), 0, 0.3, 0));
    expect(nose[1]).toBeGreaterThan(0);
  });
});
