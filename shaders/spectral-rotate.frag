#version 300 es
// Dispersive step, the spectral pass (src/sim/spectral.ts): every Fourier mode of (height,
// velocity) turns at its own deep-water frequency ω = √(g·|k|) for one step, exactly (an
// exponential integrator: no stability limit, no numerical dispersion), and decays at its
// damping rate. docs/physics.md, "The dispersive step", derives each line.
//
// In: the forward transform as shaders/fft.frag leaves it, a column texture in interleaved
// storage along the columns (RC layers: the columns' last forward pass's radix) and
// bit-reversed along both axes: for each row pair's even and odd row, RG = E and BA = O, their
// column transforms of length M/2. The full transform is
//   X(kx, k) = E + W^k·O,  X(kx, k + M/2) = E − W^k·O,  W = exp(−2πi/M),
// and each complex X holds the two real fields' transforms, X = H + i·V.
// Out: the same layout in blocked storage over two layers, what the first inverse pass reads,
// scaled by 1/M² (the inverse passes do not normalise). A fragment writes one texel into each
// layer.
// What depends on the mode alone (its turn and decay, where its mirror −k is stored, its column
// index) does not change from step to step: src/sim/spectral.ts works it out once, in double
// precision, into uCoef.
precision highp float;
precision highp int;
precision highp sampler2DArray;

uniform sampler2DArray uIn;
// Per output texel (x, y) and half h (layer h of the output), layers 2h and 2h + 1:
//   (c₁, s₁/ω₁, ω₁·s₁, c₂), (s₂/ω₂, ω₂·s₂, mirror, k)
// for modes 1 = (kx, k) and 2 = (kx, k + M/2), each c = d·cos ωΔ, s = d·sin ωΔ with d its
// decay over the step; mirror = column xf + M·(column index) of the texel that holds −k's pair.
uniform sampler2DArray uCoef;
uniform float uVolume;      // Σ height over the domain's cells (m): the k = 0 mode, kept exactly

layout(location = 0) out vec4 out0;
layout(location = 1) out vec4 out1;

const int M = FFT_M;
const float PI = 3.14159265358979;

#include "sincos.glsl"

vec2 cmul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }
vec2 conj2(vec2 a) { return vec2(a.x, -a.y); }

// One mode: X = H + iV, Xm its mirror X(−k), q = (c, s/ω, ω·s). Returns the advanced X.
vec2 advance(vec2 X, vec2 Xm, vec3 q) {
  vec2 H = 0.5 * (X + conj2(Xm));
  vec2 Vi = 0.5 * (X - conj2(Xm));       // i·V
  vec2 V = vec2(Vi.y, -Vi.x);            // divide by i
  vec2 H2 = q.x * H + q.y * V;
  vec2 V2 = -q.z * H + q.x * V;
  return H2 + vec2(-V2.y, V2.x);         // H + i·V
}

// The turned pair (E, O) for the texel at column xf and column index qy (half h of the output).
vec4 turned(int xf, int y, int h, int qy) {
  vec4 c0 = texelFetch(uCoef, ivec3(xf, y, 2 * h), 0);
  vec4 c1 = texelFetch(uCoef, ivec3(xf, y, 2 * h + 1), 0);
  int mirror = int(c1.z);
  int mxf = mirror % M;
  int mqy = mirror / M;
  int k = int(c1.w);
  vec4 A = texelFetch(uIn, ivec3(xf, qy / RC, qy % RC), 0);
  vec4 B = texelFetch(uIn, ivec3(mxf, mqy / RC, mqy % RC), 0);
  vec2 wa = cosSin(-2.0 * PI * float(k) / float(M));
  // The mirror's column index is kb = (M/2 − k) mod M/2, and W^kb = −conj(W^k) for k > 0.
  vec2 wb = k == 0 ? wa : -conj2(wa);
  vec2 X1 = A.xy + cmul(wa, A.zw);       // mode (kx, k)
  vec2 X2 = A.xy - cmul(wa, A.zw);       // mode (kx, k + M/2)
  vec2 B1 = B.xy + cmul(wb, B.zw);       // mode (−kx, kb)
  vec2 B2 = B.xy - cmul(wb, B.zw);       // mode (−kx, kb + M/2)
  // −k ≡ M − k = kb + M/2 for k > 0, and 0 for k = 0; −(k + M/2) ≡ kb (k > 0) or M/2 (k = 0).
  vec2 M1 = k == 0 ? B1 : B2;
  vec2 M2 = k == 0 ? B2 : B1;
  vec2 Y1 = advance(X1, M1, c0.xyz);
  vec2 Y2 = advance(X2, M2, vec3(c0.w, c1.xy));
  // The mean level is the water's volume, which no step changes (docs/physics.md): the k = 0
  // mode (column xf 0 and index 0 hold it) is set to it, with no mean velocity (the water is
  // incompressible). The absorbing band damps the far field's rise around every crest, and
  // the hull's sampled footprint sums to a slightly different volume at each pose; without
  // this both would move the whole sea.
  if (xf == 0 && qy == 0) Y1 = vec2(uVolume, 0.0);
  float norm = 1.0 / (float(M) * float(M));
  return vec4(norm * (Y1 + Y2), norm * cmul(Y1 - Y2, conj2(wa)));
}

void main() {
  ivec2 f = ivec2(gl_FragCoord.xy);
  // Blocked storage along the columns: layer 0 holds column index f.y, layer 1 f.y + M/4.
  out0 = turned(f.x, f.y, 0, f.y);
  out1 = turned(f.x, f.y, 1, f.y + M / 4);
}
