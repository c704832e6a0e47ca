#version 300 es
// One pass of the dispersive step's 2-D FFT: LOG_R consecutive radix-2 stages fused, constant
// geometry (src/sim/spectral.ts; docs/physics.md, "The dispersive step", has the stages). A
// fragment reads R = 2^LOG_R texels and writes R, one into each layer of the target (multiple
// render targets), so a pass reads and writes each texel once, whatever its radix. Each texel
// holds two complex numbers (RG, BA: the even and the odd row of a pair) that go through the
// same transform.
//
// Radix-2 stage s over length L (W = exp(−2πi/L), t = (j >> s) << s), forward (decimation in
// frequency):
//   z[2j] = x[j] + x[j + L/2],  z[2j + 1] = (x[j] − x[j + L/2])·W^t;
// after every stage the transform stands in bit-reversed order. The inverse undoes the stages
// in reverse order, each without its ½ (the spectral pass normalises once):
//   x[j] = z[2j] + z[2j + 1]·W^−t,  x[j + L/2] = z[2j] − z[2j + 1]·W^−t.
// Fused: fragment m < L/R holds v[c] = x[m + c·L/R]; each stage pairs v[c] with v[c + R/2] and
// puts its two results in v[2c], v[2c + 1], and after LOG_R stages v[c] = z[R·m + c]. (Before
// stage k of the pass, v[c] with c = 2^k·a + b, b < 2^k, holds index 2^k·m + 2^k·a·L/R + b, so
// v[c + R/2] holds that plus L/2: the same pairing at every stage.) The butterflies are those
// of LOG_R single stages, in the same order.
// Storage of element q along the transformed axis, in an n-layer array:
//   "interleaved": layer q mod n, position q / n    "blocked": layer q / (L/n), position q mod (L/n)
// A forward pass writes interleaved, an inverse one blocked (R layers, output c to layer c at
// the fragment's position). Rows (length M): M/R × (M/2 row pairs) × R layers. Columns (length
// M/2, the row pairs): M × M/(2R) × R; column xf = layer·M/IN_R + position of the rows' last
// forward pass's interleaved storage (IN_R layers), the row element q = (xf mod M/IN_R)·IN_R +
// xf / (M/IN_R).
//   AXIS     0 rows, 1 columns            INVERSE  0 forward, 1 inverse
//   SRC      0 real space (the state, through shaders/spectral-in.glsl; the first forward row
//              pass, FORCING 0/1)
//            1 the previous pass on the same axis, IN_R layers (forward interleaved, inverse
//              blocked; the first inverse column pass reads the spectral pass's 2-layer blocked)
//            2 the other axis's last pass (forward columns from rows, inverse rows from columns)
precision highp float;
precision highp int;
precision highp sampler2DArray;

uniform sampler2DArray uIn;
uniform int uStage;  // the pass's first radix-2 stage

const int R = 1 << LOG_R;
const int M = FFT_M;                      // FFT grid cells per side
const int L = AXIS == 0 ? M : M / 2;      // the transformed length
const float SIGN = INVERSE == 0 ? -1.0 : 1.0;
const float TAU = 6.283185307179586;

layout(location = 0) out vec4 out0;
#if LOG_R > 0
layout(location = 1) out vec4 out1;
#endif
#if LOG_R > 1
layout(location = 2) out vec4 out2;
layout(location = 3) out vec4 out3;
#endif
#if LOG_R > 2
layout(location = 4) out vec4 out4;
layout(location = 5) out vec4 out5;
layout(location = 6) out vec4 out6;
layout(location = 7) out vec4 out7;
#endif

#include "sincos.glsl"
#if SRC == 0
#include "spectral-in.glsl"
#endif

vec2 cmul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }
vec4 cmul2(vec4 a, vec2 w) { return vec4(cmul(a.xy, w), cmul(a.zw, w)); }

// Element q along this pass's axis, at the fragment's other coordinate o (the row pair for
// rows, the column xf for columns).
vec4 element(int q, int o) {
#if SRC == 0
  return vec4(cellIn(ivec2(q, 2 * o)), cellIn(ivec2(q, 2 * o + 1)));
#elif SRC == 1 && INVERSE == 0
  ivec2 pl = ivec2(q / IN_R, q % IN_R);
  return texelFetch(uIn, AXIS == 0 ? ivec3(pl.x, o, pl.y) : ivec3(o, pl.x, pl.y), 0);
#elif SRC == 1
  int lb = L / IN_R;
  ivec2 pl = ivec2(q % lb, q / lb);
  return texelFetch(uIn, AXIS == 0 ? ivec3(pl.x, o, pl.y) : ivec3(o, pl.x, pl.y), 0);
#elif INVERSE == 0
  // Columns from the rows' interleaved storage: column xf is row element (xf mod M/IN_R)·IN_R +
  // xf / (M/IN_R), at layer xf / (M/IN_R), position xf mod (M/IN_R); the column index q is the row pair.
  int w = M / IN_R;
  return texelFetch(uIn, ivec3(o % w, q, o / w), 0);
#else
  // Rows from the columns' blocked storage (IN_R layers over the M/2 row pairs); row element
  // q at column xf = (q mod R)·M/R + q / R, this pass undoing the rows' last forward one.
  int lb = (M / 2) / IN_R;
  return texelFetch(uIn, ivec3((q % R) * (M / R) + q / R, o % lb, o / lb), 0);
#endif
}

// One radix-2 butterfly in place, twiddle w = W^t of the stage's index j: forward,
// a ← a + b, b ← (a − b)·w; inverse (w = W^−t), a ← a + b·w, b ← a − b·w.
void butterfly(inout vec4 a, inout vec4 b, vec2 w) {
#if INVERSE == 0
  vec4 d = a - b;
  a += b;
  b = cmul2(d, w);
#else
  vec4 bb = cmul2(b, w);
  b = a - bb;
  a += bb;
#endif
}

vec2 twiddle(int t) { return cosSin(SIGN * TAU * float(t) / float(L)); }
// w·W^(L/4), W^(±L/4) = ∓i: exact.
vec2 quarter(vec2 w) { return SIGN * vec2(-w.y, w.x); }

// The stages written out (a loop over a local array would run from memory on some compilers).
// With a_c = v[c] on entry, the pairs and indices of each stage follow from the comment at the
// top; a stage's results stay in its pair's slots, and after the last one a_c = v[c] again
// (z[R·m + c] forward, x[m + c·L/R] inverse). The twiddles: with t0 = (m >> s) << s and
// s ≤ log2(L/R) (the pass's last stage is at most log2 L − 1), stage s at index m + c·L/R has
// t = t0 + c·L/R; stage s + 1 at 2m + b (b < 2) has 2·t0, at 2m + L/4 + b 2·t0 + L/4; stage
// s + 2 at 4m + b (b < 4) has 4·t0. So a radix-8 fragment takes 4 sines and cosines, not 12.
void main() {
  ivec2 f = ivec2(gl_FragCoord.xy);
  int m = AXIS == 0 ? f.x : f.y;
  int o = AXIS == 0 ? f.y : f.x;
  int t0 = (m >> uStage) << uStage;
#if INVERSE == 0
  const int Q = L / R;
  int q0 = m;
#else
  const int Q = 1;
  int q0 = R * m;
#endif
  vec4 a0 = element(q0, o);
  vec4 a1 = element(q0 + Q, o);
#if LOG_R > 1
  vec4 a2 = element(q0 + 2 * Q, o);
  vec4 a3 = element(q0 + 3 * Q, o);
#endif
#if LOG_R > 2
  vec4 a4 = element(q0 + 4 * Q, o);
  vec4 a5 = element(q0 + 5 * Q, o);
  vec4 a6 = element(q0 + 6 * Q, o);
  vec4 a7 = element(q0 + 7 * Q, o);
#endif
#if SRC == 0 && FORCING
  // The hull's forcing on the heights of the R elements (both rows of each), from one loop, so
  // the hull's depth is one copy in the shader: written out, sixteen cells of eight depths each
  // made this the one shader a software renderer took most of a second to compile. This draw is
  // scissored to the few rows around the hull, so the loop's cost is small on any renderer, and
  // a GPU's compiler unrolls it (its bound is a constant).
  for (int c = 0; c < R; c++) {
    int q = q0 + c * Q;
    vec2 dh = vec2(forcingIn(ivec2(q, 2 * o)), forcingIn(ivec2(q, 2 * o + 1)));
    if (c == 0) a0.xz += dh;
    else if (c == 1) a1.xz += dh;
#if LOG_R > 1
    else if (c == 2) a2.xz += dh;
    else if (c == 3) a3.xz += dh;
#endif
#if LOG_R > 2
    else if (c == 4) a4.xz += dh;
    else if (c == 5) a5.xz += dh;
    else if (c == 6) a6.xz += dh;
    else a7.xz += dh;
#endif
  }
#endif
  vec2 w1 = twiddle(t0);
#if LOG_R == 1
  butterfly(a0, a1, w1);
#elif LOG_R == 2
  vec2 w2 = twiddle(2 * t0);
#if INVERSE == 0
  butterfly(a0, a2, w1);
  butterfly(a1, a3, quarter(w1));
  butterfly(a0, a1, w2);
  butterfly(a2, a3, w2);
#else
  butterfly(a0, a1, w2);
  butterfly(a2, a3, w2);
  butterfly(a0, a2, w1);
  butterfly(a1, a3, quarter(w1));
#endif
#else
  vec2 w1b = twiddle(t0 + L / 8);
  vec2 w2 = twiddle(2 * t0);
  vec2 w4 = twiddle(4 * t0);
#if INVERSE == 0
  butterfly(a0, a4, w1);
  butterfly(a1, a5, w1b);
  butterfly(a2, a6, quarter(w1));
  butterfly(a3, a7, quarter(w1b));
  butterfly(a0, a2, w2);
  butterfly(a4, a6, w2);
  butterfly(a1, a3, quarter(w2));
  butterfly(a5, a7, quarter(w2));
  butterfly(a0, a1, w4);
  butterfly(a2, a3, w4);
  butterfly(a4, a5, w4);
  butterfly(a6, a7, w4);
#else
  butterfly(a0, a1, w4);
  butterfly(a2, a3, w4);
  butterfly(a4, a5, w4);
  butterfly(a6, a7, w4);
  butterfly(a0, a2, w2);
  butterfly(a4, a6, w2);
  butterfly(a1, a3, quarter(w2));
  butterfly(a5, a7, quarter(w2));
  butterfly(a0, a4, w1);
  butterfly(a1, a5, w1b);
  butterfly(a2, a6, quarter(w1));
  butterfly(a3, a7, quarter(w1b));
#endif
#endif
  out0 = a0;
  out1 = a1;
#if LOG_R > 1
  out2 = a2;
  out3 = a3;
#endif
#if LOG_R > 2
  out4 = a4;
  out5 = a5;
  out6 = a6;
  out7 = a7;
#endif
}
