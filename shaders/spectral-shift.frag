#version 300 es
// Dispersive step at half rate, the step between an update's two halves (src/sim/spectral.ts):
// the state only follows the domain (texel ij of the new state is ij + uShift of the old, what
// comes in starts calm), so what is read back or drawn stays where it is in the world.
precision highp float;
precision highp int;

uniform highp sampler2D uState;
uniform ivec2 uShift;

out vec4 outState;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy) + uShift;
  ivec2 n = textureSize(uState, 0);
  outState = p.x < 0 || p.y < 0 || p.x >= n.x || p.y >= n.y ? vec4(0.0) : texelFetch(uState, p, 0);
}
