/**
 * public/models/boat.obj, as the app reads it: the checks scripts/make-boat.mjs's output must
 * pass, on the file parsed by parseObj. The design numbers come from the file's header (LOA 4.6,
 * beam 1.8, draft 0.30, sheer 0.46 at the transom to 0.65 at the stem head, hub axis y = -0.4).
 *
 * Only parseObj's stable surface is used: group names and ranges, bounds, and each triangle's
 * corners (position, normal, uv) read from `vertices`, through `indices` where the mesh has them.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { test, expect } from '@playwright/test';
import { parseObj, type ObjBounds } from '../../src/model/obj.ts';

type V3 = [number, number, number];
interface Corner {
  p: V3;
  n: V3;
  uv: [number, number];
}

const mesh = parseObj(readFileSync(join(import.meta.dirname, '../../public/models/boat.obj'), 'utf8'), 'boat.obj');
const indices = 'indices' in mesh ? (mesh.indices as ArrayLike<number>) : null;

/** The boat's groups, in file order (the renderer and the water find the parts by these). */
const GROUPS = ['outer_hull', 'inner_hull', 'trim', 'motor', 'tiller', 'propeller', 'clip_plane'];
const HUB_AXIS_Y = -0.4;

function corner(i: number): Corner {
  const d = mesh.vertices;
  const o = i * 8;
  return { p: [d[o], d[o + 1], d[o + 2]], n: [d[o + 3], d[o + 4], d[o + 5]], uv: [d[o + 6], d[o + 7]] };
}

/** The triangles of every range with this group name, as three corners each. */
function triangles(name: string): Corner[][] {
  const out: Corner[][] = [];
  for (const g of mesh.groups) {
    if (g.name !== name) continue;
    for (let k = g.first; k < g.first + g.count; k += 3) {
      out.push([0, 1, 2].map((j) => corner(indices ? indices[k + j] : k + j)));
    }
  }
  return out;
}

const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
/** One key per position: corners the parser keeps apart for their normals or uvs share it. */
const key = (p: V3) => p.join(',');

function box(name: string): ObjBounds {
  const b = mesh.groupBounds(name);
  expect(b, `group ${name}`).not.toBeNull();
  return b!;
}
const centre = (b: ObjBounds) => b.min.map((lo, a) => (lo + b.max[a]) / 2);

/**
 * Where the line through (·, y, z) along axis 0 (x) or (x, y, ·) along axis 2 (z) crosses the
 * group's triangles: the coordinate on that axis at each crossing.
 */
function crossings(name: string, axis: 0 | 2, at: [number, number]): number[] {
  const [u, v] = axis === 0 ? [1, 2] : [0, 1];
  const hits: number[] = [];
  for (const [a, b, c] of triangles(name)) {
    const ab = [b.p[u] - a.p[u], b.p[v] - a.p[v]];
    const ac = [c.p[u] - a.p[u], c.p[v] - a.p[v]];
    const ap = [at[0] - a.p[u], at[1] - a.p[v]];
    const det = ab[0] * ac[1] - ab[1] * ac[0];
    if (Math.abs(det) < 1e-12) continue; // edge-on to the line
    const s = (ap[0] * ac[1] - ap[1] * ac[0]) / det;
    const t = (ab[0] * ap[1] - ab[1] * ap[0]) / det;
    if (s < -1e-9 || t < -1e-9 || s + t > 1 + 1e-9) continue;
    hits.push(a.p[axis] + s * (b.p[axis] - a.p[axis]) + t * (c.p[axis] - a.p[axis]));
  }
  return hits;
}

test('the groups are the boat parts, in file order, none empty', () => {
  expect([...new Set(mesh.groups.map((g) => g.name))]).toEqual(GROUPS);
  for (const name of GROUPS) expect(triangles(name).length, name).toBeGreaterThan(0);
});

test('every group winds its faces the way its normals point', () => {
  for (const name of GROUPS) {
    const tris = triangles(name);
    let against = 0;
    for (const [a, b, c] of tris) {
      const n = cross(sub(b.p, a.p), sub(c.p, a.p));
      const vn: V3 = [0, 1, 2].map((k) => a.n[k] + b.n[k] + c.n[k]) as V3;
      if (!(dot(n, vn) > 0)) against++;
    }
    expect(against, `${name}: triangles winding against their normals`).toBeLessThanOrEqual(Math.max(1, tris.length * 0.005));
  }
});

test("the outer hull's normals point outward, away from the centre line", () => {
  let inward = 0;
  let corners = 0;
  for (const tri of triangles('outer_hull')) {
    for (const { p, n } of tri) {
      corners++;
      const spine: V3 = [0, 0.1, Math.min(1.6, Math.max(-1.6, p[2]))];
      if (!(dot(n, sub(p, spine)) > 0)) inward++;
    }
  }
  expect(corners).toBeGreaterThan(0);
  expect(inward, `of ${corners} corners`).toBe(0);
});

test('the outer hull is closed but for its sheer: one open loop falling from the stem head to the transom', () => {
  const edges = new Map<string, { a: V3; b: V3; uses: number; dir: number }>();
  for (const tri of triangles('outer_hull')) {
    for (let k = 0; k < 3; k++) {
      const p = tri[k].p;
      const q = tri[(k + 1) % 3].p;
      const [kp, kq] = [key(p), key(q)];
      if (kp === kq) continue;
      const forward = kp < kq;
      const id = forward ? `${kp}|${kq}` : `${kq}|${kp}`;
      const e = edges.get(id) ?? { a: forward ? p : q, b: forward ? q : p, uses: 0, dir: 0 };
      e.uses++;
      e.dir += forward ? 1 : -1;
      edges.set(id, e);
    }
  }
  const open = [...edges.values()].filter((e) => e.uses === 1);
  const shared = [...edges.values()].filter((e) => e.uses === 2);
  expect([...edges.values()].filter((e) => e.uses > 2).length, 'edges of more than two triangles').toBe(0);
  expect(shared.filter((e) => e.dir !== 0).length, 'shared edges both triangles run the same way').toBe(0);

  // The open edges make one closed loop: every open vertex on two of them, all reached from one.
  const next = new Map<string, string[]>();
  for (const { a, b } of open) {
    next.set(key(a), [...(next.get(key(a)) ?? []), key(b)]);
    next.set(key(b), [...(next.get(key(b)) ?? []), key(a)]);
  }
  expect([...next.values()].every((n) => n.length === 2), 'open vertices on other than two open edges').toBe(true);
  const seen = new Set<string>();
  const todo = [key(open[0].a)];
  while (todo.length > 0) {
    const k = todo.pop()!;
    if (seen.has(k)) continue;
    seen.add(k);
    todo.push(...next.get(k)!);
  }
  expect(seen.size, 'open vertices on the loop through the first').toBe(next.size);

  // The loop is the sheer: it runs the hull's whole length, never rises going aft, and its
  // only edge across (at one z) is the level top of the transom, at the transom's sheer height.
  const hull = box('outer_hull');
  const zs = open.flatMap(({ a, b }) => [a[2], b[2]]);
  expect(Math.min(...zs)).toBeCloseTo(hull.min[2], 4);
  expect(Math.max(...zs)).toBeCloseTo(hull.max[2], 4);
  for (const { a, b } of open) {
    const [fore, aft] = a[2] <= b[2] ? [a, b] : [b, a];
    if (aft[2] - fore[2] < 1e-4) {
      expect(Math.abs(aft[1] - fore[1]), `open edge across at z ${fore[2]} is level`).toBeLessThan(1e-4);
      expect(fore[1], 'transom top').toBeCloseTo(0.46, 3);
    } else {
      expect(aft[1], `open edge ${key(fore)} → ${key(aft)} rises going aft`).toBeLessThanOrEqual(fore[1]);
    }
  }
  const ys = open.flatMap(({ a, b }) => [a[1], b[1]]);
  expect(Math.min(...ys)).toBeCloseTo(0.46, 3);
  expect(Math.max(...ys)).toBeCloseTo(hull.max[1], 4);
});

test('hull dimensions: length 4.6, beam 1.8, draft 0.30, centred; the inner hull has the same box', () => {
  const h = box('outer_hull');
  expect(Math.abs(h.max[2] - h.min[2] - 4.6)).toBeLessThan(0.02);
  expect(Math.abs(h.max[0] - h.min[0] - 1.8)).toBeLessThan(0.02);
  expect(Math.abs(-h.min[1] - 0.3)).toBeLessThan(0.01);
  expect(h.max[1], 'sheer height at the bow').toBeGreaterThanOrEqual(0.6);
  expect(h.max[1], 'sheer height at the bow').toBeLessThanOrEqual(0.7);
  expect(Math.abs(centre(h)[0])).toBeLessThan(1e-4);
  const i = box('inner_hull');
  for (let a = 0; a < 3; a++) {
    expect(Math.abs(i.min[a] - h.min[a]), `inner hull min ${a}`).toBeLessThan(1e-4);
    expect(Math.abs(i.max[a] - h.max[a]), `inner hull max ${a}`).toBeLessThan(1e-4);
  }
});

test("the motor's steering pivot (bbox centre x, min z) lies on the transom, and the tiller reaches past it", () => {
  const m = box('motor');
  expect(Math.abs(centre(m)[0]), 'motor bbox centre x').toBeLessThan(1e-4);
  // The foremost motor corner is the clamp bracket's face; the transom's aft face is the
  // hull's last crossing of the line along z through it.
  const front = triangles('motor')
    .flat()
    .reduce((best, c) => (c.p[2] < best.p[2] ? c : best));
  expect(front.p[2]).toBe(m.min[2]);
  const transomZ = Math.max(...crossings('outer_hull', 2, [0, front.p[1]]));
  expect(Math.abs(m.min[2] - transomZ), `motor min z ${m.min[2]}, transom at ${transomZ}`).toBeLessThan(2e-4);
  const t = box('tiller');
  expect(t.min[2]).toBeLessThan(m.min[2]);
  expect(t.max[2]).toBeGreaterThan(m.min[2]);
});

test('the propeller spins about its bbox centre, on the hub axis, and is 0.25 m across', () => {
  const p = box('propeller');
  const [x, y] = centre(p);
  expect(Math.hypot(x, y - HUB_AXIS_Y), `bbox centre (${x}, ${y})`).toBeLessThan(3e-4);
  const diameter = Math.max(p.max[0] - p.min[0], p.max[1] - p.min[1]);
  expect(Math.abs(diameter - 0.25)).toBeLessThan(0.01);
});

test('the clip plane faces up and stays inside the hull skin', () => {
  const corners = triangles('clip_plane').flat();
  expect(corners.filter((c) => !(c.n[1] > 0)).length, 'corners whose normal is not up').toBe(0);
  let outside = 0;
  let measured = 0;
  for (const { p } of corners) {
    const side = crossings('outer_hull', 0, [p[1], p[2]]).filter((x) => (p[0] < 0 ? x <= 0 : x >= 0));
    if (side.length === 0) continue; // the stem head: no hull beside it at that height
    measured++;
    if (Math.abs(p[0]) > Math.max(...side.map(Math.abs))) outside++;
  }
  expect(measured).toBeGreaterThan(corners.length / 2);
  expect(outside, `of ${measured} corners`).toBe(0);
});

test('texture coordinates are finite and not negative; the hull sides map u = (z + 2.3) / 4.6 along the length', () => {
  // The textures repeat, and uvs are in metres over the 4.6 m length, so the rail's run past 1.
  for (const name of GROUPS) {
    const bad = triangles(name)
      .flat()
      .filter(({ uv }) => !uv.every((x) => Number.isFinite(x) && x >= 0));
    expect(bad.length, `${name}: corners with a negative or non-finite uv`).toBe(0);
  }
  // The transom (its normal aft) is mapped flat, across and up.
  const off = triangles('outer_hull')
    .flat()
    .filter(({ p, n, uv }) => n[2] <= 0.9 && Math.abs(uv[0] - (p[2] + 2.3) / 4.6) > 2e-4);
  expect(off.length, 'hull side corners whose u is not along the length').toBe(0);
});
