/**
 * What follows the sheer: the rub rail and thwarts (the trim group) and the clip plane, a
 * depth-only surface over the deck opening whose edge is buried in the rail. Both are built on
 * the sheer loop, the plan outline of the hull's top edge, offset inward along mitred normals.
 */
import { Mesh, gridFaces, merge } from './mesh.mjs';
import { box8 } from './shapes.mjs';
import { dot, len, sub } from './vec.mjs';
import { LOA, M_GIRTH, N_ST, Z_BOW, halfBreadthAt } from './hull-lines.mjs';
import { PART } from './parts.mjs';

/** The closed sheer loop of the hull's rings and each point's mitred inward offset in plan. */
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

/** The trim group: a 5 × 6 cm rub rail round the sheer in three runs, and two thwarts. */
export function buildTrim(rings) {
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
        m.flipFaces();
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
  return merge(PART.trim, parts);
}

/** The clip plane: quads across the opening, side to side, 2 cm inside the sheer loop and 5 mm below it, facing +y. */
export function buildClipPlane(rings) {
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
