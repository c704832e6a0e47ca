#version 300 es
// Dispersive step, 3 of 4 (src/sim/spectral.ts): every Fourier mode of (height, velocity)
// turns at its own deep-water frequency ω = √(g·|k|) for one step, exactly (an exponential
// integrator: no stability limit, no numerical dispersion), and decays at its damping rate.
// docs/physics.md, "The dispersive step", derives each line.
//
// In: the column transforms of the even and odd rows, texel (kx, k) for k < M/2:
//   RG = E(kx, k), BA = O(kx, k);  the full transform is X(k) = E + W^k·O, X(k + M/2) = E − W^k·O
//   with W = exp(−2πi/M). Each complex X holds the two real fields' transforms, X = H + i·V.
// Out: the same layout for the inverse transform, scaled by 1/M² (the inverse passes do not
//   normalise).
precision highp float;
precision highp int;

uniform highp sampler2D uIn;
uniform int uM;             // FFT grid cells per side
uniform float uDt;
uniform float uCellSize;
uniform float uGravity;
uniform float uDamping;     // energy damping rate γ (1/s): amplitudes decay at γ/2
uniform vec2 uShortWaves;   // extra amplitude damping (1/s) between 4 and 2 cells per wavelength; k of 4 cells
uniform float uVolume;      // Σ height over the domain's cells (m): the k = 0 mode, kept exactly

out vec4 outPacked;

const float PI = 3.14159265358979;

#include "sincos.glsl"

vec2 cmul(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }
vec2 conj2(vec2 a) { return vec2(a.x, -a.y); }
vec2 twiddle(int k, float sign) {
  return cosSin(sign * 2.0 * PI * float(k) / float(uM));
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
  float omega = sqrt(uGravity * k);
  vec2 turn = cosSin(omega * uDt);
  float c = turn.x;
  float s = turn.y;
  // sin(ωΔ)/ω, its limit Δ at k = 0 (the mean level, which only the mean velocity moves).
  float sOverOmega = omega > 1e-6 ? s / omega : uDt;
  float over = clamp((k - uShortWaves.y) / uShortWaves.y, 0.0, 1.0);
  float decay = exp(-(0.5 * uDamping + uShortWaves.x * over * over) * uDt);
  vec2 H2 = decay * (c * H + sOverOmega * V);
  vec2 V2 = decay * (-omega * s * H + c * V);
  // The mean level is the water's volume, which no step changes (docs/physics.md): the k = 0
  // mode is set to it, with no mean velocity (the water is incompressible). The absorbing band
  // damps the far field's rise around every crest, and the hull's sampled footprint sums to a
  // slightly different volume at each pose; without this both would move the whole sea.
  if (k == 0.0) return vec2(uVolume, 0.0);
  return H2 + vec2(-V2.y, V2.x);         // H + i·V
}

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  int half_ = uM / 2;
  int kx = t.x;
  int k = t.y;
  int mkx = (uM - kx) % uM;
  int kb = (half_ - k) % half_;
  vec4 A = texelFetch(uIn, ivec2(kx, k), 0);
  vec4 B = texelFetch(uIn, ivec2(mkx, kb), 0);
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
  vec2 E = norm * (Y1 + Y2);
  vec2 O = norm * cmul(Y1 - Y2, twiddle(k, 1.0));
  outPacked = vec4(E, O);
}
