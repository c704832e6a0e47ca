// sin and cos to float precision for |x| ≤ a few π (src/sim/spectral.ts): a GPU's built-in
// sin/cos may be far less exact (SwiftShader's err by ~1e-4), and the FFT's twiddles and the
// modes' turns repeat every step, so their error would add up to noise in the water.
// Reduced to a quarter turn, then Taylor series to x⁹/x⁸ (error < 1e-8 on |r| ≤ π/4).
vec2 cosSin(float x) {
  float q = floor(x / 1.5707963267948966 + 0.5);
  float r = x - q * 1.5707963267948966;
  float r2 = r * r;
  float s = r * (1.0 + r2 * (-1.0 / 6.0 + r2 * (1.0 / 120.0 + r2 * (-1.0 / 5040.0 + r2 * (1.0 / 362880.0)))));
  float c = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24.0 + r2 * (-1.0 / 720.0 + r2 * (1.0 / 40320.0))));
  int quadrant = int(q) & 3;
  if (quadrant == 1) return vec2(-s, c);
  if (quadrant == 2) return vec2(-c, -s);
  if (quadrant == 3) return vec2(s, -c);
  return vec2(c, s);
}
