#version 300 es
// One fixed step of the water (one pass, ping-pong): scroll with the boat, wave operator,
// damping and absorbing border, the hull's displacement, spray.
//
// The pass is two draws into the same target (src/sim/water-sim.ts): the whole domain built with
// FORCING 0, then the square around the hull's two poses with FORCING 1, which writes the same
// result plus the displacement. Software rendering runs both sides of a branch, so a branch on
// the distance would still pay the 27 hull evaluations in every cell; the scissor does not.
//
// State texture (src/sim/water-sim.ts documents the same):
//   R  height of the surface above still water (m)
//   G  vertical velocity of the surface (m/s)
//   B  spray concentration (0..1)
//   A  unused (0)
precision highp float;
precision highp int;

uniform highp sampler2D uState;
// Whole cells the domain moved this step: texel ij of the new state is texel ij + uShift of the
// old one; what comes in from outside the old domain starts calm.
uniform ivec2 uShift;
uniform float uDt;
uniform float uCellSize;
uniform float uDamping;     // γ (1/s)
uniform float uSpongeCells; // width of the absorbing band (cells)
uniform float uSpongeRate;  // damping rate at the outer edge of the band (1/s)
uniform vec4 uSpray;        // threshold (m/s), growth (1/s per m/s), decay (1/s), diffusion (per step)
// Hull poses, relative to the new domain's texel (0,0) centre: x, z (m), cos, sin of heading.
uniform vec4 uPoseNow;
uniform vec4 uPosePrev;
uniform float uKernel[25];  // volume exchange weights, 5×5, summing to 1
// MAX_HEIGHT_M and MAX_SPEED_MPS are defines from src/sim/snapshot.ts's SNAPSHOT_RANGES.

vec4 fetchState(ivec2 p) {
  ivec2 n = textureSize(uState, 0);
  if (p.x < 0 || p.y < 0 || p.x >= n.x || p.y >= n.y) return vec4(0.0);
  return texelFetch(uState, p, 0);
}

#include "hull.glsl"
#include "wave-op.glsl"

// Displacement forcing (docs/physics.md): where the hull went deeper this step the water goes down,
// and the same volume is given to the cells around it through the kernel (so the bow heaps water
// up at its sides); where it came up, the reverse. The total is zero: volume is conserved.
float displacement(vec2 p) {
  float dc = hullDepthAt(uPoseNow, p) - hullDepthAt(uPosePrev, p);
  float spread = 0.0;
  for (int k = 0; k < 25; k++) {
    vec2 q = p + vec2(float(k % 5 - 2), float(k / 5 - 2)) * uCellSize;
    spread += uKernel[k] * (hullDepthAt(uPoseNow, q) - hullDepthAt(uPosePrev, q));
  }
  return spread - dc;
}

out vec4 outState;

void main() {
  ivec2 ij = ivec2(gl_FragCoord.xy);
  ivec2 n = textureSize(uState, 0);
  ivec2 src = ij + uShift;
  vec4 c = fetchState(src);
  vec4 xp = fetchState(src + ivec2(1, 0));
  vec4 xn = fetchState(src - ivec2(1, 0));
  vec4 zp = fetchState(src + ivec2(0, 1));
  vec4 zn = fetchState(src - ivec2(0, 1));

  float v = waveVelocity(src, c, xp, xn, zp, zn);

  // The band's damping ramps up quadratically toward the edge, so waves fade out instead of
  // reflecting off the domain's border.
  float edge = float(min(min(ij.x, ij.y), min(n.x - 1 - ij.x, n.y - 1 - ij.y)));
  float band = clamp(1.0 - edge / max(uSpongeCells, 1.0), 0.0, 1.0);
  float sponge = uSpongeRate * band * band;
  v *= 1.0 - (uDamping + sponge) * uDt;
  float h = c.r + uDt * v;
  h *= 1.0 - sponge * uDt;

#if FORCING
  h += displacement(vec2(ij) * uCellSize);
#endif

  float sprayMean = 0.25 * (xp.b + xn.b + zp.b + zn.b);
  float s = c.b + uSpray.w * (sprayMean - c.b);
  s += uDt * uSpray.y * max(abs(v) - uSpray.x, 0.0);
  s *= 1.0 - uSpray.z * uDt;
  // No state ever leaves a step non-finite: whatever got in, a NaN or an overflow stays in its
  // cell as calm water instead of spreading to its neighbours every step. The bounds are far
  // beyond any wake (src/sim/snapshot.ts has the same ones for writeWater).
  h = isnan(h) || isinf(h) ? 0.0 : clamp(h, -MAX_HEIGHT_M, MAX_HEIGHT_M);
  v = isnan(v) || isinf(v) ? 0.0 : clamp(v, -MAX_SPEED_MPS, MAX_SPEED_MPS);
  s = isnan(s) ? 0.0 : clamp(s, 0.0, 1.0);
  outState = vec4(h, v, s, 0.0);
}
