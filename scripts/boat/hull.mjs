/**
 * The hull: the outer skin (two mirrored sides and a flat raked transom), the same surface seen
 * from inside, and the sole (floor). Hull uv: u = (z - Z_BOW) / LOA along the length, v = girth
 * from the keel / LOA, on the sides; the transom and sole are mapped flat.
 */
import { Mesh } from './mesh.mjs';
import { DEG, clamp, smoothstep, unit } from './vec.mjs';
import {
  FOREFOOT_S,
  KEEL_Y,
  LOA,
  M_GIRTH,
  N_ST,
  SOLE_Y,
  Z_BOW,
  hullRings,
  hullZ,
  sectionXAt,
  sheerY,
  stationS,
  zOfS,
} from './hull-lines.mjs';

/**
 * The hull's meshes: outer (starboard side, port side, transom), inner (the same, flipped, and
 * the sole) and the starboard rings the sheer loop is taken from.
 */
export function buildHull() {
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
  port.flipFaces();

  // transom: flat raked panel closing the aft station, its own vertices (hard edge to the sides)
  const tr = new Mesh('transom');
  const last = rings[N_ST];
  const tuv = (p) => [(p[0] + 0.9) / LOA, (p[1] - KEEL_Y) / LOA];
  const sIdx = last.map(({ p }) => tr.v(p, tuv(p)));
  const pIdx = last.map(({ p }, j) => (j === 0 ? sIdx[0] : tr.v(mirror(p), tuv(mirror(p)))));
  for (let j = 0; j < M_GIRTH; j++) tr.face(sIdx[j], pIdx[j], pIdx[j + 1], sIdx[j + 1]);
  if (tr.faceNormal(tr.F[0])[2] < 0) tr.flipFaces();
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
  if (floor.faceNormal(floor.F[0])[1] < 0) floor.flipFaces();
  floor.computeNormals();
  inner.push(floor);
  return { outer, inner, rings };
}
