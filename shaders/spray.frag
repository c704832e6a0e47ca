#version 300 es
// A droplet: a round white point, opaque (the picture's passes do not blend). Its light is the
// foam's (sea.frag): white water lit by the sun on its lit side and by the sky, in linear
// values, tone-mapped at the camera's exposure like the rest of the picture.
precision mediump float;
in float vShade;
uniform vec3 uSunColor;
uniform vec3 uSkyLight;  // the sky's mean colour (linear): half the zenith's plus half the horizon's
out vec4 outColor;

#include "tonemap.glsl"

void main() {
  vec2 d = gl_PointCoord - 0.5;
  if (dot(d, d) > 0.25) discard;
  vec3 c = vec3(0.82, 0.86, 0.9) * vShade * uSunColor + 0.25 * uSkyLight;
  outColor = vec4(tonemap(c), 1.0);
}
