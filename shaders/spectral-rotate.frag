#version 300 es
// Dispersive step, the spectral pass (src/sim/spectral.ts): every Fourier mode of (height,
// velocity) turns at its own deep-water frequency ω = √(g·|k|) for one step, exactly (an
// exponential integrator: no stability limit, no numerical dispersion), and decays at its
// damping rate. docs/physics.md, "The dispersive step", derives each line.
//
// In: the forward transform as shaders/fft.frag leaves it, a C texture in parity storage along
// the columns and bit-reversed along both axes: for each row pair's even and odd row, RG = E and
// BA = O, their column transforms of length M/2. The full transform is
//   X(kx, k) = E + W^k·O,  X(kx, k + M/2) = E − W^k·O,  W = exp(−2πi/M),
// and each complex X holds the two real fields' transforms, X = H + i·V.
// Out: the same layout in halves storage, what the first inverse stage reads, scaled by 1/M²
// (the inverse stages do not normalise). A fragment writes one texel into each layer.
precision highp float;
precision highp int;
precision highp sampler2DArray;

uniform sampler2DArray uIn;
uniform int uM;             // FFT grid cells per side
uniform int uBits;          // log2 M
uniform float uDt;
uniform float uCellSize;
uniform float uGravity;
uniform float uDamping;     // energy damping rate γ (1/s): amplitudes decay at γ/2
uniform vec2 uShortWaves;   // extra amplitude damping (1/s) between 4 and 2 cells per wavelength; k of 4 cells
uniform float uVolume;      // Σ height over the domain's cells (m): the k = 0 mode, kept exactly

layout(location = 0) out vec4 out0;
layout(location = 1) out vec4 out1;

const float PI = 3.14159265358979;

#include "sincos.glsl"

vec2 cmul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }
vec2 conj2(vec2 a) { return vec2(a.x, -a.y); }
vec2 twiddle(int k, float sign) {
  return cosSin(sign * 2.0 * PI * float(k) / float(uM));
}

int bitReverse(int v, int bits) {
  int r = 0;
  for (int i = 0; i < 12; i++) {
    if (i >= bits) break;
    r = (r << 1) | ((v >> i) & 1);
  }
  return r;
}

// Signed index of a mode (−M/2 … M/2 − 1 folded to the nearer alias) → wavenumber (rad/m).
float wavenumber(int idx) {
  int s = idx < uM / 2 ? idx : idx - uM;
  return 2.0 * PI * float(s) / (float(uM) * uCellSize);
}

// One mode: X = H + iV at wavevector (kx, kz), Xm its mirror X(−k). Returns the advanced X.
vec2 advance(vec2 X, vec2 Xm, float kx, float kz) {
  vec2 H = 0.5 * (X + conj2(Xm));
  vec2 Vi = 0.5 * (X - conj2(Xm));       // i·V
  vec2 V = vec2(Vi.y, -Vi.x);            // divide by i
  float k = length(vec2(kx, kz));
  // The mean level is the water's volume, which no step changes (docs/physics.md): the k = 0
  // mode is set to it, with no mean velocity (the water is incompressible). The absorbing band
  // damps the far field's rise around every crest, and the hull's sampled footprint sums to a
  // slightly different volume at each pose; without this both would move the whole sea.
  if (k == 0.0) return vec2(uVolume, 0.0);
  float omega = sqrt(uGravity * k);
  vec2 turn = cosSin(omega * uDt);
  float c = turn.x;
  float s = turn.y;
  float over = clamp((k - uShortWaves.y) / uShortWaves.y, 0.0, 1.0);
  float decay = exp(-(0.5 * uDamping + uShortWaves.x * over * over) * uDt);
  vec2 H2 = decay * (c * H + (s / omega) * V);
  vec2 V2 = decay * (-omega * s * H + c * V);
  return H2 + vec2(-V2.y, V2.x);         // H + i·V
}

// Where mode row k (of the half-length column transform) and mode column kx are stored.
ivec3 stored(int kx, int k) {
  int qx = bitReverse(kx, uBits);
  int qy = bitReverse(k, uBits - 1);
  return ivec3((qx & 1) * (uM / 2) + (qx >> 1), qy >> 1, qy & 1);
}

// The turned pair (E, O) for the texel at column xf and logical column index qy.
vec4 turned(int xf, int qy) {
  int half_ = uM / 2;
  int qx = 2 * (xf - (xf >= half_ ? half_ : 0)) + (xf >= half_ ? 1 : 0);
  int kx = bitReverse(qx, uBits);
  int k = bitReverse(qy, uBits - 1);
  int mkx = (uM - kx) % uM;
  int kb = (half_ - k) % half_;
  vec4 A = texelFetch(uIn, ivec3(xf, qy >> 1, qy & 1), 0);
  vec4 B = texelFetch(uIn, stored(mkx, kb), 0);
  vec2 wa = twiddle(k, -1.0);
  vec2 wb = twiddle(kb, -1.0);
  vec2 X1 = A.xy + cmul(wa, A.zw);       // mode (kx, k)
  vec2 X2 = A.xy - cmul(wa, A.zw);       // mode (kx, k + M/2)
  vec2 B1 = B.xy + cmul(wb, B.zw);       // mode (−kx, kb)
  vec2 B2 = B.xy - cmul(wb, B.zw);       // mode (−kx, kb + M/2)
  // −k ≡ M − k = kb + M/2 for k > 0, and 0 for k = 0; −(k + M/2) ≡ kb (k > 0) or M/2 (k = 0).
  vec2 M1 = k == 0 ? B1 : B2;
  vec2 M2 = k == 0 ? B2 : B1;
  float fx = wavenumber(kx);
  vec2 Y1 = advance(X1, M1, fx, wavenumber(k));
  vec2 Y2 = advance(X2, M2, fx, wavenumber(k + half_));
  float norm = 1.0 / (float(uM) * float(uM));
  return vec4(norm * (Y1 + Y2), norm * cmul(Y1 - Y2, twiddle(k, 1.0)));
}

void main() {
  ivec2 f = ivec2(gl_FragCoord.xy);
  // Halves storage along the columns: layer 0 holds logical index f.y, layer 1 f.y + M/4.
  out0 = turned(f.x, f.y);
  out1 = turned(f.x, f.y + uM / 4);
}
