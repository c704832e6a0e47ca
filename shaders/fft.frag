#version 300 es
// One radix-2 Stockham stage of a complex FFT (src/sim/spectral.ts; docs/physics.md has the
// indexing). Each texel holds two complex numbers (RG and BA) that go through the same
// transform, so one pass moves both: the 2-D transform of an M × M grid runs on an
// M × M/2 texture.
//   output index i, stage span Ns (1, 2, 4, … L/2), transform length L:
//   j = (i / 2Ns)·Ns + i mod Ns;  a = in[j], b = in[j + L/2];  w = exp(±2πi·(i mod Ns)/(2Ns))
//   out[i] = a + w·b  for i mod 2Ns < Ns,  a − w·b  otherwise.
precision highp float;
precision highp int;

uniform highp sampler2D uIn;
uniform int uNs;       // span of this stage
uniform int uHalf;     // L/2
uniform int uAxis;     // 0: along x (rows), 1: along y (columns)
uniform float uSign;   // −1 forward, +1 inverse (unnormalised)

out vec4 outPacked;

#include "sincos.glsl"

vec2 cmul(vec2 a, vec2 b) {
  return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x);
}

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  int i = uAxis == 0 ? t.x : t.y;
  int jl = i % uNs;
  int j = (i / (2 * uNs)) * uNs + jl;
  bool upper = (i % (2 * uNs)) >= uNs;
  ivec2 pa = uAxis == 0 ? ivec2(j, t.y) : ivec2(t.x, j);
  ivec2 pb = uAxis == 0 ? ivec2(j + uHalf, t.y) : ivec2(t.x, j + uHalf);
  vec4 a = texelFetch(uIn, pa, 0);
  vec4 b = texelFetch(uIn, pb, 0);
  float angle = uSign * 3.14159265358979 * float(jl) / float(uNs);
  vec2 w = cosSin(angle);
  vec4 wb = vec4(cmul(w, b.xy), cmul(w, b.zw));
  outPacked = upper ? a - wb : a + wb;
}
