#version 300 es
// The far field as the sea draws it (src/sim/far-field.ts), once a frame: its height between
// its last two states at the fine simulation's time (uFrac of the way from the state it last
// stepped from to the one it reached), the slopes of that height, and the white water and slick
// it carries, combined as the fine surface combines them (shaders/sim-surface.frag).
//   R height (m) · G ∂h/∂x · B ∂h/∂z (central differences) · A spray, or minus the slick
//   (white-water.glsl)
precision highp float;
precision highp int;

#include "white-water.glsl"

uniform highp sampler2D uPrev;  // the state the last far step started from, in the domain before it moved
uniform highp sampler2D uCur;   // the state it reached
uniform ivec2 uShift;           // the far domain's move at that step (uPrev's texel = ij + shift)
uniform float uFrac;
uniform float uCellSize;

out vec4 outSurface;

vec4 stateAt(ivec2 p, ivec2 n) {
  p = clamp(p, ivec2(0), n - 1);
  ivec2 q = p + uShift;
  vec4 before = q.x < 0 || q.y < 0 || q.x >= n.x || q.y >= n.y ? vec4(0.0) : texelFetch(uPrev, q, 0);
  return mix(before, texelFetch(uCur, p, 0), uFrac);
}

float heightAt(ivec2 p, ivec2 n) {
  return stateAt(p, n).r;
}

void main() {
  ivec2 ij = ivec2(gl_FragCoord.xy);
  ivec2 n = textureSize(uCur, 0);
  float inv = 1.0 / (2.0 * max(uCellSize, 1e-3));
  float dx = (heightAt(ij + ivec2(1, 0), n) - heightAt(ij - ivec2(1, 0), n)) * inv;
  float dz = (heightAt(ij + ivec2(0, 1), n) - heightAt(ij - ivec2(0, 1), n)) * inv;
  vec4 c = stateAt(ij, n);
  outSurface = vec4(c.r, dx, dz, packWhiteWater(c.b, c.a));
}
