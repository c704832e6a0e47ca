#version 300 es
// The sky where sea and boat left the far plane: one tap of the display cube (sky.ts), which
// holds the sky tone-mapped at the base exposure. The frame's metered exposure is r times that
// (src/render/exposure.ts); tonemap.glsl's curve at r times the exposure is 1 − (1 − t)^r of
// the base one's t, so the tap is taken there without going back to radiance (and left as it
// is when r is 1, the default view's).
precision highp float;

uniform samplerCube uSkyDisplay;
uniform float uExposureRatio;

in vec3 vDir;
out vec4 fragColor;

void main() {
  vec3 c = texture(uSkyDisplay, vDir).rgb;
  if (abs(uExposureRatio - 1.0) > 1e-3) {
    vec3 t = pow(c, vec3(2.2));
    c = pow(1.0 - pow(max(1.0 - t, vec3(0.0)), vec3(uExposureRatio)), vec3(1.0 / 2.2));
  }
  fragColor = vec4(c, 1.0);
}
