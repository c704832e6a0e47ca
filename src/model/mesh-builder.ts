/**
 * The mesh builder, the last step of reading an OBJ: the faces `obj-builder.ts` kept become
 * distinct interleaved vertices and triangle indices, range by range, with normals smoothed
 * where the file gave none.
 */
import type { Growable } from './obj-builder.ts';
import type { NameTable } from './name-table.ts';
import type { MeshData } from './mesh-data.ts';

/**
 * The ranges: the faces of one group name under one material, the unit of output and
 * smoothing. Names and materials are numbered (a name's number is its order of first
 * appearance); per range, `ranges` holds its name's number, its material's (-1 for none), and 1
 * where some corner lacks a normal, so the range's normals are smoothed.
 */
export interface RangeTable {
  names: NameTable;
  materials: readonly string[];
  ranges: Int32Array;
  count: number;
}

/**
 * Ear clipping is quadratic in a face's corners, so the corner tests it may make in one file
 * are bounded: 2²⁴ plus 256 per corner of the file (about 0.1 s, and 1.3 µs per corner, here).
 * That clips a concave face of 4 000 corners whole, and thousands of faces of a few hundred.
 * Once it is spent, concave faces are fanned as convex ones are, so a file of huge concave
 * faces still reads in time linear in its size instead of stalling for minutes
 * (docs/models.md, "Polygons").
 */
const EAR_WORK_BASE = 1 << 24;
const EAR_WORK_PER_CORNER = 256;

/** Faces the builder writes between chances to pause (see {@link buildMeshSteps}). */
export const FACES_PER_STEP = 8192;

/**
 * Builds the mesh, yielding after every {@link FACES_PER_STEP} faces or so, so that a reader on
 * the page's thread can pause there; run to its end it returns the mesh. `faces` holds first
 * corner, corner count and range id per face; `corners` holds position, uv and normal indices
 * (-1 when absent) per corner; `order` lists range ids in output order.
 */
export function buildMeshSteps(
  file: string,
  positions: Growable<Float32Array>,
  uvs: Growable<Float32Array>,
  normals: Growable<Float32Array>,
  corners: Growable<Int32Array>,
  faces: Growable<Int32Array>,
  ranges: RangeTable,
  order: Int32Array,
): Generator<void, MeshData, void> {
  return new MeshBuilder(positions, uvs, normals, corners, faces).write(file, ranges, order);
}

/**
 * Within a range a corner reuses the vertex of an earlier corner with the same position, uv and
 * normal indices (found through a hash table keyed on them), so a shared vertex is stored, and
 * shaded, once. A corner whose normal comes from its own face (a zero-length or non-finite `vn`,
 * or smoothed normals that cancel out) gets a vertex of its own: the same indices then mean a
 * different normal on each face. A later range reuses an earlier range's vertex only where it is
 * the same vertex (same indices and the same normal): ranges' normals are smoothed apart, so they
 * often differ, but a file of many parts on shared vertices with given normals stores each once.
 */
class MeshBuilder {
  private readonly pos: Float32Array;
  private readonly uv: Float32Array;
  private readonly nrm: Float32Array;
  private readonly corners: Int32Array;
  private readonly faces: Int32Array;
  private readonly faceCount: number;
  /** Per position: the summed area vectors of the current range's faces using it. */
  private readonly acc: Float64Array;
  private out: Float32Array;
  private vertexCount = 0;
  private readonly indices: Uint32Array;
  private indexCount = 0;
  /** Per vertex: the indices it was made from (position, uv, normal); -1 for one never shared. */
  private keys: Int32Array;
  /** Vertices `out` and `keys` have room for; at most one per corner. */
  private capacity: number;
  private readonly cornerCount: number;
  /**
   * Open addressing with linear probing; a slot holds a vertex id or -1, and each distinct
   * (position, uv, normal) at most once: the latest vertex made from it.
   */
  private table: Int32Array;
  private mask: number;
  /** Vertices below this id belong to earlier ranges and are never reused. */
  private rangeFirstVertex = 0;
  /** The vertex of each corner of the face being written. */
  private faceVerts = new Int32Array(16);
  /** The corners of a face being clipped, in its own plane, and the ring of those not yet clipped. */
  private pu = new Float64Array(16);
  private pv = new Float64Array(16);
  private ringNext = new Int32Array(16);
  private ringPrev = new Int32Array(16);
  /** Corner tests ear clipping may still make in this file. */
  private earWork: number;
  /** Current range's bounds: min x y z, max x y z. */
  private readonly box = new Float64Array(6);
  // Normal of the face being written: unit length, or (0, 1, 0) when the face is degenerate.
  private fx = 0;
  private fy = 1;
  private fz = 0;

  constructor(
    pos: Growable<Float32Array>,
    uv: Growable<Float32Array>,
    nrm: Growable<Float32Array>,
    corners: Growable<Int32Array>,
    faces: Growable<Int32Array>,
  ) {
    this.pos = pos.data;
    this.uv = uv.data;
    this.nrm = nrm.data;
    this.corners = corners.data;
    this.faces = faces.data;
    this.faceCount = faces.length / 3;
    this.acc = new Float64Array(pos.length);
    const cornerCount = corners.length / 3;
    let tris = 0;
    for (let f = 0; f < this.faceCount; f++) tris += this.faces[3 * f + 1] - 2;
    this.indices = new Uint32Array(3 * tris);
    // At most one vertex per corner, but most files share: room for about one per position to
    // start with, grown as needed. Allocated at one per corner, a file of a few shared vertices
    // and many faces made tens of megabytes it never used, and the collections they caused
    // cost more than the reading.
    this.cornerCount = cornerCount;
    this.earWork = EAR_WORK_BASE + EAR_WORK_PER_CORNER * cornerCount;
    this.capacity = Math.min(cornerCount, Math.ceil(1.25 * (pos.length / 3)) + 1024);
    this.out = new Float32Array(8 * this.capacity);
    this.keys = new Int32Array(3 * this.capacity);
    this.table = new Int32Array(0);
    this.mask = 0;
    this.rehash();
  }

  *write(file: string, ranges: RangeTable, order: Int32Array): Generator<void, MeshData, void> {
    const faces = this.faces;
    const faceCount = this.faceCount;
    const rangeCount = ranges.count;
    const table = ranges.ranges;
    // Bucket faces by range, stably, so file order is kept within each range.
    const start = new Int32Array(rangeCount + 1);
    for (let f = 0; f < faceCount; f++) start[faces[3 * f + 2] + 1]++;
    for (let r = 0; r < rangeCount; r++) start[r + 1] += start[r];
    const byRange = new Int32Array(faceCount);
    const fill = start.slice(0, rangeCount);
    for (let f = 0; f < faceCount; f++) byRange[fill[faces[3 * f + 2]]++] = f;
    yield;

    // Per output range: name, material, first index, index count.
    const groups = new Int32Array(4 * rangeCount);
    let groupCount = 0;
    const names = ranges.names.names;
    // Per name: min x y z, max x y z of its ranges, NaN for a name without faces (the first
    // range's box is taken whole: no comparison with NaN holds). Single floats hold the
    // positions' own values exactly.
    const nameBoxes = new Float32Array(6 * names.length).fill(NaN);
    const all = new Float64Array([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity]);
    const box = this.box;
    // Faces written since the last pause, counting the smoothing passes.
    let work = 0;
    for (let i = 0; i < order.length; i++) {
      const r = order[i];
      const f0 = start[r];
      const f1 = start[r + 1];
      if (f0 === f1) continue;
      if (work >= FACES_PER_STEP) {
        work = 0;
        yield;
      }
      const smooth = table[3 * r + 2] !== 0;
      if (smooth) for (let k = f0; k < f1; k++) this.sums(byRange[k], true);
      box[0] = box[1] = box[2] = Infinity;
      box[3] = box[4] = box[5] = -Infinity;
      this.rangeFirstVertex = this.vertexCount;
      const first = this.indexCount;
      // A range of many faces pauses inside; its smoothing sums are all made by then.
      for (let k = f0; k < f1; k++) {
        this.writeFace(byRange[k]);
        if (++work >= FACES_PER_STEP) {
          work = 0;
          yield;
        }
      }
      // Clear only what this range touched, so many ranges stay linear in total.
      if (smooth) for (let k = f0; k < f1; k++) this.sums(byRange[k], false);
      const name = table[3 * r];
      const o = 4 * groupCount++;
      groups[o] = name;
      groups[o + 1] = table[3 * r + 1];
      groups[o + 2] = first;
      groups[o + 3] = this.indexCount - first;
      const nb = 6 * name;
      for (let j = 0; j < 3; j++) {
        if (!(box[j] >= nameBoxes[nb + j])) nameBoxes[nb + j] = box[j];
        if (!(box[j + 3] <= nameBoxes[nb + j + 3])) nameBoxes[nb + j + 3] = box[j + 3];
        if (box[j] < all[j]) all[j] = box[j];
        if (box[j + 3] > all[j + 3]) all[j + 3] = box[j + 3];
      }
    }

    const n = this.vertexCount;
    return {
      name: file,
      // Whole when every corner made a vertex (no copy of what may be tens of megabytes).
      vertices: 8 * n === this.out.length ? this.out : this.out.slice(0, 8 * n),
      vertexCount: n,
      // 16-bit whenever the vertices allow: half the memory for the same draw.
      indices: n <= 0x10000 ? Uint16Array.from(this.indices) : this.indices,
      names,
      materials: ranges.materials.slice(),
      groups: groupCount === rangeCount ? groups : groups.slice(0, 4 * groupCount),
      nameBoxes,
      bounds: all,
    };
  }

  /**
   * Walks face f's fan, its triangles (1 2 3) (1 3 4) … With `folds` false, sets fx fy fz to the
   * face's area vector: the triangles' cross products summed, which is twice the polygon's
   * area, so larger faces weigh more when smoothing. With `folds` true, says whether some
   * triangle turns against the face's unit normal, already in fx fy fz, by more than rounding
   * (a sine of 10⁻⁶, so a triangle of no area, corners in a straight run, does not count); where
   * none does, the triangles lie side by side around the first corner and tile the face.
   */
  private fan(f: number, folds: boolean): boolean {
    const pos = this.pos;
    const corners = this.corners;
    const c0 = this.faces[3 * f];
    const n = this.faces[3 * f + 1];
    let nx = 0;
    let ny = 0;
    let nz = 0;
    const p0 = 3 * corners[3 * c0];
    const x0 = pos[p0];
    const y0 = pos[p0 + 1];
    const z0 = pos[p0 + 2];
    let pb = 3 * corners[3 * c0 + 3];
    let bx = pos[pb] - x0;
    let by = pos[pb + 1] - y0;
    let bz = pos[pb + 2] - z0;
    for (let i = 2; i < n; i++) {
      const ax = bx;
      const ay = by;
      const az = bz;
      pb = 3 * corners[3 * (c0 + i)];
      bx = pos[pb] - x0;
      by = pos[pb + 1] - y0;
      bz = pos[pb + 2] - z0;
      const cx = ay * bz - az * by;
      const cy = az * bx - ax * bz;
      const cz = ax * by - ay * bx;
      if (folds) {
        const turn = cx * this.fx + cy * this.fy + cz * this.fz;
        if (turn < 0 && turn * turn > 1e-12 * (ax * ax + ay * ay + az * az) * (bx * bx + by * by + bz * bz)) return true;
      } else {
        nx += cx;
        ny += cy;
        nz += cz;
      }
    }
    if (!folds) {
      this.fx = nx;
      this.fy = ny;
      this.fz = nz;
    }
    return false;
  }

  /**
   * Adds face f's area vector to the sums of the positions it uses (`add`), or zeroes those
   * sums again for the next range (not `add`).
   */
  private sums(f: number, add: boolean): void {
    if (add) this.fan(f, false);
    const acc = this.acc;
    const corners = this.corners;
    const c0 = this.faces[3 * f];
    const n = this.faces[3 * f + 1];
    for (let i = 0; i < n; i++) {
      const p = 3 * corners[3 * (c0 + i)];
      if (add) {
        acc[p] += this.fx;
        acc[p + 1] += this.fy;
        acc[p + 2] += this.fz;
      } else {
        acc[p] = acc[p + 1] = acc[p + 2] = 0;
      }
    }
  }

  /** Writes face f's triangles as indices: its fan where that tiles it, else its ears. */
  private writeFace(f: number): void {
    this.fan(f, false);
    const l = Math.sqrt(this.fx * this.fx + this.fy * this.fy + this.fz * this.fz);
    if (l > 0 && Number.isFinite(l)) {
      this.fx /= l;
      this.fy /= l;
      this.fz /= l;
    } else {
      this.fx = 0;
      this.fy = 1;
      this.fz = 0;
    }
    const c0 = this.faces[3 * f];
    const n = this.faces[3 * f + 1];
    if (this.faceVerts.length < n) this.faceVerts = new Int32Array(Math.max(n, 2 * this.faceVerts.length));
    const fv = this.faceVerts;
    for (let i = 0; i < n; i++) fv[i] = this.vertexFor(c0 + i);
    // A face whose fan (1 2 3) (1 3 4) … turns the face's way throughout is that fan: every
    // convex face (every triangle, nearly every quad), and a concave one whose first corner
    // sees all the others. Otherwise the fan would fold back and cover ground outside the face,
    // so its ears are clipped instead.
    if (n > 3 && l > 0 && Number.isFinite(l) && this.fan(f, true)) {
      this.project(c0, n);
      this.clipEars(n);
      return;
    }
    const idx = this.indices;
    let o = this.indexCount;
    for (let i = 1; i + 1 < n; i++) {
      idx[o] = fv[0];
      idx[o + 1] = fv[i];
      idx[o + 2] = fv[i + 1];
      o += 3;
    }
    this.indexCount = o;
  }

  /**
   * Puts the face's corners into its own plane in `pu`/`pv`: the axis its normal leans on most
   * is dropped, and the rest turned so the face runs counter-clockwise.
   */
  private project(c0: number, n: number): void {
    if (this.pu.length < n) {
      const m = Math.max(n, 2 * this.pu.length);
      this.pu = new Float64Array(m);
      this.pv = new Float64Array(m);
      this.ringNext = new Int32Array(m);
      this.ringPrev = new Int32Array(m);
    }
    const ax = Math.abs(this.fx);
    const ay = Math.abs(this.fy);
    const az = Math.abs(this.fz);
    // (u, v) = (x, y) under a normal along z, (y, z) along x, (z, x) along y: each pair runs
    // counter-clockwise about the positive axis; u's sign turns with the normal's.
    const axis = az >= ax && az >= ay ? 2 : ax >= ay ? 0 : 1;
    const su = (axis === 2 ? this.fz : axis === 0 ? this.fx : this.fy) < 0 ? -1 : 1;
    const iu = axis === 2 ? 0 : axis === 0 ? 1 : 2;
    const iv = axis === 2 ? 1 : axis === 0 ? 2 : 0;
    const pos = this.pos;
    const corners = this.corners;
    const pu = this.pu;
    const pv = this.pv;
    for (let i = 0; i < n; i++) {
      const p = 3 * corners[3 * (c0 + i)];
      pu[i] = su * pos[p + iu];
      pv[i] = pos[p + iv];
    }
  }

  /**
   * Triangulates the face `project` put in `pu`/`pv` (its vertices in
   * `faceVerts`) by clipping ears: a corner that turns counter-clockwise and whose triangle
   * holds no other corner of what is left becomes a triangle and leaves the ring. The
   * triangles keep the face's winding, and there are n − 2 of them whatever the face: where
   * no ear is left (a face that crosses itself, or all in a line) the next corner is clipped
   * anyway, and once the file's budget of corner tests is spent the rest is fanned.
   */
  private clipEars(n: number): void {
    const pu = this.pu;
    const pv = this.pv;
    const next = this.ringNext;
    const prev = this.ringPrev;
    const fv = this.faceVerts;
    const idx = this.indices;
    let o = this.indexCount;
    for (let i = 0; i < n; i++) {
      next[i] = i + 1 === n ? 0 : i + 1;
      prev[i] = i === 0 ? n - 1 : i - 1;
    }
    let left = n;
    let b = 0;
    let miss = 0;
    let work = this.earWork;
    // Every corner looked at counts against the budget, ear or not: a ring walked round and
    // round between ears costs as much as the tests inside a candidate's triangle.
    while (left > 3 && work > 0) {
      work--;
      const a = prev[b];
      const c = next[b];
      let ear = miss >= left;
      if (!ear && (pu[b] - pu[a]) * (pv[c] - pv[b]) - (pv[b] - pv[a]) * (pu[c] - pu[b]) > 0) {
        ear = true;
        for (let p = next[c]; p !== a; p = next[p]) {
          work--;
          const u = pu[p];
          const v = pv[p];
          // A corner on one of the triangle's own points (a seam cut to a hole) does not block it.
          if ((u === pu[a] && v === pv[a]) || (u === pu[b] && v === pv[b]) || (u === pu[c] && v === pv[c])) continue;
          if (
            (pu[b] - pu[a]) * (v - pv[a]) - (pv[b] - pv[a]) * (u - pu[a]) >= 0 &&
            (pu[c] - pu[b]) * (v - pv[b]) - (pv[c] - pv[b]) * (u - pu[b]) >= 0 &&
            (pu[a] - pu[c]) * (v - pv[c]) - (pv[a] - pv[c]) * (u - pu[c]) >= 0
          ) {
            ear = false;
            break;
          }
        }
      }
      if (ear) {
        idx[o] = fv[a];
        idx[o + 1] = fv[b];
        idx[o + 2] = fv[c];
        o += 3;
        next[a] = c;
        prev[c] = a;
        left--;
        miss = 0;
      } else {
        miss++;
      }
      b = c;
    }
    this.earWork = work;
    // The last triangle, or the fan of what is left.
    const first = prev[b];
    for (let p = b; next[p] !== first; p = next[p]) {
      idx[o] = fv[first];
      idx[o + 1] = fv[p];
      idx[o + 2] = fv[next[p]];
      o += 3;
    }
    this.indexCount = o;
  }

  /** The vertex for corner c of the face being written: an earlier one of the range, or a new one. */
  private vertexFor(c: number): number {
    const corners = this.corners;
    const p = corners[3 * c];
    const t = corners[3 * c + 1];
    const q = corners[3 * c + 2];
    let ux = this.fx;
    let uy = this.fy;
    let uz = this.fz;
    let shared = false;
    if (q >= 0) {
      const nrm = this.nrm;
      const e = 3 * q;
      // A zero-length or non-finite vn was stored as 0,0,0; the face normal stands in for it.
      if (nrm[e] !== 0 || nrm[e + 1] !== 0 || nrm[e + 2] !== 0) {
        ux = nrm[e];
        uy = nrm[e + 1];
        uz = nrm[e + 2];
        shared = true;
      }
    } else {
      const acc = this.acc;
      const sx = acc[3 * p];
      const sy = acc[3 * p + 1];
      const sz = acc[3 * p + 2];
      const l = Math.sqrt(sx * sx + sy * sy + sz * sz);
      // Opposite faces can cancel to zero; the face's own normal is the best guess then.
      if (l > 0 && Number.isFinite(l)) {
        ux = sx / l;
        uy = sy / l;
        uz = sz / l;
        shared = true;
      }
    }
    let slot = -1;
    if (shared) {
      const keys = this.keys;
      const table = this.table;
      slot = this.hash(p, t, q);
      for (let v = table[slot]; v >= 0; v = table[slot]) {
        if (keys[3 * v] === p && keys[3 * v + 1] === t && keys[3 * v + 2] === q) {
          if (v >= this.rangeFirstVertex) return v;
          // An earlier range's vertex: the same position and uv, so it is this corner's vertex
          // too where its normal is the same (an explicit vn, or smoothing that came out alike).
          // Otherwise the new vertex takes its slot and the old one is never found again: kept,
          // every range on the same indices would lengthen one probe chain (many one-face
          // groups on the same vertices), and the time would grow as its square.
          const n = 8 * v + 3;
          const out = this.out;
          if (out[n] === Math.fround(ux) && out[n + 1] === Math.fround(uy) && out[n + 2] === Math.fround(uz)) {
            this.grow(p);
            return v;
          }
          break;
        }
        slot = (slot + 1) & this.mask;
      }
    }
    if (this.vertexCount === this.capacity) {
      this.enlarge();
      // The table was made again: find the new vertex's slot in it.
      if (slot >= 0) {
        slot = this.hash(p, t, q);
        while (this.table[slot] >= 0) slot = (slot + 1) & this.mask;
      }
    }
    const v = this.vertexCount++;
    this.keys[3 * v] = slot >= 0 ? p : -1;
    this.keys[3 * v + 1] = t;
    this.keys[3 * v + 2] = q;
    if (slot >= 0) this.table[slot] = v;
    const pos = this.pos;
    const out = this.out;
    const o = 8 * v;
    out[o] = pos[3 * p];
    out[o + 1] = pos[3 * p + 1];
    out[o + 2] = pos[3 * p + 2];
    this.grow(p);
    out[o + 3] = ux;
    out[o + 4] = uy;
    out[o + 5] = uz;
    if (t >= 0) {
      out[o + 6] = this.uv[2 * t];
      out[o + 7] = this.uv[2 * t + 1];
    }
    return v;
  }

  /** The first slot to probe for the indices (p, t, q). */
  private hash(p: number, t: number, q: number): number {
    let h = Math.imul(p, 0x9e3779b1) ^ Math.imul(t + 2, 0x85ebca77) ^ Math.imul(q + 2, 0xc2b2ae3d);
    h ^= h >>> 16;
    h = Math.imul(h, 0x7feb352d);
    h ^= h >>> 15;
    return h & this.mask;
  }

  /** Twice the room for vertices (never more than one per corner), and the table to match. */
  private enlarge(): void {
    this.capacity = Math.min(this.cornerCount, 2 * this.capacity);
    const out = new Float32Array(8 * this.capacity);
    out.set(this.out);
    this.out = out;
    const keys = new Int32Array(3 * this.capacity);
    keys.set(this.keys);
    this.keys = keys;
    this.rehash();
  }

  /**
   * Makes the table at most half full for {@link capacity} vertices and enters the vertices made
   * so far, the latest of each indices winning, as they did when they were made.
   */
  private rehash(): void {
    let size = 16;
    while (size < 2 * this.capacity) size *= 2;
    const table = (this.table = new Int32Array(size).fill(-1));
    this.mask = size - 1;
    const keys = this.keys;
    for (let v = 0; v < this.vertexCount; v++) {
      const p = keys[3 * v];
      if (p < 0) continue;
      let slot = this.hash(p, keys[3 * v + 1], keys[3 * v + 2]);
      for (let u = table[slot]; u >= 0; u = table[slot]) {
        if (keys[3 * u] === p && keys[3 * u + 1] === keys[3 * v + 1] && keys[3 * u + 2] === keys[3 * v + 2]) break;
        slot = (slot + 1) & this.mask;
      }
      table[slot] = v;
    }
  }

  /** Widens the current range's box to position p. */
  private grow(p: number): void {
    const pos = this.pos;
    const box = this.box;
    const x = pos[3 * p];
    const y = pos[3 * p + 1];
    const z = pos[3 * p + 2];
    if (x < box[0]) box[0] = x;
    if (y < box[1]) box[1] = y;
    if (z < box[2]) box[2] = z;
    if (x > box[3]) box[3] = x;
    if (y > box[4]) box[4] = y;
    if (z > box[5]) box[5] = z;
  }
}
