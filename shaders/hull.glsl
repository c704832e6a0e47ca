// The hull's footprint: depth (m) below the still waterline. The same function as
// src/sim/hull.ts, which the CPU reference and its test use.
uniform vec3 uHull; // half length, half beam, draft (m)

float hullDepth(float forwardM, float starboardM) {
  // The divisors are guarded so no footprint can give 0/0 (src/sim/hull.ts refuses degenerate
  // hulls before they get here; this is the second line of defence).
  float s = forwardM / max(uHull.x, 1e-3);
  if (s <= -1.0 || s >= 1.0) return 0.0;
  float s2 = s * s;
  float fa = s > 0.0 ? 1.0 - s2 : 1.0 - s2 * s2 * s2;
  float w = uHull.y * sqrt(fa);
  if (w < 1e-4) return 0.0;
  float q = starboardM / max(w, 1e-4);
  float across = 1.0 - q * q;
  if (across <= 0.0) return 0.0;
  float keel = s > 0.0 ? 1.0 - 0.6 * s2 : 1.0;
  return uHull.z * across * keel;
}

// pose = (x, z, cos heading, sin heading), relative to the domain's texel (0,0) centre.
float hullDepthAt(vec4 pose, vec2 p) {
  vec2 r = p - pose.xy;
  float fwd = -r.x * pose.w - r.y * pose.z;
  float stb = r.x * pose.z - r.y * pose.w;
  return hullDepth(fwd, stb);
}
