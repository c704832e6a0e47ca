#version 300 es
// Dispersive step, 4 of 4 (src/sim/spectral.ts): real space out. Unpacks (height, velocity)
// from the inverse transform, updates the spray as the springs' step does, and guards the
// state (no NaN, nothing beyond the writeWater ranges).
//   State texture: R height (m) · G vertical velocity (m/s) · B spray (0..1) · A unused.
precision highp float;
precision highp int;

uniform highp sampler2D uPacked; // M × M/2: RG = cell (x, 2y), BA = cell (x, 2y + 1)
uniform highp sampler2D uState;  // the state before the step (for the spray)
uniform ivec2 uShift;
uniform float uDt;
uniform vec4 uSpray;        // threshold (m/s), growth (1/s per m/s), decay (1/s), diffusion (per step)
// MAX_HEIGHT_M and MAX_SPEED_MPS are defines from src/sim/snapshot.ts's SNAPSHOT_RANGES.

vec4 fetchState(ivec2 p) {
  ivec2 n = textureSize(uState, 0);
  if (p.x < 0 || p.y < 0 || p.x >= n.x || p.y >= n.y) return vec4(0.0);
  return texelFetch(uState, p, 0);
}

out vec4 outState;

void main() {
  ivec2 ij = ivec2(gl_FragCoord.xy);
  vec4 z = texelFetch(uPacked, ivec2(ij.x, ij.y / 2), 0);
  vec2 hv = (ij.y & 1) == 0 ? z.xy : z.zw;
  float h = hv.x;
  float v = hv.y;
  ivec2 src = ij + uShift;
  float s0 = fetchState(src).b;
  float sprayMean = 0.25 * (fetchState(src + ivec2(1, 0)).b + fetchState(src - ivec2(1, 0)).b +
                            fetchState(src + ivec2(0, 1)).b + fetchState(src - ivec2(0, 1)).b);
  float s = s0 + uSpray.w * (sprayMean - s0);
  s += uDt * uSpray.y * max(abs(v) - uSpray.x, 0.0);
  s *= 1.0 - uSpray.z * uDt;
  h = isnan(h) || isinf(h) ? 0.0 : clamp(h, -MAX_HEIGHT_M, MAX_HEIGHT_M);
  v = isnan(v) || isinf(v) ? 0.0 : clamp(v, -MAX_SPEED_MPS, MAX_SPEED_MPS);
  s = isnan(s) ? 0.0 : clamp(s, 0.0, 1.0);
  outState = vec4(h, v, s, 0.0);
}
