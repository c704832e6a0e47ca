/**
 * A stand-in clip plane for a model that has none: a surface over the hull's opening, made from
 * the hull's sheer (the top edge of its sides), for the renderer to draw depth-only as it draws
 * a model's own `clip_plane`.
 */
import type { ObjMesh } from './obj.ts';

/** Interleaved vertices (8 floats each, as ObjMesh has them) and a triangle list. */
export interface SheerPlane {
  vertices: Float32Array;
  indices: Uint32Array;
}

/** Planes made before they were asked for (by the worker that read the mesh), per mesh. */
const made = new WeakMap<ObjMesh, { groups: readonly number[]; plane: SheerPlane | null }>();

/**
 * Records `plane` as the sheer plane of `mesh`'s `groups`, made elsewhere (the OBJ worker makes
 * it beside the mesh: for a big hull it takes as long as reading a big part of the file), so
 * that {@link sheerPlane} returns it rather than making it again on the page's thread.
 */
export function rememberSheerPlane(mesh: ObjMesh, groups: readonly number[], plane: SheerPlane | null): void {
  made.set(mesh, { groups: groups.slice(), plane });
}

/** Moves interleaved vertices (8 floats each, ObjMesh's layout) by (dx, 0, dz), in place. */
export function shiftInPlan(vertices: Float32Array, dx: number, dz: number): void {
  for (let i = 0; i < vertices.length; i += 8) {
    vertices[i] += dx;
    vertices[i + 2] += dz;
  }
}

/**
 * Moves the plane remembered for `from` by (dx, 0, dz) and remembers it for `to`, the same
 * mesh moved so (boat-model.ts centres a model on its hull); nothing when none was made.
 */
export function moveSheerPlane(from: ObjMesh, to: ObjMesh, dx: number, dz: number): void {
  const known = made.get(from);
  if (!known) return;
  if (known.plane) shiftInPlan(known.plane.vertices, dx, dz);
  made.set(to, known);
  made.delete(from);
}

/**
 * The plane over the opening of the hull drawn by `groups` (indices into `mesh.groups`), or null
 * when they have fewer than three distinct points in plan.
 *
 * A hull is an open shell, and the edge of its opening is the sheer: the edges that only one of
 * its triangles uses (vertices that share a position count as one point). Its outline is the
 * convex hull of those points in plan (x, z), each at its own height; a closed hull, with no
 * such edges, is outlined by all its points. The plane is a fan from the outline's centre at the
 * outline's lowest height, so that it nowhere rises above the rail; it faces +y. A hull whose
 * plan is not convex (a catamaran's two) gets a plane across the gap too: such a model needs a
 * `clip_plane` of its own.
 */
export function sheerPlane(mesh: ObjMesh, groups: readonly number[]): SheerPlane | null {
  const known = made.get(mesh);
  if (known && known.groups.length === groups.length && known.groups.every((g, i) => g === groups[i])) return known.plane;
  const v = mesh.vertices;
  // One id per distinct position: the parser keeps corners with other normals or uvs apart.
  const posId = new Int32Array(mesh.vertexCount).fill(-1);
  const points: [number, number, number][] = [];
  const ids = new Map<string, number>();
  const idOf = (i: number): number => {
    if (posId[i] < 0) {
      const key = `${v[8 * i]},${v[8 * i + 1]},${v[8 * i + 2]}`;
      let id = ids.get(key);
      if (id === undefined) {
        id = points.length;
        ids.set(key, id);
        points.push([v[8 * i], v[8 * i + 1], v[8 * i + 2]]);
      }
      posId[i] = id;
    }
    return posId[i];
  };
  const edges = new Map<number, number>();
  const tris: number[] = [];
  for (const gi of groups) {
    const g = mesh.groups[gi];
    for (let k = g.first; k < g.first + g.count; k++) tris.push(idOf(mesh.indices[k]));
  }
  const n = points.length;
  for (let t = 0; t < tris.length; t += 3) {
    for (let j = 0; j < 3; j++) {
      const a = tris[t + j];
      const b = tris[t + ((j + 1) % 3)];
      if (a === b) continue;
      const key = a < b ? a * n + b : b * n + a;
      edges.set(key, (edges.get(key) ?? 0) + 1);
    }
  }
  const open = new Set<number>();
  for (const [key, count] of edges) {
    if (count !== 1) continue;
    open.add(Math.floor(key / n));
    open.add(key % n);
  }
  const rim = open.size >= 3 ? [...open].map((id) => points[id]) : points;
  const ring = convexHull(rim);
  if (ring.length < 3) return null;
  let ox = 0;
  let oz = 0;
  let low = Infinity;
  for (const p of ring) {
    ox += p[0];
    oz += p[2];
    low = Math.min(low, p[1]);
  }
  ox /= ring.length;
  oz /= ring.length;
  const m = ring.length;
  const vertices = new Float32Array(8 * (m + 1));
  const put = (k: number, x: number, y: number, z: number) => {
    vertices.set([x, y, z, 0, 1, 0, 0, 0], 8 * k);
  };
  put(0, ox, low, oz);
  ring.forEach((p, k) => put(k + 1, p[0], p[1], p[2]));
  // The ring runs counter-clockwise in (x, z), which seen from +y is clockwise: each fan
  // triangle takes its two ring points in reverse to face up.
  const indices = new Uint32Array(3 * m);
  for (let k = 0; k < m; k++) {
    indices[3 * k] = 0;
    indices[3 * k + 1] = 1 + ((k + 1) % m);
    indices[3 * k + 2] = 1 + k;
  }
  return { vertices, indices };
}

/**
 * The convex hull of points in plan (x, z), counter-clockwise in (x, z), without collinear
 * points (Andrew's monotone chain); y rides along.
 */
function convexHull(points: [number, number, number][]): [number, number, number][] {
  const p = points.slice().sort((a, b) => a[0] - b[0] || a[2] - b[2]);
  if (p.length < 3) return p;
  const cross = (o: number[], a: number[], b: number[]) => (a[0] - o[0]) * (b[2] - o[2]) - (a[2] - o[2]) * (b[0] - o[0]);
  const lower: [number, number, number][] = [];
  for (const q of p) {
    while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) lower.pop();
    lower.push(q);
  }
  const upper: [number, number, number][] = [];
  for (let i = p.length - 1; i >= 0; i--) {
    const q = p[i];
    while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) upper.pop();
    upper.push(q);
  }
  return lower.slice(0, -1).concat(upper.slice(0, -1));
}
