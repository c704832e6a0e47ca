import { test, expect } from '@playwright/test';
import { parseObj, type ObjMesh } from '../../src/model/obj.ts';

// Polygons with more than three corners: a convex one is its fan, a concave one is clipped into
// ears, so that its triangles cover the polygon and nothing outside it (src/model/mesh-builder.ts).

type P2 = [number, number];
type V3 = [number, number, number];

const cross3 = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const sub3 = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot3 = (a: V3, b: V3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** A plane to draw a 2-D polygon in: origin and two orthonormal directions, normal e1 × e2. */
interface Plane {
  label: string;
  o: V3;
  e1: V3;
  e2: V3;
}

const s = Math.SQRT1_2;
const PLANES: Plane[] = [
  { label: 'facing +z', o: [0, 0, 0], e1: [1, 0, 0], e2: [0, 1, 0] },
  { label: 'facing −z', o: [0, 0, 0], e1: [0, 1, 0], e2: [1, 0, 0] },
  { label: 'facing +x', o: [5, -2, 1], e1: [0, 1, 0], e2: [0, 0, 1] },
  { label: 'facing −y', o: [0, 3, 0], e1: [1, 0, 0], e2: [0, 0, 1] },
  // Tilted: the normal (0.5, 0.5, 0.707) leans on no axis much more than another.
  { label: 'tilted', o: [1, 2, 3], e1: [s, -s, 0], e2: [-0.5, -0.5, s] },
];

const shoelace = (poly: P2[]): number => poly.reduce((a, p, i) => a + p[0] * poly[(i + 1) % poly.length]![1] - poly[(i + 1) % poly.length]![0] * p[1], 0) / 2;

/** Even–odd ray casting: a seam walked both ways (a hole's cut) cancels out. */
function inside(poly: P2[], [x, y]: P2): boolean {
  let odd = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const [xi, yi] = poly[i]!;
    const [xj, yj] = poly[j]!;
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) odd = !odd;
  }
  return odd;
}

function objOf(poly: P2[], plane: Plane): string {
  const at = ([u, v]: P2): V3 => [0, 1, 2].map((k) => plane.o[k]! + u * plane.e1[k]! + v * plane.e2[k]!) as V3;
  return poly.map((p) => `v ${at(p).join(' ')}\n`).join('') + 'f ' + poly.map((_, i) => i + 1).join(' ') + '\n';
}

/**
 * The mesh's triangles as corner numbers of the polygon. Each corner has its own `v` and the
 * builder makes vertices in corner order, so vertex i is corner i (checked by its position).
 */
function triangles(mesh: ObjMesh, poly: P2[], plane: Plane): number[][] {
  const d = mesh.vertices;
  expect(mesh.vertexCount).toBe(poly.length);
  let worst = 0;
  for (let i = 0; i < poly.length; i++) {
    const r = sub3([d[8 * i]!, d[8 * i + 1]!, d[8 * i + 2]!], plane.o);
    worst = Math.max(worst, Math.hypot(dot3(r, plane.e1) - poly[i]![0], dot3(r, plane.e2) - poly[i]![1]));
  }
  expect(worst, 'the farthest vertex from its corner (m)').toBeLessThan(1e-4);
  const out: number[][] = [];
  for (let t = 0; t < mesh.indices.length; t += 3) out.push([mesh.indices[t]!, mesh.indices[t + 1]!, mesh.indices[t + 2]!]);
  return out;
}

/**
 * The polygon's triangles tile it: n − 2 of them, each turning the polygon's way (so each faces
 * where the face does, and none is folded back over another), each inside the polygon, their
 * areas summing to its own. Returns the triangles.
 */
function expectTiled(poly: P2[], plane: Plane, what: string): number[][] {
  const mesh = parseObj(objOf(poly, plane), `${what}.obj`);
  const tris = triangles(mesh, poly, plane);
  expect(tris.length, `${what} (${plane.label}): triangles`).toBe(poly.length - 2);
  const area = shoelace(poly);
  const n = cross3(plane.e1, plane.e2);
  let sum = 0;
  // A corner repeated next to itself can only give a triangle of no area; no other may be flat.
  const repeats = poly.filter((p, i) => {
    const q = poly[(i + 1) % poly.length]!;
    return p[0] === q[0] && p[1] === q[1];
  }).length;
  let flat = 0;
  const wrong: string[] = [];
  for (const [a, b, c] of tris) {
    const t = [poly[a!]!, poly[b!]!, poly[c!]!];
    const ta = shoelace(t);
    if (ta === 0) {
      flat++;
      continue;
    }
    if (Math.sign(ta) !== Math.sign(area)) wrong.push(`${a} ${b} ${c} turns against the polygon`);
    const centroid: P2 = [(t[0]![0] + t[1]![0] + t[2]![0]) / 3, (t[0]![1] + t[1]![1] + t[2]![1]) / 3];
    // (Every triangle of the small polygons; of a long one, every 97th: the test is linear.)
    if ((poly.length < 100 || a! % 97 === 0) && !inside(poly, centroid)) wrong.push(`${a} ${b} ${c} lies outside the polygon`);
    sum += ta;
  }
  expect(wrong.slice(0, 5), `${what} (${plane.label}): triangles`).toEqual([]);
  expect(flat, `${what} (${plane.label}): triangles of no area`).toBeLessThanOrEqual(repeats);
  expect(Math.abs(sum - area), `${what} (${plane.label}): the triangles' area against the polygon's ${area}`).toBeLessThan(1e-4 * Math.abs(area));
  // The shading normal is the face's: along e1 × e2 for a counter-clockwise polygon.
  const d = mesh.vertices;
  let least = Infinity;
  for (let v = 0; v < mesh.vertexCount; v++) least = Math.min(least, dot3([d[8 * v + 3]!, d[8 * v + 4]!, d[8 * v + 5]!], n) * Math.sign(area));
  expect(least, `${what} (${plane.label}): the normals against the face's`).toBeGreaterThan(0.999);
  return tris;
}

/** An L, started at a corner from which its fan would reach across the notch. */
const ELL: P2[] = [[2, 0], [2, 1], [1, 1], [1, 2], [0, 2], [0, 0]];
/** An arrowhead: a quad whose fan from its first corner folds back. */
const DART: P2[] = [[0, 0], [2, 1], [0, 2], [0.5, 1]];
/** A five-pointed star. */
const STAR: P2[] = Array.from({ length: 10 }, (_, i) => {
  const r = i % 2 === 0 ? 1 : 0.38;
  const a = (Math.PI * i) / 5;
  return [r * Math.cos(a), r * Math.sin(a)];
});
/** A C with a straight run of three corners along its back. */
const CEE: P2[] = [[3, 0], [3, 1], [1, 1], [1, 2], [3, 2], [3, 3], [0, 3], [0, 1.5], [0, 0]];
/** A comb of `teeth` teeth: half its corners reflex. */
function comb(teeth: number): P2[] {
  const top: P2[] = [];
  for (let i = 0; i < teeth; i++) top.push([i, 1], [i + 0.5, 3]);
  top.push([teeth, 1]);
  return [[0, 0], [teeth, 0], ...top.reverse()];
}
/** An L with one corner written twice in a row, as exporters sometimes leave them. */
const ELL_REPEAT: P2[] = [[2, 0], [2, 1], [1, 1], [1, 1], [1, 2], [0, 2], [0, 0]];
/** A square with a square hole, joined by a cut walked there and back (corners repeat on it). */
const KEYHOLE: P2[] = [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0], [1, 1], [1, 3], [3, 3], [3, 1], [1, 1]];

test.describe('parseObj: polygons', () => {
  test('a concave polygon is cut into triangles that tile it, in every plane and either winding', () => {
    for (const plane of PLANES) {
      for (const [what, poly] of [['an L', ELL], ['an arrowhead', DART], ['a star', STAR], ['a C', CEE], ['a comb', comb(7)], ['a keyhole', KEYHOLE], ['an L with a corner twice', ELL_REPEAT]] as const) {
        expectTiled(poly, plane, what);
        expectTiled([...poly].reverse(), plane, `${what}, clockwise`);
      }
    }
  });

  test('a convex polygon keeps its fan (1 2 3) (1 3 4) …, straight runs of corners included', () => {
    const hexagon: P2[] = Array.from({ length: 6 }, (_, i) => [Math.cos((Math.PI * i) / 3), Math.sin((Math.PI * i) / 3)]);
    const runs: P2[] = [[0, 0], [1, 0], [2, 0], [2, 1], [2, 2], [1, 2], [0, 2], [0, 1]];
    for (const plane of PLANES) {
      for (const poly of [hexagon, runs]) {
        const m = parseObj(objOf(poly, plane));
        const fan = Array.from({ length: poly.length - 2 }, (_, i) => [0, i + 1, i + 2]).flat();
        expect(Array.from(m.indices), plane.label).toEqual(fan);
      }
    }
  });

  test('a concave face whose first corner sees all the others keeps its fan', () => {
    // The arrowhead from its notch: the fan's one diagonal runs inside it.
    const fromNotch: P2[] = [DART[3]!, DART[0]!, DART[1]!, DART[2]!];
    const tris = expectTiled(fromNotch, PLANES[0]!, 'an arrowhead from its notch');
    expect(tris).toEqual([[0, 1, 2], [0, 2, 3]]);
  });

  test('the arrowhead is cut along the diagonal from its notch', () => {
    const tris = expectTiled(DART, PLANES[0]!, 'an arrowhead');
    // Both triangles hold corner 3, the reflex one, and corner 1 across from it (the fan's
    // diagonal, 0 to 2, runs outside).
    for (const t of tris) expect(t).toEqual(expect.arrayContaining([1, 3]));
  });

  test('a comb of 2000 teeth (4003 corners, 1999 of them reflex) tiles whole', () => {
    expectTiled(comb(2000), PLANES[4]!, 'a long comb');
  });

  test('faces that cross themselves or lie in a line still give n − 2 triangles of their own corners', () => {
    const crossed: P2[] = [[0, 0], [3, 0], [3, 2], [1, -1], [1, 3], [-1, 1], [2, 2], [0, 3]];
    const line: P2[] = [[0, 0], [1, 0], [3, 0], [2, 0], [5, 0]];
    let seed = 7;
    const random = (): number => ((seed = (Math.imul(seed, 1103515245) + 12345) >>> 0) / 2 ** 32);
    const shuffled: P2[][] = Array.from({ length: 20 }, () => Array.from({ length: 12 }, (): P2 => [random() * 10, random() * 10]));
    for (const poly of [crossed, line, ...shuffled]) {
      const m = parseObj(objOf(poly, PLANES[4]!));
      expect(m.indices.length).toBe(3 * (poly.length - 2));
      for (const i of m.indices) expect(i).toBeLessThan(m.vertexCount);
      const used = new Set(Array.from(m.indices));
      expect(used.size, 'every corner is in a triangle').toBe(m.vertexCount);
    }
  });

  test('a concave face of 200 000 corners is read, n − 2 triangles, however long its ear clipping would take', () => {
    const teeth = 100_000;
    const poly = comb(teeth);
    const m = parseObj(objOf(poly, PLANES[0]!));
    expect(m.indices.length).toBe(3 * (poly.length - 2));
  });
});
