#version 300 es
// A droplet: a round white point, opaque (the picture's passes do not blend). Its light is the
// foam's (white-water.glsl), seen on its lit side, in linear values, tone-mapped at the
// camera's exposure like the rest of the picture.
precision mediump float;
in float vShade;
uniform vec3 uSunColor;
uniform vec3 uSkyLight;  // the sky's mean colour (linear): half the zenith's plus half the horizon's
out vec4 outColor;

#include "tonemap.glsl"
#include "white-water.glsl"

void main() {
  vec2 d = gl_PointCoord - 0.5;
  if (dot(d, d) > 0.25) discard;
  outColor = vec4(tonemap(whiteWaterLight(1.0, uSunColor * vShade, uSkyLight)), 1.0);
}
