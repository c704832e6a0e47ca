/**
 * The shapes the boat's fittings are made of: boxes, surfaces of revolution, lofts of
 * superellipse sections and superellipsoids. Each returns a Mesh with normals.
 */
import { Mesh, gridFaces, merge } from './mesh.mjs';
import { add, cross, dot, mul, spow, sub, unit } from './vec.mjs';

/** Six quads of a hexahedron, each with its own vertices (flat faces, hard edges). */
export function box8(m, c) {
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

/**
 * Surface of revolution about the axis origin + t·dir. profile: [[t, r], ...]; r = 0 at either
 * end makes a pole. ref: a direction perpendicular to dir where the seam sits.
 */
export function revolve(name, origin, dir, ref, profile, nSeg) {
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
export function loft(name, levels, nSeg) {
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
  if (dot(n0, radial) < 0) side.flipFaces();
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

/**
 * Superellipsoid centred at c with semi-axes (a, b, c) in (x, y, z), exponents e1 (latitude)
 * and e2 (longitude); optional taper(yRel) scales x. Poles at top and bottom.
 */
export function superellipsoid(name, ctr, ax, e1, e2, nLat, nLon, taper = () => 1) {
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
