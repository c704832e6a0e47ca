// Scene colours are linear and may exceed 1 (the sun, its glint on the water). An exponential
// shoulder keeps highlights from clipping to flat white; then gamma-encode for the canvas.
// uExposure is the camera's, metered each frame for the scene in view (src/render/exposure.ts).
uniform float uExposure;

vec3 tonemap(vec3 c) {
  vec3 t = 1.0 - exp(-max(c, vec3(0.0)) * uExposure);
  return pow(t, vec3(1.0 / 2.2));
}
