// Value noise and fBm, seeded by uSeedOffset so every seed gives its own clouds and foam but the
// same seed always gives the same pixels. Hash without sine: sin() differs between GPUs.
uniform vec2 uSeedOffset;

float hash12(vec2 p) {
  vec3 p3 = fract(vec3(p.xyx) * 0.1031);
  p3 += dot(p3, p3.yzx + 33.33);
  return fract((p3.x + p3.y) * p3.z);
}

float valueNoise(vec2 p) {
  vec2 i = floor(p);
  vec2 f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  float a = hash12(i + uSeedOffset);
  float b = hash12(i + vec2(1.0, 0.0) + uSeedOffset);
  float c = hash12(i + vec2(0.0, 1.0) + uSeedOffset);
  float d = hash12(i + vec2(1.0, 1.0) + uSeedOffset);
  return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

float fbm(vec2 p, int octaves) {
  float sum = 0.0;
  float amp = 0.5;
  // Each octave is rotated so the lattice never lines up into visible rows.
  mat2 rot = mat2(0.8, -0.6, 0.6, 0.8);
  for (int i = 0; i < 8; i++) {
    if (i >= octaves) break;
    sum += amp * valueNoise(p);
    p = rot * p * 2.03 + 17.1;
    amp *= 0.5;
  }
  return sum;
}
