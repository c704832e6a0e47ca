// Scene colours are linear and may exceed 1 (the sun, its glint on the water). An exponential
// shoulder keeps highlights from clipping to flat white; then gamma-encode for the canvas.
const float EXPOSURE = 1.4;

vec3 tonemap(vec3 c) {
  vec3 t = 1.0 - exp(-max(c, vec3(0.0)) * EXPOSURE);
  return pow(t, vec3(1.0 / 2.2));
}
