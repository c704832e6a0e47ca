/**
 * The three-blade propeller on its hub, at the back of the motor's gearcase.
 */
import { Mesh, gridFaces, merge } from './mesh.mjs';
import { revolve } from './shapes.mjs';
import { DEG, add, lerp2, mul, smoothstep, sub, unit } from './vec.mjs';
import { MOTOR } from './motor.mjs';
import { PART } from './parts.mjs';

/**
 * Three twisted blades on a hub. Each blade lies on a helicoid of constant pitch (so it is
 * twisted: steep at the root, flat at the tip) with a lens-shaped section. The blade tip is
 * squared off (straight tip edge between two corners at the full radius): a three-fold shape's
 * bounding box is only centred on its axis if its outline's extreme points are balanced, and a
 * tip whose corners are ~60° apart makes the projected outline (close to) a regular hexagon,
 * which is. The corner spread is then fine-tuned by bisection so that the bbox centre in y is
 * exactly on the hub axis (x is centred by the mirror symmetry of each blade's outline).
 */
export function buildPropeller() {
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
    return merge(PART.propeller, parts);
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
  return make(dC);
}
