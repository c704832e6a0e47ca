/**
 * The hull's footprint on the water: how deep (m) the hull reaches below the still waterline at
 * a point given in the boat's frame. A smooth analytic shape (pointed bow, full stern), so the
 * forcing has no sharp edges to ring; shaders/hull.glsl is the same function for the GPU.
 */
export interface HullShape {
  /** Half the waterline length (m). */
  halfLengthM: number;
  /** Half the beam (m). */
  halfBeamM: number;
  /** Draft at the keel (m). */
  draftM: number;
}

export const DEFAULT_HULL: HullShape = { halfLengthM: 2.2, halfBeamM: 0.85, draftM: 0.3 };

/**
 * The waterplane's half-width (m) at `s`, a fraction of the half length (−1 the stern, 1 the
 * bow): toward the bow it narrows to a point, toward the stern it stays full to the transom.
 * The buoyancy's points (src/world/buoyancy.ts) spread over the same plan.
 */
export function hullHalfWidth(hull: HullShape, s: number): number {
  const s2 = s * s;
  const fa = s > 0 ? 1 - s2 : 1 - s2 * s2 * s2;
  return hull.halfBeamM * Math.sqrt(Math.max(fa, 0));
}

/** Depth below the waterline at (forward, starboard) metres from the hull's centre; 0 outside. */
export function hullDepth(hull: HullShape, forwardM: number, starboardM: number): number {
  // Guarded as in shaders/hull.glsl; HULL_LIMITS keeps real footprints far from the guards.
  const s = forwardM / Math.max(hull.halfLengthM, 1e-3);
  if (s <= -1 || s >= 1) return 0;
  const s2 = s * s;
  const w = hullHalfWidth(hull, s);
  if (w < 1e-4) return 0;
  const q = starboardM / Math.max(w, 1e-4);
  const across = 1 - q * q;
  if (across <= 0) return 0;
  // The forefoot rises toward the stem.
  const keel = s > 0 ? 1 - 0.6 * s2 : 1;
  return hull.draftM * across * keel;
}

/** A boat pose as the sim uses it: position relative to the domain's texel (0,0) centre. */
export interface HullPose {
  x: number;
  z: number;
  headingRad: number;
}

/** Depth at a point (relative to the same origin as the pose). */
export function hullDepthAt(hull: HullShape, pose: HullPose, x: number, z: number): number {
  const rx = x - pose.x;
  const rz = z - pose.z;
  const c = Math.cos(pose.headingRad);
  const s = Math.sin(pose.headingRad);
  // forward = (-sin h, -cos h), starboard = (cos h, -sin h)
  const fwd = -rx * s - rz * c;
  const stb = rx * c - rz * s;
  return hullDepth(hull, fwd, stb);
}

/**
 * What a model's hull may be for the water to carry it: its waterline length (along z), beam
 * (along x) and draft (how far the keel reaches below y = 0). A flat model gave a zero length
 * and 0/0 in the sim; a model reaching 70 m down was taken as a 70 m-deep hull and made 63 m
 * waves. Boats from a dinghy to a large yacht fit; the draft of a displacement hull is well
 * under a fifth of its length.
 */
export const HULL_LIMITS = {
  lengthM: { min: 1, max: 30 },
  /** Beam relative to length: a hull is longer than it is wide. */
  beamPerLength: { min: 0.05, max: 1 },
  /** Draft relative to length. */
  draftPerLength: { max: 0.2 },
} as const;

/** Units a model too long to be in metres may be in, and their size in metres. */
const UNITS: readonly (readonly [string, number])[] = [
  ['millimetres', 0.001],
  ['centimetres', 0.01],
  ['inches', 0.0254],
  ['feet', 0.3048],
];

/** The model's axis-aligned box, as ObjMesh gives it. */
export interface HullBounds {
  min: ArrayLike<number>;
  max: ArrayLike<number>;
}

/**
 * The waterline footprint of a hull with these bounds (the OBJ's outer hull): a little inside
 * its extremes (the bow rakes, the sheer flares), as deep as the keel reaches below y = 0.
 * @throws {RangeError} saying what is wrong when the box is not a hull within HULL_LIMITS.
 */
export function hullFromBounds(b: HullBounds): HullShape {
  const length = b.max[2] - b.min[2];
  const beam = b.max[0] - b.min[0];
  const height = b.max[1] - b.min[1];
  const depth = -b.min[1];
  const L = HULL_LIMITS;
  const m = (v: number) => `${Number.isFinite(v) ? +v.toPrecision(3) : v} m`;
  if (![length, beam, depth].every(Number.isFinite)) throw new RangeError('its bounding box is not finite');
  // What the numbers suggest went wrong, where they suggest something. Up y and shortest
  // along z (a motor boat's beam along x, its length along y): exported with z up. Longer along
  // x than z: turned, its bow along x. A sailing boat's mast stands tallest along y without
  // either (its length along z is still longer than its beam).
  const zUp = height > length && height >= beam && length <= beam;
  const hint = zUp
    ? `; it is longest along y (${m(height)}) and shortest along z (${m(length)}): was it exported with z up? Its bow must point to −z with y up`
    : beam > length
      ? `; it is longer along x (${m(beam)}) than along z (${m(length)}): its bow must point to −z (turn it a quarter about y)`
      : '';
  const units = (v: number) => {
    const fits = UNITS.filter(([, f]) => v * f >= L.lengthM.min && v * f <= L.lengthM.max).map(([name, f]) => `${name} (×${f}: ${m(v * f)})`);
    return fits.length > 0 ? `; if it is in ${fits.join(' or ')}, scale it to metres` : '';
  };
  if (length < L.lengthM.min || length > L.lengthM.max) {
    const along = hint || (length > L.lengthM.max ? units(length) : '');
    throw new RangeError(`its hull is ${m(length)} long (along z); it must be ${L.lengthM.min}–${L.lengthM.max} m${along}`);
  }
  if (beam < L.beamPerLength.min * length || beam > L.beamPerLength.max * length) {
    throw new RangeError(`its hull is ${m(beam)} wide (along x) for ${m(length)} of length; the beam must be ${L.beamPerLength.min * 100}–${L.beamPerLength.max * 100} % of the length${hint}`);
  }
  if (depth > L.draftPerLength.max * length) {
    throw new RangeError(`its hull reaches ${m(depth)} below the waterline (y = 0) for ${m(length)} of length; the draft can be at most a fifth of the length${hint}`);
  }
  return {
    halfLengthM: (length / 2) * 0.95,
    halfBeamM: (beam / 2) * 0.92,
    draftM: Math.max(0.05, depth),
  };
}

/**
 * The cells a step's hull work touches, from either pose (relative to texel (0,0)'s centre):
 * its half length and three cells beyond (the springs' 5×5 kernel, the stern's trail), as
 * x0, z0, width, height in cells, into `out`; false when none are inside the n × n domain.
 */
export function forcingBox(n: number, cell: number, hull: HullShape, now: HullPose, prev: HullPose, out: [number, number, number, number]): boolean {
  const reach = Math.ceil(hull.halfLengthM / cell) + 3;
  const x0 = Math.max(0, Math.floor(Math.min(now.x, prev.x) / cell) - reach);
  const z0 = Math.max(0, Math.floor(Math.min(now.z, prev.z) / cell) - reach);
  const x1 = Math.min(n, Math.ceil(Math.max(now.x, prev.x) / cell) + reach + 1);
  const z1 = Math.min(n, Math.ceil(Math.max(now.z, prev.z) / cell) + reach + 1);
  out[0] = x0;
  out[1] = z0;
  out[2] = x1 - x0;
  out[3] = z1 - z0;
  return x1 > x0 && z1 > z0;
}
