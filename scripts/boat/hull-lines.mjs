/**
 * The hull's lines: the design numbers and the curves the hull, its fittings and the motor are
 * built on. Frame: metres, right-handed, y up, bow toward -z, transom at +z, starboard +x,
 * origin amidships on the design waterline. s runs along the length, 0 at the stem, 1 at the
 * transom.
 */
import { DEG, clamp, lerp, lerp2, pchip, smoothstep } from './vec.mjs';

export const LOA = 4.6;
export const Z_BOW = -2.3;
export const N_ST = 40; // stations (intervals) along the length
export const M_GIRTH = 10; // intervals around each half-section (20 around the whole section)
export const KEEL_Y = -0.3; // draft 0.30 m
const TRANSOM_RAKE = 12 * DEG; // top of the transom leans aft, as on real outboard transoms
const TAN_RAKE = Math.tan(TRANSOM_RAKE);
export const FOREFOOT_S = 0.42; // the keel starts to rise toward the stem forward of this station
export const SOLE_Y = -0.12; // the floor inside the boat

export const zOfS = (s) => Z_BOW + LOA * s;
/** Sheer (gunwale) height: 0.46 at the transom rising to 0.65 at the stem head. */
export const sheerY = (s) => 0.46 + 0.19 * (1 - s) ** 2;
/** Keel/stem profile: flat run aft, rising in a raked curve to the stem head. */
export function keelY(s) {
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
export const hullZ = (s, y) => zOfS(s) - (sheerY(s) - y) * TAN_RAKE * rakeW(s);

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
export function sectionXAt(s, y) {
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
export function halfBreadthAt(y, z) {
  let lo = 0;
  let hi = 1;
  for (let it = 0; it < 60; it++) {
    const mid = (lo + hi) / 2;
    if (hullZ(mid, y) < z) lo = mid;
    else hi = mid;
  }
  return sectionXAt((lo + hi) / 2, y);
}

export const stationS = Array.from({ length: N_ST + 1 }, (_, i) => (i / N_ST) ** 1.3); // finer toward the bow

/** Starboard hull points: ring[i][j], j = 0 keel … M_GIRTH sheer, with girth from the keel. */
export function hullRings() {
  return stationS.map((s, i) => {
    if (i === 0) {
      const tip = [0, sheerY(0), Z_BOW];
      return Array.from({ length: M_GIRTH + 1 }, () => ({ p: tip, g: 0 }));
    }
    return resample(denseSection(s), M_GIRTH, 0.12).map(({ p, g }) => ({ p: [p[0], p[1], hullZ(s, p[1])], g }));
  });
}
