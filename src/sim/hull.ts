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

/** Depth below the waterline at (forward, starboard) metres from the hull's centre; 0 outside. */
export function hullDepth(hull: HullShape, forwardM: number, starboardM: number): number {
  const s = forwardM / hull.halfLengthM;
  if (s <= -1 || s >= 1) return 0;
  const s2 = s * s;
  // Toward the bow the waterplane narrows to a point; toward the stern it stays full to the transom.
  const fa = s > 0 ? 1 - s2 : 1 - s2 * s2 * s2;
  const w = hull.halfBeamM * Math.sqrt(fa);
  if (w < 1e-4) return 0;
  const q = starboardM / w;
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

/** The waterline footprint of a hull with these bounds (the OBJ's outer hull): a little inside its extremes (the bow rakes, the sheer flares), as deep as the keel reaches below y = 0. */
export function hullFromBounds(b: { min: ArrayLike<number>; max: ArrayLike<number> }): HullShape {
  return {
    halfLengthM: ((b.max[2] - b.min[2]) / 2) * 0.95,
    halfBeamM: ((b.max[0] - b.min[0]) / 2) * 0.92,
    draftM: Math.max(0.05, -b.min[1]),
  };
}
