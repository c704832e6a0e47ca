// Dispersive step, real space in (src/sim/spectral.ts; the first forward row pass of
// shaders/fft.frag, SRC 0, includes this): scrolls the state with the domain, applies the
// absorbing band, adds the hull's forcing (FORCING 1, a scissored draw over the row pairs around
// it, through forcingIn), and gives (height, velocity) as one complex number per cell for the
// transform (docs/physics.md, "The dispersive step"). Cells beyond the real domain (when it is padded up
// to a power of two) are zero.
uniform highp sampler2D uState;
uniform ivec2 uShift;
uniform int uSize;          // real cells per side (N); the FFT grid may be larger
uniform float uDt;
uniform float uCellSize;
uniform float uSpongeCells;
uniform float uSpongeRate;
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

// The change of the hull's depth at cell centre p from the previous pose to this one, each
// averaged over the cell (four sub-samples), so the forcing moves smoothly as the hull slides
// between cell centres instead of switching cells on and off. The sums run in the order src/sim/
// does them.
float footprintChange(vec2 p) {
  float q = 0.25 * uCellSize;
  float now = 0.0;
  float prev = 0.0;
  for (int k = 0; k < 4; k++) {
    vec2 d = vec2((k & 1) == 0 ? -q : q, k < 2 ? -q : q);
    now += hullDepthAt(uPoseNow, p + d);
    prev += hullDepthAt(uPosePrev, p + d);
  }
  return 0.25 * now - 0.25 * prev;
}

// Cell ij's (height, velocity) as the transform takes it: scrolled, banded, clamped; cells beyond
// the real domain are 0. The hull's forcing is added after (forcingIn).
vec2 cellIn(ivec2 ij) {
  if (ij.x >= uSize || ij.y >= uSize) return vec2(0.0);
  vec4 c = fetchState(ij + uShift);
  // One bad cell would reach every cell through the transform: whatever got in (writeWater's
  // checks stand before it; this is the second line), a NaN or an overflow is calm water here.
  c.r = isnan(c.r) || isinf(c.r) ? 0.0 : clamp(c.r, -MAX_HEIGHT_M, MAX_HEIGHT_M);
  c.g = isnan(c.g) || isinf(c.g) ? 0.0 : clamp(c.g, -MAX_SPEED_MPS, MAX_SPEED_MPS);
  // The band's damping ramps up quadratically toward the edge (the same band as the springs').
  float edge = float(min(min(ij.x, ij.y), min(uSize - 1 - ij.x, uSize - 1 - ij.y)));
  float band = clamp(1.0 - edge / max(uSpongeCells, 1.0), 0.0, 1.0);
  float keep = 1.0 - uSpongeRate * band * band * uDt;
  return vec2(c.r * keep, c.g * keep);
}

// The hull as a pressure source (FORCING 1): the water's state is kept relative to the hull's
// own depression, so when the hull moves the change of its depth under each cell enters the
// waves (docs/physics.md), added to the cell's height after cellIn. At rest nothing changes; the
// sum over the domain is zero when the whole footprint is inside it, so the volume is kept.
float forcingIn(ivec2 ij) {
  if (ij.x >= uSize || ij.y >= uSize) return 0.0;
  return footprintChange(vec2(ij) * uCellSize);
}
