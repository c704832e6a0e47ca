#version 300 es
// Dispersive step, 4 of 4 (src/sim/spectral.ts): real space out. Unpacks (height, velocity)
// from the inverse transform, updates the spray as the springs' step does, and guards the
// state (no NaN, nothing beyond the writeWater ranges).
//   State texture: R height (m) · G vertical velocity (m/s) · B spray (0..1) · A slick (0..1):
//   the smooth band the white water leaves, which outlasts the foam (docs/wake.md).
precision highp float;
precision highp int;

// The inverse transform, the rows' last inverse pass's output (shaders/fft.frag), blocked over
// IN_R layers: cell (i, j) is at layer i / (M/IN_R), texel (i mod M/IN_R, j / 2), RG for even j
// and BA for odd.
uniform highp sampler2DArray uPacked;
uniform int uM;
uniform highp sampler2D uState;  // the state before the step (for the spray)
uniform ivec2 uShift;
uniform float uDt;
uniform vec4 uSpray;        // threshold (m/s), growth (1/s per m/s), decay (1/s), diffusion (per step)
uniform float uCellSize;
// White water (docs/physics.md): steep slopes' foam (slope threshold, growth per unit of slope
// beyond it, 1/s), and the hull's own: the stern's trail (growth 1/s at full strength) and the
// bow's spray at planing speed (growth per m/s the hull's bottom rises into the water).
uniform vec4 uWhite;
// The slick: its decay (1/s) and how much of the foam it takes up (per unit of spray).
uniform vec2 uSlick;
// Hull poses, relative to the new domain's texel (0,0) centre: x, z (m), cos, sin of heading.
uniform vec4 uPoseNow;
uniform vec4 uPosePrev;
// MAX_HEIGHT_M and MAX_SPEED_MPS are defines from src/sim/snapshot.ts's SNAPSHOT_RANGES.

vec4 fetchState(ivec2 p) {
  ivec2 n = textureSize(uState, 0);
  if (p.x < 0 || p.y < 0 || p.x >= n.x || p.y >= n.y) return vec4(0.0);
  return texelFetch(uState, p, 0);
}

#include "hull.glsl"

out vec4 outState;

void main() {
  ivec2 ij = ivec2(gl_FragCoord.xy);
  int w = uM / IN_R;
  vec4 z = texelFetch(uPacked, ivec3(ij.x % w, ij.y / 2, ij.x / w), 0);
  vec2 hv = (ij.y & 1) == 0 ? z.xy : z.zw;
  float h = hv.x;
  float v = hv.y;
  ivec2 src = ij + uShift;
  vec4 c0 = fetchState(src);
  float s0 = c0.b;
  vec4 xp = fetchState(src + ivec2(1, 0));
  vec4 xn = fetchState(src - ivec2(1, 0));
  vec4 zp = fetchState(src + ivec2(0, 1));
  vec4 zn = fetchState(src - ivec2(0, 1));
  float sprayMean = 0.25 * (xp.b + xn.b + zp.b + zn.b);
  float s = s0 + uSpray.w * (sprayMean - s0);
  s += uDt * uSpray.y * max(abs(v) - uSpray.x, 0.0);
  // Foam where the surface is steep, on the crests (a wave breaks at its top): the crests
  // along the wake's arms, left behind as the boat passes (foam stays with the water).
  float slope = length(vec2(xp.r - xn.r, zp.r - zn.r)) / (2.0 * max(uCellSize, 1e-3));
  s += uDt * uWhite.y * max(slope - uWhite.x, 0.0) * clamp(c0.r * 100.0, 0.0, 1.0);
#if FORCING
  // The hull's white water, in its own frame (forward, starboard), from its motion this step.
  vec2 p = vec2(ij) * uCellSize;
  float speed = length(uPoseNow.xy - uPosePrev.xy) / uDt;
  vec2 r = p - uPoseNow.xy;
  float fwd = -r.x * uPoseNow.w - r.y * uPoseNow.z;
  float stb = r.x * uPoseNow.z - r.y * uPoseNow.w;
  // The stern's churned trail: water the hull and the propeller leave behind it, as wide as
  // the transom; the spray field then carries, spreads and fades it (the trail widens behind).
  float aft = (fwd + uHull.x) / max(0.35 * uHull.x, 1e-3);
  float across = stb / max(0.8 * uHull.y, 1e-3);
  s += uDt * uWhite.z * smoothstep(2.0, 7.0, speed) * exp(-aft * aft - across * across);
  // The bow's spray at planing speed: where the bottom meets water it was not in a step ago.
  float rise = max(hullDepthAt(uPoseNow, p) - hullDepthAt(uPosePrev, p), 0.0) / uDt;
  s += uDt * uWhite.w * smoothstep(5.0, 9.0, speed) * rise;
#endif
  s *= 1.0 - uSpray.z * uDt;
  // The slick: taken up from the foam, spread a little (the band widens), fading slowly.
  float k0 = c0.a;
  float k = k0 + uSpray.w * (0.25 * (xp.a + xn.a + zp.a + zn.a) - k0);
  k = max(k, min(1.0, uSlick.y * s)) * (1.0 - uSlick.x * uDt);
  h = isnan(h) || isinf(h) ? 0.0 : clamp(h, -MAX_HEIGHT_M, MAX_HEIGHT_M);
  v = isnan(v) || isinf(v) ? 0.0 : clamp(v, -MAX_SPEED_MPS, MAX_SPEED_MPS);
  s = isnan(s) ? 0.0 : clamp(s, 0.0, 1.0);
  k = isnan(k) ? 0.0 : clamp(k, 0.0, 1.0);
  outState = vec4(h, v, s, k);
}
