#version 300 es
// What the sea renderer samples, made once per frame at sim resolution (docs/performance.md: one
// half-float tap per fragment instead of five 32-bit ones).
//   R  height (m)
//   G  ∂h/∂x, B  ∂h/∂z (central differences, dimensionless)
//   A  white water and slick in one field (white-water.glsl)
//      (sea.frag reads both back; the sim's state keeps them apart, B and A)
precision highp float;
precision highp int;

#include "white-water.glsl"

uniform highp sampler2D uState;
uniform float uCellSize;

out vec4 outSurface;

float heightAt(ivec2 p, ivec2 n) {
  p = clamp(p, ivec2(0), n - 1);
  return texelFetch(uState, p, 0).r;
}

void main() {
  ivec2 ij = ivec2(gl_FragCoord.xy);
  ivec2 n = textureSize(uState, 0);
  vec4 c = texelFetch(uState, ij, 0);
  float dx = (heightAt(ij + ivec2(1, 0), n) - heightAt(ij - ivec2(1, 0), n)) / (2.0 * max(uCellSize, 1e-3));
  float dz = (heightAt(ij + ivec2(0, 1), n) - heightAt(ij - ivec2(0, 1), n)) / (2.0 * max(uCellSize, 1e-3));
  outSurface = vec4(c.r, dx, dz, packWhiteWater(c.b, c.a));
}
