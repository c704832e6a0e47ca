import { test, expect } from '@playwright/test';
import * as mat4 from '../../src/math/mat4.ts';
import type { Mat4 } from '../../src/math/mat4.ts';
import { clamp, mulberry32, wrapAngle } from '../../src/math/scalar.ts';
import { projectPoint } from '../project-point.ts';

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

const v = (x: number, y: number, z: number) => Float32Array.of(x, y, z);
const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/** Applies m to the point p (a fresh vector). */
function apply(m: Mat4, p: Float32Array): Float32Array {
  return projectPoint(m, p);
}

/** m's upper 3x3 applied to the direction d (translation ignored). */
function applyDir(m: ArrayLike<number>, d: ArrayLike<number>): number[] {
  return [0, 1, 2].map((r) => m[r] * d[0] + m[4 + r] * d[1] + m[8 + r] * d[2]);
}

const dot3 = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const len3 = (a: ArrayLike<number>) => Math.hypot(a[0], a[1], a[2]);

/** A matrix from its 16 values in column-major order. */
const mat = (...m: number[]): Mat4 => Float32Array.from(m);

/** The scale S(x, y, z), written out. */
const scaling = (x: number, y: number, z: number): Mat4 => mat(x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0, 0, 0, 0, 1);

/** The rotation by rad about the x (0), y (1) or z (2) axis, written out (right-handed). */
function rotation(axis: 0 | 1 | 2, rad: number): Mat4 {
  const c = Math.cos(rad), s = Math.sin(rad);
  if (axis === 0) return mat(1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1);
  if (axis === 1) return mat(c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1);
  return mat(c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

// ---------------------------------------------------------------------------------------------
// scalar

test.describe('scalar', () => {
  test('clamp', () => {
    expect(clamp(5, 0, 1)).toBe(1);
    expect(clamp(-5, 0, 1)).toBe(0);
    expect(clamp(0.25, 0, 1)).toBe(0.25);
    expect(clamp(1, 1, 1)).toBe(1);
  });

  test('wrapAngle maps to (-π, π]', () => {
    expect(wrapAngle(0)).toBe(0);
    expect(wrapAngle(1)).toBe(1);
    expect(wrapAngle(PI)).toBe(PI);
    expect(wrapAngle(-PI)).toBe(PI);
    expect(wrapAngle(3 * PI)).toBeCloseTo(PI, 12);
    expect(wrapAngle(-3 * PI)).toBeCloseTo(PI, 12);
    expect(wrapAngle(2 * PI)).toBeCloseTo(0, 12);
    expect(wrapAngle(-2 * PI)).toBeCloseTo(0, 12);
    expect(wrapAngle(1.5 * PI)).toBeCloseTo(-0.5 * PI, 12);
    expect(wrapAngle(-1.5 * PI)).toBeCloseTo(0.5 * PI, 12);
    expect(wrapAngle(PI + 0.1)).toBeCloseTo(-PI + 0.1, 12);
    expect(wrapAngle(-PI - 0.1)).toBeCloseTo(PI - 0.1, 12);
    // Just past -π stays; just past +π goes to just past -π, never to -π itself.
    const justAbove = PI * (1 + Number.EPSILON);
    const w = wrapAngle(justAbove);
    expect(w).toBeGreaterThan(-PI);
    expect(w).toBeLessThan(-PI + 1e-12);
    const rand = mulberry32(7);
    let bad = 0;
    for (let i = 0; i < 10000; i++) {
      const a = (rand() - 0.5) * 2000;
      const r = wrapAngle(a);
      const ok =
        r > -PI && r <= PI && Math.abs(Math.cos(r) - Math.cos(a)) < 1e-9 && Math.abs(Math.sin(r) - Math.sin(a)) < 1e-9;
      if (!ok) bad++;
    }
    expect(bad).toBe(0);
  });

  test('mulberry32 is deterministic and in [0, 1)', () => {
    const a = mulberry32(12345);
    const b = mulberry32(12345);
    const c = mulberry32(12346);
    const seqA = Array.from({ length: 100 }, () => a());
    const seqB = Array.from({ length: 100 }, () => b());
    const seqC = Array.from({ length: 100 }, () => c());
    expect(seqA).toEqual(seqB);
    expect(seqA).not.toEqual(seqC);
    expect(new Set(seqA).size).toBe(100);

    for (const seed of [0, 1, -1, 0xffffffff, 2 ** 31, 3.7]) {
      const r = mulberry32(seed);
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
// the tests' point projection (tests/project-point.ts), which the mat4 tests below rely on

test('projectPoint treats a point (w = 1) and divides by w', () => {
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
});

// ---------------------------------------------------------------------------------------------
// mat4

test.describe('mat4', () => {
  test('create, copy (column-major)', () => {
    const m = mat4.create();
    expect(m).toBeInstanceOf(Float32Array);
    expect(m.length).toBe(16);
    expectClose(m, IDENTITY, 0);
    const vals = mat(...Array.from({ length: 16 }, (_, i) => i + 1));
    const c = mat4.create();
    expect(mat4.copy(c, vals)).toBe(c);
    expectClose(c, vals, 0);
    expect(mat4.copy(c, c)).toBe(c);
    expectClose(c, vals, 0);
    // Column-major: the 13th..15th values are the translation.
    expectClose(apply(mat(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 7, 8, 9, 1), v(0, 0, 0)), [7, 8, 9]);
  });

  test('multiply(a, b) applies b first', () => {
    const t = mat4.fromTranslation(mat4.create(), v(1, 2, 3));
    const s = scaling(2, 3, 4);
    const ts = mat4.multiply(mat4.create(), t, s);
    // Scale then translate: (1,1,1) → (2,3,4) → (3,5,7).
    expectClose(apply(ts, v(1, 1, 1)), [3, 5, 7]);
    expectClose(ts, [2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1]);
    const st = mat4.multiply(mat4.create(), s, t);
    expectClose(apply(st, v(1, 1, 1)), [4, 9, 16]);
    // Hand-computed product of two general matrices (A·B, column-major).
    const a = mat(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    const b = mat(1, 0, 2, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1);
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
    const dist = Math.hypot(eye[0] - center[0], eye[1] - center[1], eye[2] - center[2]);
    expectClose(apply(view, center), [0, 0, -dist], 1e-5);
    // World up stays in the upper half of the view; the basis is orthonormal.
    const up = applyDir(view, v(0, 1, 0));
    expect(up[1]).toBeGreaterThan(0);
    expect(up[0]).toBeCloseTo(0, 6);
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        expect(dot3(view.subarray(i * 4, i * 4 + 3), view.subarray(j * 4, j * 4 + 3))).toBeCloseTo(i === j ? 1 : 0, 5);
      }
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

  test('translate post-multiplies', () => {
    const base = rotation(1, 0.4);
    const t = mat4.translate(mat4.create(), base, v(1, 2, 3));
    expectClose(t, mat4.multiply(mat4.create(), base, mat4.fromTranslation(mat4.create(), v(1, 2, 3))));
    const inPlace = mat4.copy(mat4.create(), base);
    mat4.translate(inPlace, inPlace, v(1, 2, 3));
    expectClose(inPlace, t, 0);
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

    const base = mat4.multiply(mat4.create(), mat4.fromTranslation(mat4.create(), v(1, 2, 3)), scaling(1, 2, 0.5));
    const r = mat4.create();
    for (const [fn, axis] of [
      [mat4.rotateX, 0],
      [mat4.rotateY, 1],
      [mat4.rotateZ, 2],
    ] as const) {
      const expected = mat4.multiply(mat4.create(), base, rotation(axis, 0.8));
      expectClose(fn(r, base, 0.8), expected);
      const inPlace = mat4.copy(mat4.create(), base);
      fn(inPlace, inPlace, 0.8);
      expectClose(inPlace, expected);
    }
  });

  test('fromTranslation', () => {
    const m = mat(...Array.from({ length: 16 }, (_, i) => i + 1));
    expect(mat4.fromTranslation(m, v(4, 5, 6))).toBe(m);
    expectClose(m, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1], 0);
  });

  test('normalMatrix3 is the inverse-transpose of the upper 3x3', () => {
    const out9 = new Float32Array(9);
    // A rotation: the normal matrix is the rotation itself.
    const r = rotation(1, 0.6);
    mat4.rotateX(r, r, 0.2);
    mat4.translate(r, r, v(5, 6, 7));
    expect(mat4.normalMatrix3(out9, r)).toBe(out9);
    expectClose(out9, [r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10]]);
    // A non-uniform scale inverts.
    mat4.normalMatrix3(out9, scaling(2, 4, 0.5));
    expectClose(out9, [0.5, 0, 0, 0, 0.25, 0, 0, 0, 2]);
    // A general matrix: transformed normals stay perpendicular to transformed tangents ...
    const m = mat4.fromTranslation(mat4.create(), v(1, 2, 3));
    mat4.rotateY(m, m, 0.4);
    mat4.rotateX(m, m, 0.9);
    mat4.multiply(m, m, scaling(3, 0.5, 1.5));
    mat4.rotateZ(m, m, 0.5);
    mat4.normalMatrix3(out9, m);
    const n = v(0, 1, 0);
    const nT = [0, 1, 2].map((r) => out9[r] * n[0] + out9[3 + r] * n[1] + out9[6 + r] * n[2]);
    expect(Math.abs(dot3(nT, applyDir(m, v(1, 0, 2))))).toBeLessThan(1e-5);
    // ... and (M⁻ᵀ)ᵀ·M = I: column i of the normal matrix dotted with column k of m is δik.
    for (let i = 0; i < 3; i++) {
      for (let k = 0; k < 3; k++) {
        expect(dot3(out9.subarray(i * 3, i * 3 + 3), m.subarray(k * 4, k * 4 + 3))).toBeCloseTo(i === k ? 1 : 0, 5);
      }
    }
    // Singular.
    const before = Float32Array.from(out9);
    expect(mat4.normalMatrix3(out9, scaling(1, 0, 1))).toBeNull();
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
      expect(len3(n)).toBeCloseTo(1, 5);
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
    const rand = mulberry32(99);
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
