#!/usr/bin/env node
/**
 * make-boat.mjs — writes public/models/boat.obj, the Wakefield motor boat.
 *
 *   node scripts/make-boat.mjs            (from the repository root; Node 20, no dependencies)
 *
 * A ~4.6 m open runabout/skiff: V-bottom hull with a soft (rounded) chine, flared topsides, a
 * sheer that rises to a raked, pointed bow, a raked flat transom with an outboard motor hung on
 * it, a gunwale rub rail, two thwarts, a sole (floor) and a depth-only clip plane over the deck
 * opening. Everything is procedural and deterministic (no randomness, fixed iteration order),
 * so the same file comes out on every run.
 *
 * Frame (metres, right-handed, y up): bow toward -z, transom at +z, starboard +x, port -x,
 * origin amidships on the design waterline (y = 0).
 *
 * Groups, in file order: outer_hull, inner_hull, trim, motor, tiller, propeller, clip_plane.
 * Renderer conventions the geometry is built for:
 *  - motor and tiller steer about the vertical axis x = centre of the motor bbox in x (0),
 *    z = motor bbox min z (the clamp bracket's face on the transom);
 *  - the propeller spins about the z-parallel axis through the centre of its bbox in x and y,
 *    which is built to be exactly the hub axis (see buildPropeller: the blade tips are squared
 *    so the three-blade outline has a centred bounding box).
 *
 * After writing, the script parses its own output back and checks it (winding vs normals,
 * outward hull normals, hull closure, dimensions, pivots) and prints a report; it exits with a
 * non-zero status if a check fails.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const OUT = resolve(ROOT, 'public/models/boat.obj');

// ---------------------------------------------------------------------------------------------
// small vector helpers
// ---------------------------------------------------------------------------------------------
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const mul = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const len = (a) => Math.hypot(a[0], a[1], a[2]);
const unit = (a) => {
  const l = len(a);
  return l > 0 ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, 0];
};
const lerp = (a, b, t) => a + (b - a) * t;
const lerp2 = (a, b, t) => [lerp(a[0], b[0], t), lerp(a[1], b[1], t)];
const clamp = (x, a, b) => Math.min(b, Math.max(a, x));
const smoothstep = (a, b, x) => {
  const t = clamp((x - a) / (b - a), 0, 1);
  return t * t * (3 - 2 * t);
};
const DEG = Math.PI / 180;
const spow = (x, e) => Math.sign(x) * Math.abs(x) ** e; // signed power

/** Monotone cubic (Fritsch–Carlson) interpolation through (xs, ys). */
function pchip(xs, ys) {
  const n = xs.length;
  const d = [];
  for (let i = 0; i < n - 1; i++) d.push((ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]));
  const m = new Array(n);
  m[0] = d[0];
  m[n - 1] = d[n - 2];
  for (let i = 1; i < n - 1; i++) m[i] = d[i - 1] * d[i] <= 0 ? 0 : (d[i - 1] + d[i]) / 2;
  for (let i = 0; i < n - 1; i++) {
    if (d[i] === 0) {
      m[i] = m[i + 1] = 0;
      continue;
    }
    const a = m[i] / d[i];
    const b = m[i + 1] / d[i];
    const h = a * a + b * b;
    if (h > 9) {
      const t = 3 / Math.sqrt(h);
      m[i] = t * a * d[i];
      m[i + 1] = t * b * d[i];
    }
  }
  return (x) => {
    if (x <= xs[0]) return ys[0];
    if (x >= xs[n - 1]) return ys[n - 1];
    let i = 0;
    while (x > xs[i + 1]) i++;
    const h = xs[i + 1] - xs[i];
    const t = (x - xs[i]) / h;
    const t2 = t * t;
    const t3 = t2 * t;
    return (
      (2 * t3 - 3 * t2 + 1) * ys[i] +
      (t3 - 2 * t2 + t) * h * m[i] +
      (-2 * t3 + 3 * t2) * ys[i + 1] +
      (t3 - t2) * h * m[i + 1]
    );
  };
}

// ---------------------------------------------------------------------------------------------
// Mesh: positions P, texture coordinates T, per-vertex normals N (one index per vertex), faces F
// ---------------------------------------------------------------------------------------------
class Mesh {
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
  reverse() {
    this.F = this.F.map((f) => f.slice().reverse());
    if (this.N) this.N = this.N.map((n) => mul(n, -1));
    return this;
  }
  /** For (nearly) closed parts: make the winding face outward, then smooth normals. */
  closed() {
    if (this.signedVolume() < 0) this.F = this.F.map((f) => f.slice().reverse());
    return this.computeNormals();
  }
  /** The same surface seen from the other side: same positions and uvs, flipped normals and winding. */
  flipped(name) {
    const m = new Mesh(name);
    m.P = this.P;
    m.T = this.T;
    m.N = this.N.map((n) => mul(n, -1));
    m.F = this.F.map((f) => f.slice().reverse());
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
function gridFaces(m, rows, wrap) {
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

/** Six quads of a hexahedron, each with its own vertices (flat faces, hard edges). */
function box8(m, c) {
  // c[i] for i = x + 2y + 4z bits (0 = low, 1 = high)
  const quads = [
    [0, 4, 6, 2], // -x
    [1, 3, 7, 5], // +x
    [0, 1, 5, 4], // -y
    [2, 6, 7, 3], // +y
    [0, 2, 3, 1], // -z
    [4, 5, 7, 6], // +z
  ];
  for (const q of quads) {
    const uv = [[0, 0], [1, 0], [1, 1], [0, 1]];
    const idx = q.map((ci, k) => m.v(c[ci], uv[k]));
    m.face(...idx);
  }
}
function boxMesh(name, lo, hi) {
  const m = new Mesh(name);
  const c = [];
  for (let i = 0; i < 8; i++) c.push([i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]]);
  box8(m, c);
  return m.closed();
}

/**
 * Surface of revolution about the axis origin + t·dir. profile: [[t, r], ...]; r = 0 at either
 * end makes a pole. ref: a direction perpendicular to dir where the seam sits.
 */
function revolve(name, origin, dir, ref, profile, nSeg) {
  const m = new Mesh(name);
  const a = unit(dir);
  const u = unit(ref);
  const w = cross(a, u);
  const tMax = profile[profile.length - 1][0] - profile[0][0];
  const rows = profile.map(([t, r]) => {
    const c = add(origin, mul(a, t));
    const v = (t - profile[0][0]) / tMax;
    if (r === 0) {
      const i = m.v(c, [0.5, v]);
      return new Array(nSeg).fill(i);
    }
    const row = [];
    for (let k = 0; k < nSeg; k++) {
      const ph = (2 * Math.PI * k) / nSeg;
      row.push(m.v(add(c, add(mul(u, r * Math.cos(ph)), mul(w, r * Math.sin(ph)))), [k / nSeg, v]));
    }
    return row;
  });
  gridFaces(m, rows, true);
  return m.closed();
}

/**
 * A vertical loft of horizontal egg-shaped superellipse sections (x = 0 centred), top to bottom.
 * level: {y, cz, hx, hzF (half-length forward), hzA (half-length aft), n (superellipse exponent)}.
 * Both ends get flat caps (own vertices, hard edge).
 */
function loft(name, levels, nSeg) {
  const m = new Mesh(name);
  const ring = (L) => {
    const pts = [];
    for (let k = 0; k < nSeg; k++) {
      const ph = (2 * Math.PI * k) / nSeg;
      const c = Math.cos(ph);
      const s = Math.sin(ph);
      const hz = s >= 0 ? L.hzA : L.hzF;
      pts.push([L.hx * spow(c, 2 / L.n), L.y, L.cz + hz * spow(s, 2 / L.n)]);
    }
    return pts;
  };
  const side = new Mesh(name);
  const rows = levels.map((L, li) => ring(L).map((p, k) => side.v(p, [k / nSeg, li / (levels.length - 1)])));
  gridFaces(side, rows, true);
  // orient the side outward: the first level is the top, so check one face against its centre
  const f0 = side.F[0];
  const n0 = side.faceNormal(f0);
  const radial = sub(side.P[f0[0]], [0, side.P[f0[0]][1], levels[0].cz]);
  if (dot(n0, radial) < 0) side.F = side.F.map((f) => f.slice().reverse());
  side.computeNormals();
  const caps = new Mesh(name);
  for (const [L, up] of [[levels[0], 1], [levels[levels.length - 1], -1]]) {
    const pts = ring(L);
    const c = caps.v([0, L.y, L.cz], [0.5, 0.5]);
    const idx = pts.map((p) => caps.v(p, [0.5 + p[0], 0.5 + p[2] - L.cz]));
    for (let k = 0; k < nSeg; k++) {
      const a = idx[k];
      const b = idx[(k + 1) % nSeg];
      const n = cross(sub(caps.P[a], caps.P[c]), sub(caps.P[b], caps.P[c]));
      if (n[1] * up > 0) caps.face(c, a, b);
      else caps.face(c, b, a);
    }
  }
  caps.computeNormals();
  return merge(name, [side, caps]);
}

/** Concatenate meshes that already have normals. */
function merge(name, parts) {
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

/**
 * Superellipsoid centred at c with semi-axes (a, b, c) in (x, y, z), exponents e1 (latitude)
 * and e2 (longitude); optional taper(yRel) scales x. Poles at top and bottom.
 */
function superellipsoid(name, ctr, ax, e1, e2, nLat, nLon, taper = () => 1) {
  const m = new Mesh(name);
  const rows = [];
  for (let i = 0; i <= nLat; i++) {
    const th = -Math.PI / 2 + (Math.PI * i) / nLat;
    const yRel = spow(Math.sin(th), e1);
    const cr = spow(Math.cos(th), e1);
    if (i === 0 || i === nLat) {
      const idx = m.v([ctr[0], ctr[1] + ax[1] * Math.sign(yRel), ctr[2]], [0.5, i / nLat]);
      rows.push(new Array(nLon).fill(idx));
      continue;
    }
    const row = [];
    for (let k = 0; k < nLon; k++) {
      const ph = (2 * Math.PI * k) / nLon;
      const x = ax[0] * cr * spow(Math.cos(ph), e2) * taper(yRel);
      const z = ax[2] * cr * spow(Math.sin(ph), e2);
      row.push(m.v([ctr[0] + x, ctr[1] + ax[1] * yRel, ctr[2] + z], [k / nLon, i / nLat]));
    }
    rows.push(row);
  }
  gridFaces(m, rows, true);
  return m.closed();
}

// ---------------------------------------------------------------------------------------------
// Hull lines
// ---------------------------------------------------------------------------------------------
const LOA = 4.6;
const Z_BOW = -2.3;
const N_ST = 40; // stations (intervals) along the length
const M_GIRTH = 10; // intervals around each half-section (20 around the whole section)
const KEEL_Y = -0.3; // draft 0.30 m
const TRANSOM_RAKE = 12 * DEG; // top of the transom leans aft, as on real outboard transoms
const TAN_RAKE = Math.tan(TRANSOM_RAKE);
const FOREFOOT_S = 0.42; // the keel starts to rise toward the stem forward of this station
const SOLE_Y = -0.12; // the floor inside the boat

const zOfS = (s) => Z_BOW + LOA * s;
/** Sheer (gunwale) height: 0.46 at the transom rising to 0.65 at the stem head. */
const sheerY = (s) => 0.46 + 0.19 * (1 - s) ** 2;
/** Keel/stem profile: flat run aft, rising in a raked curve to the stem head. */
function keelY(s) {
  if (s >= FOREFOOT_S) return KEEL_Y;
  const t = 1 - s / FOREFOOT_S;
  return KEEL_Y + (sheerY(0) - KEEL_Y) * t ** 2.3;
}
/** Half-breadth at the sheer: 0 at the stem, 0.90 (beam 1.8) at s = 0.55, 0.80 at the transom. */
function sheerHB(s) {
  const sm = 0.55;
  if (s <= sm) return 0.9 * (1 - (1 - s / sm) ** 2);
  const q = (s - sm) / (1 - sm);
  return 0.9 - 0.1 * q * q;
}
// chine position as fractions of the section: half-breadth and height above the keel
const KS = [0, 0.2, 0.4, 0.55, 0.8, 1.0];
const chineFX = pchip(KS, [0.5, 0.62, 0.74, 0.8, 0.85, 0.875]);
const chineFY = pchip(KS, [0.5, 0.4, 0.3, 0.26, 0.22, 0.2]);
const bilgeR = (s) => lerp(0.38, 0.3, smoothstep(0, 0.5, s)); // fraction of each leg rounded off
/** The transom rake blended in over the aft 15 % of the hull: z offset of a point at height y. */
const rakeW = (s) => smoothstep(0.85, 1.0, s);
const hullZ = (s, y) => zOfS(s) - (sheerY(s) - y) * TAN_RAKE * rakeW(s);

/** Dense starboard half-section at s: [x, y] from keel (x = 0) to sheer, y increasing. */
function denseSection(s) {
  const ys = sheerY(s);
  const yk = keelY(s);
  const hb = sheerHB(s);
  const K = [0, yk];
  const C = [chineFX(s) * hb, yk + chineFY(s) * (ys - yk)];
  const S = [hb, ys];
  const r = bilgeR(s);
  const A = lerp2(C, K, r);
  const B = lerp2(C, S, r);
  const pts = [];
  for (let i = 0; i < 16; i++) pts.push(lerp2(K, A, i / 16));
  for (let i = 0; i < 32; i++) {
    const t = i / 32;
    const u = 1 - t;
    pts.push([u * u * A[0] + 2 * u * t * C[0] + t * t * B[0], u * u * A[1] + 2 * u * t * C[1] + t * t * B[1]]);
  }
  for (let i = 0; i <= 16; i++) pts.push(lerp2(B, S, i / 16));
  return pts;
}

/** Resample a polyline evenly in (arc length + k · turning angle), so the bilge turn gets more points. */
function resample(pts, n, kTurn) {
  const meas = [0];
  const girth = [0];
  for (let i = 1; i < pts.length; i++) {
    const d = Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]);
    let turn = 0;
    if (i >= 2) {
      const a0 = Math.atan2(pts[i - 1][1] - pts[i - 2][1], pts[i - 1][0] - pts[i - 2][0]);
      const a1 = Math.atan2(pts[i][1] - pts[i - 1][1], pts[i][0] - pts[i - 1][0]);
      turn = Math.abs(a1 - a0);
    }
    meas.push(meas[i - 1] + d + kTurn * turn);
    girth.push(girth[i - 1] + d);
  }
  const total = meas[meas.length - 1];
  const out = [];
  let j = 0;
  for (let k = 0; k <= n; k++) {
    const target = (total * k) / n;
    while (j < meas.length - 2 && meas[j + 1] < target) j++;
    const t = meas[j + 1] > meas[j] ? clamp((target - meas[j]) / (meas[j + 1] - meas[j]), 0, 1) : 0;
    out.push({ p: lerp2(pts[j], pts[j + 1], t), g: lerp(girth[j], girth[j + 1], t) });
  }
  out[0] = { p: pts[0], g: 0 };
  out[n] = { p: pts[pts.length - 1], g: girth[girth.length - 1] };
  return out;
}

/** Starboard half-breadth of the hull surface at height y on station s (null if y is outside it). */
function sectionXAt(s, y) {
  const pts = denseSection(s);
  if (y < pts[0][1] || y > pts[pts.length - 1][1]) return null;
  for (let i = 1; i < pts.length; i++) {
    if (pts[i][1] >= y) {
      const t = (y - pts[i - 1][1]) / (pts[i][1] - pts[i - 1][1] || 1);
      return lerp(pts[i - 1][0], pts[i][0], t);
    }
  }
  return pts[pts.length - 1][0];
}
/** Half-breadth of the hull at height y and longitudinal position z (solves the rake shear for s). */
function halfBreadthAt(y, z) {
  let lo = 0;
  let hi = 1;
  for (let it = 0; it < 60; it++) {
    const mid = (lo + hi) / 2;
    if (hullZ(mid, y) < z) lo = mid;
    else hi = mid;
  }
  return sectionXAt((lo + hi) / 2, y);
}

const stationS = Array.from({ length: N_ST + 1 }, (_, i) => (i / N_ST) ** 1.3); // finer toward the bow

/** Starboard hull points: ring[i][j], j = 0 keel … M_GIRTH sheer, with girth from the keel. */
function hullRings() {
  return stationS.map((s, i) => {
    if (i === 0) {
      const tip = [0, sheerY(0), Z_BOW];
      return Array.from({ length: M_GIRTH + 1 }, () => ({ p: tip, g: 0 }));
    }
    return resample(denseSection(s), M_GIRTH, 0.12).map(({ p, g }) => ({ p: [p[0], p[1], hullZ(s, p[1])], g }));
  });
}

function buildHull() {
  const rings = hullRings();
  // starboard half; the stem head (ring 0) is a single pole vertex
  const st = new Mesh('hull_stbd');
  const tip = st.v(rings[0][0].p, [0, 0]);
  const rows = rings.map((ring, i) =>
    i === 0 ? ring.map(() => tip) : ring.map(({ p, g }) => st.v(p, [(p[2] - Z_BOW) / LOA, g / LOA])),
  );
  for (let i = 0; i < N_ST; i++) {
    for (let j = 0; j < M_GIRTH; j++) {
      // (i,j) → (i,j+1) → (i+1,j+1) → (i+1,j): girth × length = +x on the starboard side
      st.face(rows[i][j], rows[i][j + 1], rows[i + 1][j + 1], rows[i + 1][j]);
    }
  }
  st.computeNormals();
  // Keel/stem line: share one normal across the centreline where the two sides meet at a shallow
  // angle (the flat-ish bottom aft), keep the two sides' normals apart where they meet sharply
  // (the stem), blending between 25° and 45°.
  for (let i = 1; i <= N_ST; i++) {
    const k = rows[i][0];
    const n = st.N[k];
    const ang = Math.acos(clamp(1 - 2 * n[0] * n[0], -1, 1));
    const f = smoothstep(25 * DEG, 45 * DEG, ang);
    st.N[k] = unit([n[0] * f, n[1], n[2]]);
  }
  const mirror = (p) => [-p[0], p[1], p[2]];
  const port = st.transformed(mirror, mirror);
  port.F = port.F.map((f) => f.slice().reverse());

  // transom: flat raked panel closing the aft station, its own vertices (hard edge to the sides)
  const tr = new Mesh('transom');
  const last = rings[N_ST];
  const tuv = (p) => [(p[0] + 0.9) / LOA, (p[1] - KEEL_Y) / LOA];
  const sIdx = last.map(({ p }) => tr.v(p, tuv(p)));
  const pIdx = last.map(({ p }, j) => (j === 0 ? sIdx[0] : tr.v(mirror(p), tuv(mirror(p)))));
  for (let j = 0; j < M_GIRTH; j++) tr.face(sIdx[j], pIdx[j], pIdx[j + 1], sIdx[j + 1]);
  if (tr.faceNormal(tr.F[0])[2] < 0) tr.F = tr.F.map((f) => f.slice().reverse());
  tr.computeNormals();

  const outer = [st, port, tr];
  const inner = outer.map((m) => m.flipped(m.name + '_in'));

  // sole: a flat floor at SOLE_Y, 5 mm inside the hull skin, from where the keel rises through
  // SOLE_Y near the bow to the transom
  const floor = new Mesh('sole');
  const inset = 0.005;
  const fuv = (p) => [(p[0] + 0.9) / LOA, (p[2] - Z_BOW) / LOA];
  const tT = ((SOLE_Y - KEEL_Y) / (sheerY(0) - KEEL_Y)) ** (1 / 2.3);
  const sTip = FOREFOOT_S * (1 - tT);
  const tipP = [0, SOLE_Y, zOfS(sTip) + inset];
  const fTip = floor.v(tipP, fuv(tipP));
  let prev = null;
  for (let i = 0; i <= N_ST; i++) {
    const s = stationS[i];
    if (s <= sTip) continue;
    const x = sectionXAt(s, SOLE_Y) - inset;
    if (x <= 0) continue;
    const z = hullZ(s, SOLE_Y) - (i === N_ST ? inset : 0);
    const a = floor.v([x, SOLE_Y, z], fuv([x, SOLE_Y, z]));
    const b = floor.v([-x, SOLE_Y, z], fuv([-x, SOLE_Y, z]));
    if (prev === null) floor.face(fTip, b, a);
    else floor.face(prev[0], prev[1], b, a);
    prev = [a, b];
  }
  if (floor.faceNormal(floor.F[0])[1] < 0) floor.F = floor.F.map((f) => f.slice().reverse());
  floor.computeNormals();
  inner.push(floor);
  return { outer, inner, rings };
}

// ---------------------------------------------------------------------------------------------
// Sheer loop (plan outline) with mitred inward offsets, for the rub rail and the clip plane
// ---------------------------------------------------------------------------------------------
function sheerLoop(rings) {
  const stbd = rings.map((r) => r[M_GIRTH].p);
  // closed loop: stem head, starboard sheer aft, across the transom, port sheer forward
  const pts = [...stbd, ...stbd.slice(1).reverse().map((p) => [-p[0], p[1], p[2]])];
  const n = pts.length;
  const segN = []; // inward (toward the centre) plan normal of segment k → k+1, as [x, z]
  for (let k = 0; k < n; k++) {
    const a = pts[k];
    const b = pts[(k + 1) % n];
    const d = [b[0] - a[0], b[2] - a[2]];
    const l = Math.hypot(d[0], d[1]);
    segN.push([-d[1] / l, d[0] / l]);
  }
  const miter = pts.map((_, k) => {
    const n1 = segN[(k - 1 + n) % n];
    const n2 = segN[k];
    const den = 1 + n1[0] * n2[0] + n1[1] * n2[1];
    return [(n1[0] + n2[0]) / den, (n1[1] + n2[1]) / den];
  });
  return { pts, miter, iTransomS: N_ST, iTransomP: N_ST + 1 };
}

function buildTrim(rings) {
  const { pts, miter, iTransomS, iTransomP } = sheerLoop(rings);
  const n = pts.length;
  const W = 0.025; // half of the 5 cm width, centred on the sheer edge
  const Y_TOP = 0.02;
  const Y_BOT = -0.04; // 6 cm tall
  const at = (k, w, dy) => [pts[k][0] + miter[k][0] * w, pts[k][1] + dy, pts[k][2] + miter[k][1] * w];
  // the rail's four faces as (inner w, dy) → (outer w, dy) edges, with the expected normal
  const faces = [
    { a: [W, Y_TOP], b: [-W, Y_TOP], want: (k) => [0, 1, 0] }, // top
    { a: [-W, Y_TOP], b: [-W, Y_BOT], want: (k) => [-miter[k][0], 0, -miter[k][1]] }, // outer
    { a: [-W, Y_BOT], b: [W, Y_BOT], want: (k) => [0, -1, 0] }, // bottom
    { a: [W, Y_BOT], b: [W, Y_TOP], want: (k) => [miter[k][0], 0, miter[k][1]] }, // inner
  ];
  // three runs with hard corners between them: starboard, transom top, port. The rail uses every
  // other station (the sheer is gently curved; the chord error is a few millimetres)
  const ringsAlong = Array.from({ length: N_ST / 2 + 1 }, (_, q) => 2 * q); // 0, 2, … N_ST
  const portIdx = (i) => (i === 0 ? 0 : n - i);
  const runs = [ringsAlong, [iTransomS, iTransomP], ringsAlong.slice().reverse().map(portIdx)];
  const parts = [];
  for (const run of runs) {
    let u = 0;
    const us = run.map((k, q) => {
      if (q > 0) u += len(sub(pts[k], pts[run[q - 1]]));
      return u / LOA;
    });
    for (const fc of faces) {
      const m = new Mesh('rail');
      const ra = run.map((k, q) => m.v(at(k, ...fc.a), [us[q], 0]));
      const rb = run.map((k, q) => m.v(at(k, ...fc.b), [us[q], 0.06 / LOA]));
      gridFaces(m, [ra, rb], false);
      const mid = Math.floor(run.length / 2) - (run.length > 2 ? 0 : 1);
      if (dot(m.faceNormal(m.F[Math.max(0, Math.min(m.F.length - 1, mid))]), fc.want(run[Math.max(0, mid)])) < 0)
        m.F = m.F.map((f) => f.slice().reverse());
      parts.push(m.computeNormals());
    }
  }
  // thwarts: 0.25 m deep, 4 cm thick, top at 0.17, ends following the hull skin (4 mm clear)
  for (const zc of [0.0, 1.45]) {
    const m = new Mesh('thwart');
    const c = [];
    for (let i = 0; i < 8; i++) {
      const y = i & 2 ? 0.17 : 0.13;
      const z = i & 4 ? zc + 0.125 : zc - 0.125;
      const x = halfBreadthAt(y, z) - 0.004;
      c.push([i & 1 ? x : -x, y, z]);
    }
    box8(m, c);
    parts.push(m.closed());
  }
  return merge('trim', parts);
}

function buildClipPlane(rings) {
  const { pts, miter } = sheerLoop(rings);
  const n = pts.length;
  const D = 0.02; // inside the rail's inner face (2.5 cm), so its edge is buried in the rail
  const m = new Mesh('clip');
  const idx = pts.map((p, k) => {
    const q = [p[0] + miter[k][0] * D, p[1] - 0.005, p[2] + miter[k][1] * D];
    return m.v(q, [(q[0] + 0.9) / LOA, (q[2] - Z_BOW) / LOA]);
  });
  // pair starboard loop index i with port index n - i (i = 0 is the stem head)
  const S = (i) => idx[i];
  const P = (i) => idx[i === 0 ? 0 : n - i];
  for (let i = 0; i < N_ST; i++) m.face(S(i), P(i), P(i + 1), S(i + 1));
  for (let f = 0; f < m.F.length; f++) if (m.faceNormal(m.F[f])[1] < 0) m.F[f] = m.F[f].slice().reverse();
  return m.computeNormals();
}

// ---------------------------------------------------------------------------------------------
// Outboard motor
// ---------------------------------------------------------------------------------------------
const MOTOR = {
  clampTopY: 0.42, // just under the rail
  clampBotY: 0.2,
  clampBackZ: 2.44,
  clampHalfX: 0.08,
  shaftZ: 2.5, // leg centre line
  propAxisY: -0.4, // gearcase / propeller axis
  propZ: 2.7, // blade centre plane
  propR: 0.125, // diameter 0.25
  propPitch: 0.25,
};
const transomFaceZ = (y) => hullZ(1, y); // aft face of the transom at height y

function buildMotor() {
  const parts = [];
  // clamp bracket: its front face lies on the raked transom; its lower front edge is the
  // motor's minimum z (the steering pivot)
  {
    const m = new Mesh('clamp');
    const c = [];
    for (let i = 0; i < 8; i++) {
      const y = i & 2 ? MOTOR.clampTopY : MOTOR.clampBotY;
      const x = i & 1 ? MOTOR.clampHalfX : -MOTOR.clampHalfX;
      c.push([x, y, i & 4 ? MOTOR.clampBackZ : transomFaceZ(y)]);
    }
    box8(m, c);
    parts.push(m.closed());
  }
  // tilt tube across the top of the bracket
  const tube = [[0, 0], [0.002, 0.015], [0.006, 0.018], [0.204, 0.018], [0.208, 0.015], [0.21, 0]];
  parts.push(revolve('tilt_tube', [-0.105, 0.4, 2.33], [1, 0, 0], [0, 1, 0], tube, 10));
  // cowling (powerhead): rounded box 0.35 × 0.32 × 0.45, a little narrower at the top
  parts.push(
    superellipsoid('cowling', [0, 0.66, 2.565], [0.175, 0.16, 0.225], 0.4, 0.35, 10, 20, (yRel) => 1 - 0.08 * yRel),
  );
  // lower cowl, swivel/midsection and leg (shaft housing), one loft from inside the cowling down
  // into the gearcase; egg-shaped sections, blunt forward and longer aft
  const sz = MOTOR.shaftZ;
  parts.push(
    loft(
      'leg',
      [
        { y: 0.56, cz: 2.565, hx: 0.15, hzF: 0.19, hzA: 0.19, n: 3 },
        { y: 0.5, cz: 2.56, hx: 0.15, hzF: 0.19, hzA: 0.19, n: 3 },
        { y: 0.42, cz: 2.55, hx: 0.12, hzF: 0.15, hzA: 0.16, n: 2.6 },
        { y: 0.32, cz: 2.53, hx: 0.075, hzF: 0.11, hzA: 0.12, n: 2.2 },
        { y: 0.22, cz: sz + 0.01, hx: 0.05, hzF: 0.09, hzA: 0.11, n: 2 },
        { y: 0.0, cz: sz, hx: 0.046, hzF: 0.085, hzA: 0.105, n: 2 },
        { y: -0.25, cz: sz, hx: 0.042, hzF: 0.08, hzA: 0.1, n: 2 },
        { y: -0.385, cz: sz, hx: 0.034, hzF: 0.08, hzA: 0.1, n: 2 },
      ],
      16,
    ),
  );
  // anti-ventilation plate over the propeller
  parts.push(superellipsoid('av_plate', [0, -0.262, 2.575], [0.105, 0.006, 0.16], 0.3, 0.5, 4, 16));
  // gearcase torpedo on the propeller axis
  const gear = [
    [2.36, 0], [2.364, 0.02], [2.373, 0.032], [2.39, 0.043], [2.42, 0.051], [2.46, 0.055], [2.52, 0.053],
    [2.58, 0.048], [2.63, 0.042], [2.665, 0.038], [2.668, 0],
  ];
  parts.push(revolve('gearcase', [0, MOTOR.propAxisY, 0], [0, 0, 1], [1, 0, 0], gear, 16));
  // skeg under the gearcase, swept back
  parts.push(
    loft(
      'skeg',
      [
        { y: -0.43, cz: 2.53, hx: 0.011, hzF: 0.075, hzA: 0.055, n: 2 },
        { y: -0.5, cz: 2.565, hx: 0.009, hzF: 0.05, hzA: 0.04, n: 2 },
        { y: -0.565, cz: 2.595, hx: 0.007, hzF: 0.03, hzA: 0.025, n: 2 },
      ],
      10,
    ),
  );
  return merge('motor', parts);
}

function buildTiller() {
  // from inside the cowling's front, 0.70 m forward and 7 cm up, ending in a grip
  const a = [0, 0.55, 2.4];
  const b = [0, 0.62, 1.7];
  const dir = sub(b, a);
  const L = len(dir);
  const prof = [
    [0, 0], [0.004, 0.03], [0.01, 0.032], [0.1, 0.031], [0.4, 0.022], [0.55, 0.019], [0.556, 0.024],
    [L - 0.02, 0.024], [L - 0.008, 0.019], [L, 0],
  ];
  return merge('tiller', [revolve('tiller', a, dir, [1, 0, 0], prof, 12)]);
}

/**
 * Three twisted blades on a hub. Each blade lies on a helicoid of constant pitch (so it is
 * twisted: steep at the root, flat at the tip) with a lens-shaped section. The blade tip is
 * squared off (straight tip edge between two corners at the full radius): a three-fold shape's
 * bounding box is only centred on its axis if its outline's extreme points are balanced, and a
 * tip whose corners are ~60° apart makes the projected outline (close to) a regular hexagon,
 * which is. The corner spread is then fine-tuned by bisection so that the bbox centre in y is
 * exactly on the hub axis (x is centred by the mirror symmetry of each blade's outline).
 */
function buildPropeller() {
  const yp = MOTOR.propAxisY;
  const R = MOTOR.propR;
  const k = MOTOR.propPitch / (2 * Math.PI);
  const r0 = 0.028;
  const D0 = 30 * DEG;
  const SN = 6;
  const TN = 6;
  const blade = (thetaB, dC) => {
    const m = new Mesh('blade');
    const rows = [];
    for (let si = 0; si <= SN; si++) {
      const s = si / SN;
      const re = r0 + (R - r0) * s;
      // edge half-angle: widest around 0.6–0.8 R, pulled in over the last stretch to round the corners
      const ae = D0 + (dC - D0) * s + 8 * DEG * Math.sin(Math.PI * s) ** 1.5 - 12 * DEG * smoothstep(0.6, 1, s) ** 2;
      const g = s * s;
      const h0 = (0.0045 * (1 - s) + 0.0012) * (1 - s ** 6);
      const A = [];
      const B = [];
      for (let ti = 0; ti <= TN; ti++) {
        const t = -1 + (2 * ti) / TN;
        const arc = [re * Math.sin(t * ae), re * Math.cos(t * ae)];
        const chord = [t * re * Math.sin(ae), re * Math.cos(ae)];
        const L2 = lerp2(arc, chord, g);
        const r = Math.hypot(L2[0], L2[1]);
        const dth = -Math.atan2(L2[0], L2[1]);
        const th = thetaB + dth;
        const base = [r * Math.cos(th), yp + r * Math.sin(th), MOTOR.propZ + dth * k];
        const nrm = unit([(k / r) * Math.sin(th), -(k / r) * Math.cos(th), 1]); // helicoid normal
        const h = h0 * Math.sqrt(Math.max(0, 1 - t * t));
        const uv = [(t + 1) / 2, s];
        if (ti === 0 || ti === TN) {
          const e = m.v(base, uv);
          A.push(e);
          B.push(e);
        } else {
          A.push(m.v(add(base, mul(nrm, h)), uv));
          B.push(m.v(sub(base, mul(nrm, h)), uv));
        }
      }
      rows.push([...A, ...B.slice(1, TN).reverse()]);
    }
    gridFaces(m, rows, true);
    return m.closed();
  };
  const hubProf = [
    [2.655, 0], [2.656, 0.03], [2.662, 0.036], [2.7, 0.037], [2.74, 0.034], [2.765, 0.027], [2.782, 0.016],
    [2.79, 0],
  ];
  const hub = revolve('hub', [0, yp, 0], [0, 0, 1], [1, 0, 0], hubProf, 12);
  const make = (dC) => {
    const parts = [hub];
    for (let b = 0; b < 3; b++) parts.push(blade(90 * DEG + (b * 2 * Math.PI) / 3, dC));
    return merge('propeller', parts);
  };
  const yOffset = (m) => {
    let lo = Infinity;
    let hi = -Infinity;
    for (const p of m.P) {
      lo = Math.min(lo, p[1]);
      hi = Math.max(hi, p[1]);
    }
    return (lo + hi) / 2 - yp;
  };
  // yOffset decreases as the corners spread (the tip edge drops, the other blades' corners reach down)
  let lo = 20 * DEG;
  let hi = 60 * DEG;
  for (let it = 0; it < 50; it++) {
    const mid = (lo + hi) / 2;
    if (yOffset(make(mid)) > 0) lo = mid;
    else hi = mid;
  }
  const dC = (lo + hi) / 2;
  const prop = make(dC);
  prop.tipHalfSpreadDeg = dC / DEG;
  return prop;
}

// ---------------------------------------------------------------------------------------------
// OBJ writer (v / vt / vn lines deduplicated by their printed text; each group's new lines are
// written right after its `g` line, indices are global as OBJ requires)
// ---------------------------------------------------------------------------------------------
function fmt(x, d) {
  let s = x.toFixed(d);
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  if (s === '-0') s = '0';
  return s;
}

function writeObj(groups, header) {
  const out = [...header];
  const maps = { v: new Map(), vt: new Map(), vn: new Map() };
  const index = (kind, text, pending) => {
    const map = maps[kind];
    let i = map.get(text);
    if (i === undefined) {
      i = map.size + 1;
      map.set(text, i);
      pending.push(`${kind} ${text}`);
    }
    return i;
  };
  let dropped = 0;
  for (const { name, meshes } of groups) {
    const vl = [];
    const tl = [];
    const nl = [];
    const fl = [];
    for (const m of meshes) {
      for (const f of m.F) {
        const corners = [];
        const seen = new Set();
        for (const i of f) {
          const p = m.P[i];
          const t = m.T[i];
          const n = m.N[i];
          const vi = index('v', `${fmt(p[0], 4)} ${fmt(p[1], 4)} ${fmt(p[2], 4)}`, vl);
          if (seen.has(vi)) continue; // collapsed by rounding
          seen.add(vi);
          const ti = index('vt', `${fmt(t[0], 4)} ${fmt(t[1], 4)}`, tl);
          const ni = index('vn', `${fmt(n[0], 3)} ${fmt(n[1], 3)} ${fmt(n[2], 3)}`, nl);
          corners.push(`${vi}/${ti}/${ni}`);
        }
        if (corners.length < 3) {
          dropped++;
          continue;
        }
        fl.push(`f ${corners.join(' ')}`);
      }
    }
    out.push(`g ${name}`, ...vl, ...tl, ...nl, ...fl);
  }
  return { text: out.join('\n') + '\n', dropped };
}

// ---------------------------------------------------------------------------------------------
// Checks: parse the written text back and verify it
// ---------------------------------------------------------------------------------------------
function parseBack(text) {
  const V = [];
  const VN = [];
  const groups = new Map();
  let cur = null;
  for (const line of text.split('\n')) {
    const tok = line.trim().split(/\s+/);
    if (tok[0] === 'v') V.push(tok.slice(1, 4).map(Number));
    else if (tok[0] === 'vn') VN.push(tok.slice(1, 4).map(Number));
    else if (tok[0] === 'g') {
      cur = { name: tok[1], faces: [] };
      groups.set(tok[1], cur);
    } else if (tok[0] === 'f') {
      cur.faces.push(tok.slice(1).map((c) => c.split('/').map((x) => Number(x) - 1)));
    }
  }
  return { V, VN, groups };
}

function bbox(V, faces) {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const f of faces)
    for (const [vi] of f)
      for (let a = 0; a < 3; a++) {
        lo[a] = Math.min(lo[a], V[vi][a]);
        hi[a] = Math.max(hi[a], V[vi][a]);
      }
  return { lo, hi, c: lo.map((l, a) => (l + hi[a]) / 2) };
}

function check(text, info) {
  const { V, VN, groups } = parseBack(text);
  const problems = [];
  const ok = (cond, msg) => {
    if (!cond) problems.push(msg);
  };
  const f3 = (a) => `(${a.map((x) => x.toFixed(3)).join(', ')})`;
  const order = ['outer_hull', 'inner_hull', 'trim', 'motor', 'tiller', 'propeller', 'clip_plane'];
  ok(JSON.stringify([...groups.keys()]) === JSON.stringify(order), `group order ${[...groups.keys()]}`);
  const boxes = {};
  console.log('group        verts  faces  tris   bbox min → max                                   winding≠vn');
  for (const [name, g] of groups) {
    const used = new Set();
    let tris = 0;
    let bad = 0;
    for (const f of g.faces) {
      f.forEach(([vi]) => used.add(vi));
      tris += f.length - 2;
      let n = [0, 0, 0];
      for (let k = 0; k < f.length; k++) {
        const a = V[f[k][0]];
        const b = V[f[(k + 1) % f.length][0]];
        n = add(n, [(a[1] - b[1]) * (a[2] + b[2]), (a[2] - b[2]) * (a[0] + b[0]), (a[0] - b[0]) * (a[1] + b[1])]);
      }
      let vn = [0, 0, 0];
      for (const c of f) vn = add(vn, VN[c[2]]);
      if (!(dot(n, vn) > 0)) bad++;
    }
    const b = bbox(V, g.faces);
    boxes[name] = b;
    console.log(
      `${name.padEnd(12)} ${String(used.size).padStart(5)}  ${String(g.faces.length).padStart(5)}  ${String(tris).padStart(5)}   ${f3(b.lo)} → ${f3(b.hi)}   ${bad}`,
    );
    ok(bad <= Math.max(1, g.faces.length * 0.005), `${name}: ${bad} faces wind against their normals`);
  }

  // outer hull: outward normals, closure (open only along the sheer and transom top), dimensions
  const oh = groups.get('outer_hull');
  let inward = 0;
  let corners = 0;
  for (const f of oh.faces)
    for (const [vi, , ni] of f) {
      const p = V[vi];
      const c = [0, 0.1, clamp(p[2], -1.6, 1.6)];
      corners++;
      if (!(dot(VN[ni], sub(p, c)) > 0)) inward++;
    }
  ok(inward === 0, `outer_hull: ${inward} of ${corners} corner normals point toward the centre line`);
  const edges = new Map();
  for (const f of oh.faces)
    for (let k = 0; k < f.length; k++) {
      const a = f[k][0];
      const b = f[(k + 1) % f.length][0];
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      const e = edges.get(key) || { n: 0, dir: 0 };
      e.n++;
      e.dir += a < b ? 1 : -1;
      edges.set(key, e);
    }
  let boundary = 0;
  let nonManifold = 0;
  let misOriented = 0;
  let offSheer = 0;
  const degree = new Map();
  for (const [key, e] of edges) {
    if (e.n === 1) {
      boundary++;
      for (const vi of key.split(',').map(Number)) {
        degree.set(vi, (degree.get(vi) || 0) + 1);
        const p = V[vi];
        const s = (p[2] - Z_BOW) / LOA;
        if (Math.abs(p[1] - sheerY(s)) > 2e-3) offSheer++;
      }
    } else if (e.n > 2) nonManifold++;
    else if (e.dir !== 0) misOriented++;
  }
  const loopOk = [...degree.values()].every((d) => d === 2);
  ok(nonManifold === 0 && misOriented === 0, `outer_hull: ${nonManifold} non-manifold, ${misOriented} mis-oriented edges`);
  ok(offSheer === 0 && loopOk, `outer_hull: open edges not only the sheer loop (${offSheer} off the sheer)`);
  const hb = boxes.outer_hull;
  const loa = hb.hi[2] - hb.lo[2];
  const beam = hb.hi[0] - hb.lo[0];
  const draft = -hb.lo[1];
  ok(Math.abs(loa - 4.6) < 0.02 && Math.abs(beam - 1.8) < 0.02 && Math.abs(draft - 0.3) < 0.01, 'hull dimensions');
  ok(hb.hi[1] >= 0.6 && hb.hi[1] <= 0.7, 'sheer height at the bow');
  ok(Math.abs(hb.c[0]) < 1e-4, 'hull centred in x');
  const ib = boxes.inner_hull;
  ok(ib.lo.every((x, a) => Math.abs(x - hb.lo[a]) < 1e-4) && ib.hi.every((x, a) => Math.abs(x - hb.hi[a]) < 1e-4), 'inner hull = outer hull box');

  // motor pivot: min z is the clamp face on the transom, x centred
  const mb = boxes.motor;
  const pivot = { x: mb.c[0], z: mb.lo[2] };
  ok(Math.abs(pivot.x) < 1e-4, `motor bbox centre x ${pivot.x}`);
  ok(Math.abs(pivot.z - info.clampFaceMinZ) < 1e-4, `motor min z ${pivot.z} is not the clamp face ${info.clampFaceMinZ}`);
  ok(Math.abs(pivot.z - transomFaceZ(MOTOR.clampBotY)) < 1e-4, 'clamp face lies on the transom');
  ok(boxes.tiller.lo[2] < pivot.z && boxes.tiller.hi[2] > pivot.z, 'tiller reaches forward of the pivot');
  // propeller: bbox centre on the hub axis
  const pb = boxes.propeller;
  const spin = { x: pb.c[0], y: pb.c[1] };
  ok(Math.hypot(spin.x, spin.y - MOTOR.propAxisY) < 3e-4, `propeller bbox centre ${f3(pb.c)} off the hub axis`);
  const diam = Math.max(pb.hi[0] - pb.lo[0], pb.hi[1] - pb.lo[1]);
  ok(Math.abs(diam - 0.25) < 0.01, `propeller diameter ${diam}`);
  // clip plane faces up
  let down = 0;
  for (const f of groups.get('clip_plane').faces) for (const c of f) if (VN[c[2]][1] <= 0) down++;
  ok(down === 0, 'clip_plane normals face up');
  // the clip plane's outline must stay inside the hull's opening
  let poke = 0;
  for (const f of groups.get('clip_plane').faces)
    for (const [vi] of f) {
      const p = V[vi];
      const x = halfBreadthAt(p[1], p[2]);
      if (x !== null && Math.abs(p[0]) > x) poke++;
    }
  ok(poke === 0, `clip_plane: ${poke} vertices outside the hull skin`);

  console.log('');
  console.log(`hull: length ${loa.toFixed(3)} m, beam ${beam.toFixed(3)} m, draft ${draft.toFixed(3)} m (keel y ${hb.lo[1].toFixed(3)}), sheer y ${sheerY(1).toFixed(3)} (transom) … ${hb.hi[1].toFixed(3)} (stem head)`);
  console.log(`outer_hull: ${boundary} open edges, all on the sheer loop: ${offSheer === 0 && loopOk}; ${inward} inward normals of ${corners}`);
  console.log(`motor steering axis: vertical through x = ${pivot.x.toFixed(4)}, z = ${pivot.z.toFixed(4)} (clamp face on the transom at y = ${MOTOR.clampBotY})`);
  console.log(`propeller spin axis: parallel to z through x = ${spin.x.toFixed(4)}, y = ${spin.y.toFixed(4)} (hub axis y = ${MOTOR.propAxisY}); blade tip half-spread ${info.tipDeg.toFixed(2)}°`);
  return problems;
}

// ---------------------------------------------------------------------------------------------
function main() {
  const hull = buildHull();
  const trim = buildTrim(hull.rings);
  const motor = buildMotor();
  const tiller = buildTiller();
  const prop = buildPropeller();
  const clip = buildClipPlane(hull.rings);
  const clampFaceMinZ = transomFaceZ(MOTOR.clampBotY);

  const header = [
    '# Wakefield motor boat - generated by scripts/make-boat.mjs; do not edit by hand, rerun the script.',
    '# Units metres, y up. Bow toward -z, transom at +z, starboard +x, port -x; origin amidships on the',
    '# design waterline (y = 0). LOA 4.6, beam 1.8, draft 0.30, sheer 0.46 (transom) to 0.65 (stem head).',
    '# Groups: outer_hull, inner_hull (same surface, flipped; plus the sole), trim (rail, thwarts),',
    '# motor, tiller, propeller, clip_plane (deck opening, +y, depth only). Faces wind counter-clockwise',
    '# seen from the side their normals point to.',
    '# Motor + tiller steer about the vertical axis x = motor bbox centre x, z = motor bbox min z',
    `#   (= ${fmt(clampFaceMinZ, 4)}, the clamp face on the transom). Propeller spins about the z-parallel`,
    `#   axis through its bbox centre in x, y (= 0, ${MOTOR.propAxisY}, the hub axis).`,
    '# Hull uv: u = (z + 2.3) / 4.6 along the length, v = girth from the keel / 4.6 (same metric scale).',
  ];
  const groups = [
    { name: 'outer_hull', meshes: hull.outer },
    { name: 'inner_hull', meshes: hull.inner },
    { name: 'trim', meshes: [trim] },
    { name: 'motor', meshes: [motor] },
    { name: 'tiller', meshes: [tiller] },
    { name: 'propeller', meshes: [prop] },
    { name: 'clip_plane', meshes: [clip] },
  ];
  const { text, dropped } = writeObj(groups, header);
  mkdirSync(dirname(OUT), { recursive: true });
  writeFileSync(OUT, text);

  const count = (k) => text.split('\n').filter((l) => l.startsWith(k + ' ')).length;
  console.log(`wrote ${relative(process.cwd(), OUT) || OUT}: ${Buffer.byteLength(text)} bytes; ${count('v')} v, ${count('vt')} vt, ${count('vn')} vn, ${count('f')} f${dropped ? ` (${dropped} faces collapsed by rounding, dropped)` : ''}`);
  console.log('');
  const problems = check(text, { clampFaceMinZ, tipDeg: prop.tipHalfSpreadDeg });
  if (problems.length) {
    console.error('\nCHECKS FAILED:\n  ' + problems.join('\n  '));
    process.exitCode = 1;
  } else console.log('all checks passed');
}

main();
