#version 300 es
// One radix-2 stage of the dispersive step's 2-D FFT, constant geometry (src/sim/spectral.ts;
// docs/physics.md, "The dispersive step", has the layouts). A fragment reads two texels and
// writes two, one into each layer of the target (multiple render targets), so a stage reads
// each texel once. Each texel holds two complex numbers (RG, BA: the even and the odd row of a
// pair) that go through the same transform.
//
// Forward (decimation in frequency): from x[m], x[m + L/2] make
//   z[2m] = x[m] + x[m + L/2],  z[2m + 1] = (x[m] − x[m + L/2])·W^t,  W = exp(−2πi/L), t = (m >> s) << s;
// after every stage the transform stands in bit-reversed order. Inverse: the same stages
// undone in reverse order, each without its ½ (the spectral pass normalises once):
//   x[m] = z[2m] + z[2m + 1]·W^−t,  x[m + L/2] = z[2m] − z[2m + 1]·W^−t.
// Storage of element q along the transformed axis, in a 2-layer array:
//   "halves": layer q ≥ L/2, position q mod L/2      "parity": layer q & 1, position q >> 1
// Forward stages read halves (first) or parity and write parity; inverse ones read and write
// halves. Rows (length M) run on the R textures, M/2 × (M/2 row pairs) × 2 layers; columns
// (length M/2: the row pairs) on the C textures, M × M/4 × 2, column xf = layer·M/2 + position
// of the R textures' parity storage.
//   STAGE_KIND  0 forward row   1 forward column   2 inverse column   3 inverse row
//   FIRST       the stage that reads another phase's texture (or the real-space pass's)
precision highp float;
precision highp int;
precision highp sampler2DArray;

uniform sampler2DArray uIn;
uniform int uM;      // FFT grid cells per side
uniform int uStage;  // s

layout(location = 0) out vec4 out0;
layout(location = 1) out vec4 out1;

#include "sincos.glsl"

const float TAU = 6.283185307179586;

vec4 at(int layer, int x, int y) {
  return texelFetch(uIn, ivec3(x, y, layer), 0);
}

vec2 cmul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }
vec4 cmul2(vec4 a, vec2 w) { return vec4(cmul(a.xy, w), cmul(a.zw, w)); }

void main() {
  ivec2 f = ivec2(gl_FragCoord.xy);
  int half_ = uM / 2;
  int quarter = uM / 4;
#if STAGE_KIND == 0
  // Rows: fragment (m, row pair), m < M/2.
  int m = f.x;
#if FIRST
  vec4 a = at(0, m, f.y);
  vec4 b = at(1, m, f.y);
#else
  int l = m & 1;
  vec4 a = at(l, m >> 1, f.y);
  vec4 b = at(l, (m >> 1) + quarter, f.y);
#endif
  vec2 w = cosSin(-TAU * float((m >> uStage) << uStage) / float(uM));
  out0 = a + b;
  out1 = cmul2(a - b, w);
#elif STAGE_KIND == 1
  // Columns: fragment (xf, m), m < M/4.
  int m = f.y;
#if FIRST
  int l = f.x >= half_ ? 1 : 0;
  int p = f.x - l * half_;
  vec4 a = at(l, p, m);
  vec4 b = at(l, p, m + quarter);
#else
  int l = m & 1;
  vec4 a = at(l, f.x, m >> 1);
  vec4 b = at(l, f.x, (m >> 1) + uM / 8);
#endif
  vec2 w = cosSin(-TAU * float((m >> uStage) << uStage) / float(half_));
  out0 = a + b;
  out1 = cmul2(a - b, w);
#elif STAGE_KIND == 2
  // Inverse columns: fragment (xf, m), m < M/4; halves storage along the columns (L/2 = M/4).
  int m = f.y;
  int q = 2 * m;
  int l = q >= quarter ? 1 : 0;
  int row = q - l * quarter;
  vec4 z0 = at(l, f.x, row);
  vec4 z1 = at(l, f.x, row + 1);
  vec4 bb = cmul2(z1, cosSin(TAU * float((m >> uStage) << uStage) / float(half_)));
  out0 = z0 + bb;
  out1 = z0 - bb;
#else
  // Inverse rows: fragment (m, row pair), m < M/2.
  int m = f.x;
#if FIRST
  // From the columns' textures: row pair r at layer r ≥ M/4, row r mod M/4; element q of the
  // row at column (q & 1)·M/2 + (q >> 1).
  int l = f.y >= quarter ? 1 : 0;
  int row = f.y - l * quarter;
  vec4 z0 = at(l, m, row);
  vec4 z1 = at(l, half_ + m, row);
#else
  int q = 2 * m;
  int l = q >= half_ ? 1 : 0;
  int p = q - l * half_;
  vec4 z0 = at(l, p, f.y);
  vec4 z1 = at(l, p + 1, f.y);
#endif
  vec4 bb = cmul2(z1, cosSin(TAU * float((m >> uStage) << uStage) / float(uM)));
  out0 = z0 + bb;
  out1 = z0 - bb;
#endif
}
