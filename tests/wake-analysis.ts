/**
 * Measurements on a copy of the water (what `readWater()` returns, or any field laid out the
 * same way), for the physics tests in tests/browser/wake-physics.spec.ts. Pure functions: no
 * browser, no GL; tests/unit/wake-analysis.spec.ts checks each on fields with a known answer.
 *
 * Layout (src/types.ts, WaterSnapshot): row-major size × size arrays, i along +x, j along +z;
 * texel (i, j)'s centre is at world (originX + i·cellSizeM, originZ + j·cellSizeM). Between
 * centres a field is read bilinearly; outside the square of centres it is NaN (no data).
 *
 * The boat's frame (src/world/boat.ts): heading h, the bow points along
 * forward = (−sin h, −cos h) (heading 0 runs along −z) and starboard = (cos h, −sin h) (heading
 * 0: +x). A point is written (along, lateral): along > 0 ahead of the reference point, lateral
 * > 0 to starboard, < 0 to port. Functions that look behind the boat take distances d ≥ 0 behind
 * a reference point `apexAheadM` metres ahead of the boat's position (0: the boat's position,
 * the hull's centre; +halfLength: the bow; −halfLength: the stern). Angles are from the track
 * (the line behind the boat), in degrees.
 *
 * Units: metres, seconds, m/s; g = 9.81 m/s².
 */
import { GRAVITY_MPS2 } from '../src/math/physics.ts';

export const G = GRAVITY_MPS2;

/** What the functions read: a snapshot's geometry, its heights and (for the energy) velocities. */
export interface WaterField {
  size: number;
  cellSizeM: number;
  originX: number;
  originZ: number;
  height: ArrayLike<number>;
  /** Vertical surface velocity (m/s); only energyIn reads it (missing: taken as 0). */
  velocity?: ArrayLike<number>;
}

/** The boat's position and heading (BoatState's first three fields). */
export interface Pose {
  x: number;
  z: number;
  headingRad: number;
}

const DEG = 180 / Math.PI;

/** The bow's direction (x, z) for heading h. */
export function forwardOf(headingRad: number): [number, number] {
  return [-Math.sin(headingRad), -Math.cos(headingRad)];
}

/** Starboard (the boat's right) (x, z) for heading h. */
export function starboardOf(headingRad: number): [number, number] {
  return [Math.cos(headingRad), -Math.sin(headingRad)];
}

/** World (x, z) of the boat-frame point `alongM` ahead of and `lateralM` to starboard of the boat's position. */
export function boatToWorld(boat: Pose, alongM: number, lateralM: number): { x: number; z: number } {
  const [fx, fz] = forwardOf(boat.headingRad);
  const [sx, sz] = starboardOf(boat.headingRad);
  return { x: boat.x + fx * alongM + sx * lateralM, z: boat.z + fz * alongM + sz * lateralM };
}

/** Boat-frame (along, lateral) of world point (x, z). */
export function worldToBoat(boat: Pose, x: number, z: number): { alongM: number; lateralM: number } {
  const [fx, fz] = forwardOf(boat.headingRad);
  const [sx, sz] = starboardOf(boat.headingRad);
  const dx = x - boat.x, dz = z - boat.z;
  return { alongM: dx * fx + dz * fz, lateralM: dx * sx + dz * sz };
}

/**
 * Height at world (x, z), bilinear between cell centres; NaN outside the square of centres, or
 * closer than `marginM` to its edge (the absorbing band, say).
 */
export function sampleHeight(f: WaterField, x: number, z: number, marginM = 0): number {
  const n = f.size;
  const fi = (x - f.originX) / f.cellSizeM;
  const fj = (z - f.originZ) / f.cellSizeM;
  const m = marginM / f.cellSizeM;
  if (!(fi >= m && fj >= m && fi <= n - 1 - m && fj <= n - 1 - m)) return Number.NaN;
  const i0 = Math.min(Math.floor(fi), n - 2);
  const j0 = Math.min(Math.floor(fj), n - 2);
  const a = fi - i0, b = fj - j0;
  const k = j0 * n + i0;
  const h = f.height;
  return (1 - b) * ((1 - a) * h[k] + a * h[k + 1]) + b * ((1 - a) * h[k + n] + a * h[k + n + 1]);
}

/** The median of the finite values (NaN for none). */
export function median(values: readonly number[]): number {
  const v = values.filter(Number.isFinite).sort((p, q) => p - q);
  if (!v.length) return Number.NaN;
  const m = v.length >> 1;
  return v.length % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/**
 * Theil–Sen slope of y against x: the median of the slopes between pairs of points at least
 * `minDx` apart in x. Pairs closer than that are left out because y here is found on a grid:
 * near neighbours mostly share a value, and their many zero slopes would drag the median to 0.
 */
export function theilSenSlope(xs: readonly number[], ys: readonly number[], minDx: number): number {
  const slopes: number[] = [];
  for (let a = 0; a < xs.length; a++) {
    if (!Number.isFinite(ys[a])) continue;
    for (let b = a + 1; b < xs.length; b++) {
      if (!Number.isFinite(ys[b])) continue;
      const dx = xs[b] - xs[a];
      if (Math.abs(dx) >= minDx) slopes.push((ys[b] - ys[a]) / dx);
    }
  }
  return median(slopes);
}

/** A region behind the boat: distances d from fromM to toM behind the reference point. */
export interface BehindOptions {
  fromM: number;
  toM: number;
  /** Where d is measured from: metres ahead of the boat's position (default 0). */
  apexAheadM?: number;
  /** Keep this far from the domain's edge (the absorbing band); default 0. */
  marginM?: number;
  /** Sample spacing along the track and across it (m); default half a cell. */
  stepM?: number;
}

/**
 * |h| on a boat-frame grid behind the reference point: row r is d = d0 + r·step, column c is
 * lateral y = (c − half)·step (port negative); NaN off the domain and beyond `maxAngleDeg`
 * from the track.
 */
function sampleBehind(
  f: WaterField,
  boat: Pose,
  d0: number,
  d1: number,
  step: number,
  maxAngleDeg: number,
  maxLateralM: number,
  apexAheadM: number,
  marginM: number,
): { ds: number[]; ys: number[]; abs: Float64Array } {
  const rows = Math.max(1, Math.floor((d1 - d0) / step + 1e-9) + 1);
  const tanMax = Math.tan(Math.min(maxAngleDeg, 89.9) / DEG);
  const yMax = Math.min(maxLateralM, d1 * tanMax);
  const half = Math.ceil(yMax / step);
  const cols = 2 * half + 1;
  const ds: number[] = [];
  const ys: number[] = [];
  for (let c = 0; c < cols; c++) ys.push((c - half) * step);
  const abs = new Float64Array(rows * cols).fill(Number.NaN);
  for (let r = 0; r < rows; r++) {
    const d = d0 + r * step;
    ds.push(d);
    const lim = Math.min(maxLateralM, Math.max(0, d) * tanMax);
    for (let c = 0; c < cols; c++) {
      if (Math.abs(ys[c]) > lim + 1e-9) continue;
      const p = boatToWorld(boat, apexAheadM - d, ys[c]);
      abs[r * cols + c] = Math.abs(sampleHeight(f, p.x, p.z, marginM));
    }
  }
  return { ds, ys, abs };
}

export interface AngleOptions extends BehindOptions {
  /** The envelope: |h| is maximised over this length along the track (m); default 2. */
  windowM?: number;
  /** Look no wider than this from the track (degrees); default 60. */
  maxAngleDeg?: number;
  /** …nor further to the side than this (m); default unlimited. */
  maxLateralM?: number;
  /** Leave out this band either side of the track (m); default 0. */
  minLateralM?: number;
}

export interface AngleResult {
  /** The angle of largest amplitude: the slope of the ridge's offset against d, both sides averaged (degrees). */
  angleDeg: number;
  starboardDeg: number;
  portDeg: number;
  /** The median over d of atan(|offset| / d), both sides averaged: depends on where d is measured from. */
  medianDeg: number;
  /** Per distance: d (m), the ridge's offset to starboard and to port (m, both ≥ 0) and the envelope there. */
  ridge: { d: number; starboardM: number; portM: number; starboardAmp: number; portAmp: number }[];
}

/**
 * The angle of largest amplitude (Kelvin's cusp line, a Mach cone's edge): for each d behind
 * the reference point within [fromM, toM], the lateral offset, on each side, where the envelope
 * of |h| (its maximum over `windowM` along the track, which takes out the crests' phase) is
 * largest. The angle is the slope of that offset against d (a Theil–Sen fit, so it does not
 * depend on where the V's apex lies, and ignores the odd distance where the largest value sits
 * elsewhere), in degrees, the mean of port's and starboard's.
 */
export function largestAmplitudeAngle(f: WaterField, boat: Pose, o: AngleOptions): AngleResult {
  const step = o.stepM ?? f.cellSizeM / 2;
  const win = o.windowM ?? 2;
  const apex = o.apexAheadM ?? 0;
  const halfWin = Math.max(0, Math.round(win / 2 / step));
  const d0 = o.fromM - halfWin * step;
  const d1 = o.toM + halfWin * step;
  const g = sampleBehind(f, boat, d0, d1, step, o.maxAngleDeg ?? 60, o.maxLateralM ?? Infinity, apex, o.marginM ?? 0);
  const cols = g.ys.length;
  const half = (cols - 1) >> 1;
  const minLat = o.minLateralM ?? 0;
  const ridge: AngleResult['ridge'] = [];
  for (let r = halfWin; r < g.ds.length - halfWin; r++) {
    const d = g.ds[r];
    if (d < o.fromM - 1e-9 || d > o.toM + 1e-9) continue;
    let bestS = -1, bestSy = Number.NaN, bestP = -1, bestPy = Number.NaN;
    for (let c = 0; c < cols; c++) {
      const y = g.ys[c];
      if (Math.abs(y) < minLat) continue;
      // The envelope: the largest |h| within the window along the track, this column.
      let e = -1;
      for (let q = r - halfWin; q <= r + halfWin; q++) {
        const v = g.abs[q * cols + c];
        if (v > e) e = v;
      }
      if (!(e >= 0)) continue;
      if (c > half && e > bestS) (bestS = e), (bestSy = y);
      if (c < half && e > bestP) (bestP = e), (bestPy = -y);
      if (c === half && minLat === 0) {
        if (e > bestS) (bestS = e), (bestSy = 0);
        if (e > bestP) (bestP = e), (bestPy = 0);
      }
    }
    ridge.push({ d, starboardM: bestSy, portM: bestPy, starboardAmp: bestS, portAmp: bestP });
  }
  const ds = ridge.map((p) => p.d);
  const minDx = (o.toM - o.fromM) / 3;
  const starboardDeg = Math.atan(theilSenSlope(ds, ridge.map((p) => p.starboardM), minDx)) * DEG;
  const portDeg = Math.atan(theilSenSlope(ds, ridge.map((p) => p.portM), minDx)) * DEG;
  const medS = median(ridge.map((p) => Math.atan2(p.starboardM, p.d) * DEG));
  const medP = median(ridge.map((p) => Math.atan2(p.portM, p.d) * DEG));
  return { angleDeg: 0.5 * (starboardDeg + portDeg), starboardDeg, portDeg, medianDeg: 0.5 * (medS + medP), ridge };
}

export interface WedgeOptions extends BehindOptions {
  /** Disturbed: |h| at least this fraction of the largest |h| in the region; default 0.05. */
  threshold?: number;
  /** Search this wide from the track (degrees); default 80. */
  maxAngleDeg?: number;
}

export interface WedgeResult {
  /** The widest angle from the track, seen from the reference point, at which |h| ≥ threshold·peak (degrees). */
  edgeDeg: number;
  starboardDeg: number;
  portDeg: number;
  /** The 90th percentile over d (of both sides' widest angle): the edge without its worst distance. */
  p90Deg: number;
  /** The largest |h| in the region (m), and the threshold it gave. */
  peakM: number;
  thresholdM: number;
  /** The narrowest angle the search could see at every d (the domain's edge cuts it far behind). */
  searchedDeg: number;
  /** The distance at which the widest angle was found. */
  atM: number;
  /**
   * The edge's slope: the Theil–Sen fit of the widest offset against d, both sides averaged
   * (degrees). Like largestAmplitudeAngle's, it does not depend on where the apex is: for a sharp
   * front (a Mach cone) it is the front's angle, where edgeDeg also carries the blur near the hull.
   */
  fitDeg: number;
}

/**
 * How wide the disturbed water reaches: for each d within [fromM, toM] behind the reference
 * point (put it at the V's apex, the bow, for a wedge), the widest lateral offset, each side,
 * where |h| is at least `threshold` times the largest |h| of the whole region; its angle
 * atan(offset / d). Returns the largest over d and sides (and the 90th percentile).
 */
export function wedgeEdgeAngle(f: WaterField, boat: Pose, o: WedgeOptions): WedgeResult {
  const step = o.stepM ?? f.cellSizeM / 2;
  const maxAngle = o.maxAngleDeg ?? 80;
  const g = sampleBehind(f, boat, o.fromM, o.toM, step, maxAngle, Infinity, o.apexAheadM ?? 0, o.marginM ?? 0);
  const cols = g.ys.length;
  let peak = 0;
  for (const v of g.abs) if (v > peak) peak = v;
  const thr = (o.threshold ?? 0.05) * peak;
  let edge = 0, edgeS = 0, edgeP = 0, at = Number.NaN, searched = maxAngle;
  const perRow: number[] = [];
  const rowD: number[] = [], rowS: number[] = [], rowP: number[] = [];
  for (let r = 0; r < g.ds.length; r++) {
    const d = g.ds[r];
    if (d <= 0) continue;
    let wideS = 0, wideP = 0, seenS = 0, seenP = 0;
    for (let c = 0; c < cols; c++) {
      const v = g.abs[r * cols + c];
      if (Number.isNaN(v)) continue;
      const y = g.ys[c];
      if (y >= 0) seenS = Math.max(seenS, y);
      else seenP = Math.max(seenP, -y);
      if (v >= thr && peak > 0) {
        if (y >= 0) wideS = Math.max(wideS, y);
        else wideP = Math.max(wideP, -y);
      }
    }
    searched = Math.min(searched, Math.atan2(Math.min(seenS, seenP), d) * DEG);
    rowD.push(d);
    rowS.push(wideS);
    rowP.push(wideP);
    const aS = Math.atan2(wideS, d) * DEG, aP = Math.atan2(wideP, d) * DEG;
    edgeS = Math.max(edgeS, aS);
    edgeP = Math.max(edgeP, aP);
    perRow.push(Math.max(aS, aP));
    if (Math.max(aS, aP) > edge) (edge = Math.max(aS, aP)), (at = d);
  }
  perRow.sort((p, q) => p - q);
  const p90 = perRow.length ? perRow[Math.min(perRow.length - 1, Math.floor(0.9 * perRow.length))] : Number.NaN;
  const minDx = (o.toM - o.fromM) / 3;
  const fitDeg = 0.5 * (Math.atan(theilSenSlope(rowD, rowS, minDx)) + Math.atan(theilSenSlope(rowD, rowP, minDx))) * DEG;
  return { edgeDeg: edge, starboardDeg: edgeS, portDeg: edgeP, p90Deg: p90, peakM: peak, thresholdM: thr, searchedDeg: searched, atM: at, fitDeg };
}

/**
 * Zero crossings of samples ys at xs, with hysteresis: the sign only counts as changed once |y|
 * passes `eps`, so the wiggles of a flat stretch make no crossings. Each crossing is placed by
 * linear interpolation at the last sign change between the two samples that passed eps.
 */
export function zeroCrossings(xs: ArrayLike<number>, ys: ArrayLike<number>, eps: number): number[] {
  const out: number[] = [];
  let sign = 0;
  let last = -1; // the last sample that set the sign
  for (let k = 0; k < ys.length; k++) {
    const y = ys[k];
    if (!Number.isFinite(y) || Math.abs(y) <= eps) continue;
    const s = y > 0 ? 1 : -1;
    if (sign !== 0 && s !== sign) {
      let at = Number.NaN;
      for (let q = k; q > last; q--) {
        const a = ys[q - 1], b = ys[q];
        if (Number.isFinite(a) && Number.isFinite(b) && (a === 0 || Math.sign(a) !== Math.sign(b))) {
          at = a === b ? xs[q - 1] : xs[q - 1] + ((xs[q] - xs[q - 1]) * a) / (a - b);
          break;
        }
      }
      if (Number.isFinite(at)) out.push(at);
    }
    sign = s;
    last = k;
  }
  return out;
}

export interface TrackOptions extends BehindOptions {
  /** Average h over this half-width either side of the track (m); default 0 (on the line). */
  halfWidthM?: number;
  /** Hysteresis of the crossings, a fraction of the largest |h| on the line; default 0.05. */
  hysteresis?: number;
  /**
   * Smooth the line with a Gaussian of this σ along the track first (m); default 0 (none). A
   * wave of wavelength λ keeps exp(−(2πσ/λ)²/2) of its amplitude and its crossings where they
   * were, so σ = λ/6 keeps 58 % of a wave of λ and 0.02 % of one of λ/4: that separates the
   * transverse waves from the short divergent ones that cross the track at high speed.
   */
  lowPassM?: number;
  /**
   * And take out what a Gaussian of this σ leaves (m); default 0 (only the linear trend is
   * removed). σ = λ/2 keeps 99 % of a wave of λ, 71 % of one of 2λ and 7 % of one of 8λ: the
   * slow swell of the near field under the waves.
   */
  highPassM?: number;
}

export interface TrackResult {
  /** The wavelength along the track: the median distance from a crossing to the next but one (m); NaN for fewer than 3 crossings. */
  spacingM: number;
  /** The mean wavelength, 2·(last − first)/(crossings − 1) (m): every crossing counts, the odd one too. */
  meanSpacingM: number;
  /** The mean distance between successive crests (maxima between crossings), NaN for fewer than 2. */
  crestSpacingM: number;
  /** Distances behind the reference point of the zero crossings and of the crests (m). */
  crossings: number[];
  crests: number[];
  /** The largest |h| on the line after the filtering (m). */
  peakM: number;
}

/** Gaussian smoothing of evenly spaced samples (σ in samples), renormalised near the ends. */
function smooth(ys: readonly number[], sigmaSamples: number): number[] {
  const reach = Math.ceil(3 * sigmaSamples);
  const w: number[] = [];
  for (let q = -reach; q <= reach; q++) w.push(Math.exp(-(q * q) / (2 * sigmaSamples * sigmaSamples)));
  return ys.map((_, k) => {
    let s = 0, sw = 0;
    for (let q = -reach; q <= reach; q++) {
      const v = ys[k + q];
      if (v === undefined) continue;
      s += w[q + reach] * v;
      sw += w[q + reach];
    }
    return s / sw;
  });
}

/**
 * The crests along the track: h sampled on the line behind the reference point (averaged over
 * ±halfWidthM across it) from fromM to toM, its linear trend removed (a set-down, or the boat's
 * own trough), optionally band-passed (lowPassM, highPassM), then the zero crossings. A wave of
 * wavelength λ crosses zero every λ/2; the wavelength is the median distance from a crossing to
 * the next but one, so that a stray pair of crossings near the hull does not shift it.
 */
export function crestSpacingAlongTrack(f: WaterField, boat: Pose, o: TrackOptions): TrackResult {
  const step = o.stepM ?? f.cellSizeM / 4;
  const apex = o.apexAheadM ?? 0;
  const hw = o.halfWidthM ?? 0;
  const lat: number[] = [0];
  for (let y = step; y <= hw + 1e-9; y += step) lat.push(y, -y);
  const xs: number[] = [];
  let ys: number[] = [];
  for (let d = o.fromM; d <= o.toM + 1e-9; d += step) {
    let s = 0, n = 0;
    for (const y of lat) {
      const p = boatToWorld(boat, apex - d, y);
      const h = sampleHeight(f, p.x, p.z, o.marginM ?? 0);
      if (Number.isFinite(h)) (s += h), n++;
    }
    if (!n) continue;
    xs.push(d);
    ys.push(s / n);
  }
  const m = xs.length;
  if (m < 3) return { spacingM: Number.NaN, meanSpacingM: Number.NaN, crestSpacingM: Number.NaN, crossings: [], crests: [], peakM: 0 };
  // Remove the least-squares line.
  const mx = xs.reduce((a, b) => a + b, 0) / m, my = ys.reduce((a, b) => a + b, 0) / m;
  let sxy = 0, sxx = 0;
  for (let k = 0; k < m; k++) (sxy += (xs[k] - mx) * (ys[k] - my)), (sxx += (xs[k] - mx) ** 2);
  const slope = sxx > 0 ? sxy / sxx : 0;
  ys = ys.map((y, k) => y - my - slope * (xs[k] - mx));
  if ((o.lowPassM ?? 0) > 0) ys = smooth(ys, o.lowPassM! / step);
  if ((o.highPassM ?? 0) > 0) {
    const slow = smooth(ys, o.highPassM! / step);
    ys = ys.map((y, k) => y - slow[k]);
  }
  const r = ys;
  const peak = r.reduce((a, v) => Math.max(a, Math.abs(v)), 0);
  const crossings = zeroCrossings(xs, r, (o.hysteresis ?? 0.05) * peak);
  const full: number[] = [];
  for (let k = 0; k + 2 < crossings.length; k++) full.push(crossings[k + 2] - crossings[k]);
  const spacingM = median(full);
  const meanSpacingM = crossings.length >= 3 ? (2 * (crossings[crossings.length - 1] - crossings[0])) / (crossings.length - 1) : Number.NaN;
  // Crests: the highest sample between two crossings where the residual is positive, refined by a parabola.
  const crests: number[] = [];
  for (let c = 0; c + 1 < crossings.length; c++) {
    let best = -1, bv = -Infinity;
    for (let k = 0; k < m; k++) if (xs[k] > crossings[c] && xs[k] < crossings[c + 1] && r[k] > bv) (bv = r[k]), (best = k);
    if (best <= 0 || best >= m - 1 || bv <= 0) continue;
    const a = r[best - 1], b = r[best], cc = r[best + 1];
    const den = a - 2 * b + cc;
    crests.push(xs[best] + (den !== 0 ? (0.5 * (a - cc)) / den : 0) * (xs[best + 1] - xs[best]));
  }
  const crestSpacingM = crests.length >= 2 ? (crests[crests.length - 1] - crests[0]) / (crests.length - 1) : Number.NaN;
  return { spacingM, meanSpacingM, crestSpacingM, crossings, crests, peakM: peak };
}

/** A boat-frame box: along from alongFromM to alongToM (negative: behind the boat's position), |lateral| ≤ halfWidthM. */
export interface BoatRegion {
  alongFromM: number;
  alongToM: number;
  halfWidthM: number;
}

export interface EnergyResult {
  /** Σ (v² + g·h²)·cell area over the cells whose centres lie in the region (m⁴/s²). */
  energy: number;
  /** Its parts: Σ g·h²·area and Σ v²·area. */
  potential: number;
  kinetic: number;
  cells: number;
}

/**
 * A wave-energy measure of a boat-frame region: Σ (v² + g·h²) over its cells, times the cell
 * area. g·h² is twice the potential energy per unit area and density; for a deep-water wave of
 * wavenumber k the kinetic part is v²/k per unit area (v the surface's vertical velocity), so
 * v² stands for it exactly at k = 1 /m (λ ≈ 6 m) and is a proxy elsewhere. For comparing two
 * regions of the same water, which is what the tests do, that is enough.
 */
export function energyIn(f: WaterField, boat: Pose, region: BoatRegion): EnergyResult {
  const n = f.size;
  const area = f.cellSizeM * f.cellSizeM;
  let pot = 0, kin = 0, cells = 0;
  // Only the cells in the region's bounding box.
  const corners = [
    boatToWorld(boat, region.alongFromM, -region.halfWidthM),
    boatToWorld(boat, region.alongFromM, region.halfWidthM),
    boatToWorld(boat, region.alongToM, -region.halfWidthM),
    boatToWorld(boat, region.alongToM, region.halfWidthM),
  ];
  const i0 = Math.max(0, Math.floor((Math.min(...corners.map((c) => c.x)) - f.originX) / f.cellSizeM));
  const i1 = Math.min(n - 1, Math.ceil((Math.max(...corners.map((c) => c.x)) - f.originX) / f.cellSizeM));
  const j0 = Math.max(0, Math.floor((Math.min(...corners.map((c) => c.z)) - f.originZ) / f.cellSizeM));
  const j1 = Math.min(n - 1, Math.ceil((Math.max(...corners.map((c) => c.z)) - f.originZ) / f.cellSizeM));
  for (let j = j0; j <= j1; j++) {
    for (let i = i0; i <= i1; i++) {
      const b = worldToBoat(boat, f.originX + i * f.cellSizeM, f.originZ + j * f.cellSizeM);
      // A nanometre of slack, so that cell centres on the box's edges count whatever the heading's rounding.
      const e = 1e-9;
      if (b.alongM < region.alongFromM - e || b.alongM > region.alongToM + e || Math.abs(b.lateralM) > region.halfWidthM + e) continue;
      const k = j * n + i;
      const h = f.height[k];
      const v = f.velocity ? f.velocity[k] : 0;
      pot += G * h * h * area;
      kin += v * v * area;
      cells++;
    }
  }
  return { energy: pot + kin, potential: pot, kinetic: kin, cells };
}

export interface WakeMatch {
  /** Σ a·b / √(Σ a² · Σ b²) over the samples: 1 for the same pattern at any scale, 0 for unrelated. */
  correlation: number;
  /** √(Σ (a − b)² / Σ b²): how far a is from b, relative to b. */
  relativeRms: number;
  /** The rms heights of a and b (m), and the samples both had. */
  rmsAM: number;
  rmsBM: number;
  samples: number;
}

/**
 * Two wakes compared point by point in their boats' frames: field a behind boat a against field b
 * behind boat b, sampled (bilinear) on the same boat-frame grid over a region (along −toM …
 * −fromM, across ±halfWidthM, every stepM, default a quarter of a's cell), each kept `marginM`
 * from its own domain's edge. Boats at different sub-cell positions compare fairly.
 */
export function compareWakes(
  a: WaterField,
  boatA: Pose,
  b: WaterField,
  boatB: Pose,
  region: BoatRegion & { stepM?: number; marginAM?: number; marginBM?: number },
): WakeMatch {
  const step = region.stepM ?? a.cellSizeM / 4;
  let aa = 0, bb = 0, ab = 0, dd = 0, samples = 0;
  for (let along = region.alongFromM; along <= region.alongToM + 1e-9; along += step) {
    for (let y = -region.halfWidthM; y <= region.halfWidthM + 1e-9; y += step) {
      const pa = boatToWorld(boatA, along, y), pb = boatToWorld(boatB, along, y);
      const ha = sampleHeight(a, pa.x, pa.z, region.marginAM ?? 0), hb = sampleHeight(b, pb.x, pb.z, region.marginBM ?? 0);
      if (!Number.isFinite(ha) || !Number.isFinite(hb)) continue;
      aa += ha * ha;
      bb += hb * hb;
      ab += ha * hb;
      dd += (ha - hb) ** 2;
      samples++;
    }
  }
  return {
    correlation: aa > 0 && bb > 0 ? ab / Math.sqrt(aa * bb) : Number.NaN,
    relativeRms: bb > 0 ? Math.sqrt(dd / bb) : Number.NaN,
    rmsAM: samples ? Math.sqrt(aa / samples) : Number.NaN,
    rmsBM: samples ? Math.sqrt(bb / samples) : Number.NaN,
    samples,
  };
}

export interface RadialProfile {
  /** Each bin's mean radius (m) and mean height (m), and how many cells it holds. */
  r: number[];
  h: number[];
  count: number[];
}

/**
 * The azimuthal average of h around world point (cx, cz): cells binned by their centre's
 * distance in bins of `drM` (default half a cell) out to `maxRM`; each bin reports the mean
 * distance of its cells, not its nominal middle. Empty bins are left out.
 */
export function radialProfile(f: WaterField, cx: number, cz: number, maxRM: number, drM = f.cellSizeM / 2): RadialProfile {
  const bins = Math.ceil(maxRM / drM);
  const sr = new Float64Array(bins), sh = new Float64Array(bins), cnt = new Float64Array(bins);
  const n = f.size;
  const reach = Math.ceil(maxRM / f.cellSizeM) + 1;
  const ci = Math.round((cx - f.originX) / f.cellSizeM), cj = Math.round((cz - f.originZ) / f.cellSizeM);
  for (let j = Math.max(0, cj - reach); j <= Math.min(n - 1, cj + reach); j++) {
    for (let i = Math.max(0, ci - reach); i <= Math.min(n - 1, ci + reach); i++) {
      const r = Math.hypot(f.originX + i * f.cellSizeM - cx, f.originZ + j * f.cellSizeM - cz);
      const b = Math.floor(r / drM);
      if (b >= bins) continue;
      sr[b] += r;
      sh[b] += f.height[j * n + i];
      cnt[b]++;
    }
  }
  const out: RadialProfile = { r: [], h: [], count: [] };
  for (let b = 0; b < bins; b++) {
    if (!cnt[b]) continue;
    out.r.push(sr[b] / cnt[b]);
    out.h.push(sh[b] / cnt[b]);
    out.count.push(cnt[b]);
  }
  return out;
}

export interface RingOptions {
  /** How far out to average (m); default 1.5 × the radius asked for, plus 10 m. */
  maxRM?: number;
  /** Hysteresis of the crossings, a fraction of the profile's largest |h| beyond minRM; default 0.01. */
  hysteresis?: number;
  /** Ignore the profile inside this radius (m); default 1 m (a handful of cells, too few to average). */
  minRM?: number;
  /** A profile already computed (radialProfile) to reuse. */
  profile?: RadialProfile;
}

export interface RingResult {
  /** The radius the wavelength belongs to (m): the geometric mean of the span's ends, see ringWavelengthAt. */
  rM: number;
  /** The local wavelength there (m); NaN where no full wave lies around the radius. */
  wavelengthM: number;
  /** The crossings of the profile (m). */
  crossings: number[];
}

/**
 * The local wavelength of an axisymmetric field around (cx, cz) at radius rM: the azimuthally
 * averaged profile's zero crossings c₀ < c₁ < …; a crossing's neighbours c_{k−1}, c_{k+1} are one
 * wavelength apart, λ = c_{k+1} − c_{k−1}. That full wave is reported at r = √(c_{k−1}·c_{k+1}),
 * and the span chosen is the one whose r is nearest rM. Why the geometric mean: where the
 * wavelength varies with r, as in the Cauchy–Poisson rings (λ = 8πr²/(g t²)), one wave's span
 * belongs at some point inside it; for λ ∝ r² that point is exactly the geometric mean of its
 * ends, while the arithmetic one is 10–15 % off when λ is most of r. For a uniform wavelength
 * the choice makes no difference.
 */
export function ringWavelengthAt(f: WaterField, centre: { x: number; z: number }, rM: number, o: RingOptions = {}): RingResult {
  const minR = o.minRM ?? 1;
  const p = o.profile ?? radialProfile(f, centre.x, centre.z, o.maxRM ?? 1.5 * rM + 10);
  const xs: number[] = [], ys: number[] = [];
  for (let k = 0; k < p.r.length; k++) if (p.r[k] >= minR) xs.push(p.r[k]), ys.push(p.h[k]);
  const peak = ys.reduce((a, v) => Math.max(a, Math.abs(v)), 0);
  const c = zeroCrossings(xs, ys, (o.hysteresis ?? 0.01) * peak);
  let best = -1, bestD = Infinity;
  for (let k = 1; k + 1 < c.length; k++) {
    const r = Math.sqrt(c[k - 1] * c[k + 1]);
    if (Math.abs(r - rM) < bestD) (bestD = Math.abs(r - rM)), (best = k);
  }
  if (best < 0) return { rM: Number.NaN, wavelengthM: Number.NaN, crossings: c };
  return { rM: Math.sqrt(c[best - 1] * c[best + 1]), wavelengthM: c[best + 1] - c[best - 1], crossings: c };
}

/** One full wave of a ring profile: between crossings c_{k−1} and c_{k+1}, placed at √(c_{k−1}·c_{k+1}). */
export interface RingSpan {
  rM: number;
  wavelengthM: number;
}

/** Every full wave of the profile's crossings (see ringWavelengthAt for where each is placed). */
export function ringSpans(crossings: readonly number[]): RingSpan[] {
  const out: RingSpan[] = [];
  for (let k = 1; k + 1 < crossings.length; k++) {
    out.push({ rM: Math.sqrt(crossings[k - 1] * crossings[k + 1]), wavelengthM: crossings[k + 1] - crossings[k - 1] });
  }
  return out;
}

export interface DispersionCheck {
  /** The spans whose Cauchy–Poisson wavelength at their radius lies within [minLambdaM, maxLambdaM], with measured / expected. */
  spans: (RingSpan & { expectedM: number; ratio: number })[];
  /** All the profile's crossings (m). */
  crossings: number[];
  /** The profile's largest |h| beyond minRM, and where. */
  peak: { rM: number; heightM: number };
  /** Its highest crest (largest positive h) beyond minRM, and where. */
  crest: { rM: number; heightM: number };
  /** The outermost radius where |h| is still 5 % of the peak's (m): where the rings end. */
  frontM: number;
}

/**
 * The Cauchy–Poisson test of a ring field t seconds after a hump was let go at (cx, cz): every
 * full wave of the azimuthally averaged profile whose expected wavelength 8πr²/(g t²) at its
 * radius lies within [minLambdaM, maxLambdaM], with its measured wavelength and the ratio.
 * Waves are looked for out to the radius where λ = 2·maxLambdaM (plus the span), so that the
 * last one wanted has its far crossing.
 */
export function ringDispersion(
  f: WaterField,
  centre: { x: number; z: number },
  tS: number,
  o: { minLambdaM: number; maxLambdaM: number; maxRM?: number; hysteresis?: number; minRM?: number },
): DispersionCheck {
  const maxR = o.maxRM ?? cauchyPoissonRadius(2 * o.maxLambdaM, tS) + 2 * o.maxLambdaM;
  const profile = radialProfile(f, centre.x, centre.z, maxR);
  const ring = ringWavelengthAt(f, centre, 0, { profile, hysteresis: o.hysteresis, minRM: o.minRM });
  const spans = ringSpans(ring.crossings)
    .map((s) => ({ ...s, expectedM: cauchyPoissonWavelength(s.rM, tS) }))
    .filter((s) => s.expectedM >= o.minLambdaM && s.expectedM <= o.maxLambdaM)
    .map((s) => ({ ...s, ratio: s.wavelengthM / s.expectedM }));
  const minR = o.minRM ?? 1;
  const peak = ringPeak(profile, minR);
  let crest = { rM: Number.NaN, heightM: 0 }, frontM = Number.NaN;
  for (let k = 0; k < profile.r.length; k++) {
    if (profile.r[k] < minR) continue;
    if (profile.h[k] > crest.heightM) crest = { rM: profile.r[k], heightM: profile.h[k] };
    if (Math.abs(profile.h[k]) >= 0.05 * Math.abs(peak.heightM)) frontM = profile.r[k];
  }
  return { spans, crossings: ring.crossings, peak, crest, frontM };
}

/** The radius (m) of the largest |h| of a radial profile beyond minRM, and that height (m, signed). */
export function ringPeak(p: RadialProfile, minRM = 1): { rM: number; heightM: number } {
  let best = -1;
  for (let k = 0; k < p.r.length; k++) if (p.r[k] >= minRM && (best < 0 || Math.abs(p.h[k]) > Math.abs(p.h[best]))) best = k;
  return best < 0 ? { rM: Number.NaN, heightM: 0 } : { rM: p.r[best], heightM: p.h[best] };
}

/** Deep water's Cauchy–Poisson rings: the local wavelength (m) at radius r (m), t seconds after a small hump was let go. */
export function cauchyPoissonWavelength(rM: number, tS: number): number {
  return (8 * Math.PI * rM * rM) / (G * tS * tS);
}

/** …and the radius at which the wavelength is λ (m). */
export function cauchyPoissonRadius(wavelengthM: number, tS: number): number {
  return Math.sqrt((wavelengthM * G * tS * tS) / (8 * Math.PI));
}

/** Kelvin's angle, asin(1/3) ≈ 19.47° (degrees). */
export const KELVIN_DEG = Math.asin(1 / 3) * DEG;

/** The wavelength (m) of the transverse waves behind a boat at U m/s: 2πU²/g. */
export function transverseWavelength(speedMps: number): number {
  return (2 * Math.PI * speedMps * speedMps) / G;
}

/** The mean height (m) over the whole domain: the volume over its area. */
export function meanLevel(f: WaterField): number {
  let s = 0;
  for (let k = 0; k < f.height.length; k++) s += f.height[k];
  return s / f.height.length;
}
