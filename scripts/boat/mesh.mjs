/**
 * The generator's mesh: positions P, texture coordinates T, per-vertex normals N (one index per
 * vertex) and polygon faces F, plus the two ways meshes are put together (grids and merges).
 */
import { add, cross, dot, mul, sub, unit } from './vec.mjs';

/** The faces with each one's winding turned around. */
const reversedFaces = (faces) => faces.map((f) => f.slice().reverse());

export class Mesh {
  constructor(name) {
    this.name = name;
    this.P = [];
    this.T = [];
    this.N = null;
    this.F = [];
  }
  v(p, t = [0, 0]) {
    this.P.push(p);
    this.T.push(t);
    return this.P.length - 1;
  }
  /** A polygon; repeated (collapsed) indices are removed, fewer than 3 left means no face. */
  face(...idx) {
    const out = [];
    for (const i of idx) if (!out.includes(i)) out.push(i);
    if (out.length >= 3) this.F.push(out);
  }
  faceNormal(f) {
    // Newell's method: robust for non-planar quads; length = 2 × area.
    let n = [0, 0, 0];
    for (let k = 0; k < f.length; k++) {
      const a = this.P[f[k]];
      const b = this.P[f[(k + 1) % f.length]];
      n = add(n, [(a[1] - b[1]) * (a[2] + b[2]), (a[2] - b[2]) * (a[0] + b[0]), (a[0] - b[0]) * (a[1] + b[1])]);
    }
    return n;
  }
  /** Smooth area-weighted vertex normals over the faces sharing each vertex index. */
  computeNormals() {
    const acc = this.P.map(() => [0, 0, 0]);
    for (const f of this.F) {
      const n = this.faceNormal(f);
      for (const i of f) acc[i] = add(acc[i], n);
    }
    this.N = acc.map(unit);
    return this;
  }
  centroid() {
    let c = [0, 0, 0];
    for (const p of this.P) c = add(c, p);
    return mul(c, 1 / this.P.length);
  }
  signedVolume() {
    const c = this.centroid();
    let vol = 0;
    for (const f of this.F) {
      const a = sub(this.P[f[0]], c);
      for (let k = 1; k + 1 < f.length; k++) vol += dot(a, cross(sub(this.P[f[k]], c), sub(this.P[f[k + 1]], c))) / 6;
    }
    return vol;
  }
  /** Turns every face's winding around (normals are left as they are). */
  flipFaces() {
    this.F = reversedFaces(this.F);
    return this;
  }
  /** For (nearly) closed parts: make the winding face outward, then smooth normals. */
  closed() {
    if (this.signedVolume() < 0) this.flipFaces();
    return this.computeNormals();
  }
  /** The same surface seen from the other side: same positions and uvs, flipped normals and winding. */
  flipped(name) {
    const m = new Mesh(name);
    m.P = this.P;
    m.T = this.T;
    m.N = this.N.map((n) => mul(n, -1));
    m.F = reversedFaces(this.F);
    return m;
  }
  transformed(fp, fn) {
    const m = new Mesh(this.name);
    m.P = this.P.map(fp);
    m.T = this.T;
    m.N = this.N.map((n) => unit(fn(n)));
    m.F = this.F.map((f) => f.slice());
    return m;
  }
}

/** Grid faces between rows of indices (each row an array); wrap joins the last column to the first. */
export function gridFaces(m, rows, wrap) {
  for (let r = 0; r + 1 < rows.length; r++) {
    const a = rows[r];
    const b = rows[r + 1];
    const n = wrap ? a.length : a.length - 1;
    for (let k = 0; k < n; k++) {
      const k1 = (k + 1) % a.length;
      m.face(a[k], a[k1], b[k1], b[k]);
    }
  }
}

/** Concatenate meshes that already have normals. */
export function merge(name, parts) {
  const m = new Mesh(name);
  m.N = [];
  for (const p of parts) {
    const base = m.P.length;
    m.P.push(...p.P);
    m.T.push(...p.T);
    m.N.push(...p.N);
    for (const f of p.F) m.F.push(f.map((i) => i + base));
  }
  return m;
}
