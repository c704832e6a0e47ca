#version 300 es
// A droplet: a round white point, lit from the sky, opaque (the picture's passes do not blend).
precision mediump float;
in float vShade;
uniform vec3 uSunColor;
out vec4 outColor;
void main() {
  vec2 d = gl_PointCoord - 0.5;
  if (dot(d, d) > 0.25) discard;
  outColor = vec4(min(vec3(0.92, 0.95, 1.0) * vShade * (0.75 + 0.25 * uSunColor), vec3(1.0)), 1.0);
}
