#version 300 es
// Bakes one face of the sky cube map. Runs once at start-up (six passes), never per frame.
precision highp float;

#include "noise.glsl"
#include "sky-color.glsl"

uniform int uFace; // 0..5 = +X, -X, +Y, -Y, +Z, -Z (GL cube-map face order)

in vec2 vUv;
out vec4 fragColor;

// The GL cube-map face conventions (sc, tc, ma), inverted: which direction texel (s, t) of a
// face looks along.
vec3 faceDirection(int face, vec2 uv) {
  float sc = uv.x * 2.0 - 1.0;
  float tc = uv.y * 2.0 - 1.0;
  if (face == 0) return vec3(1.0, -tc, -sc);
  if (face == 1) return vec3(-1.0, -tc, sc);
  if (face == 2) return vec3(sc, 1.0, tc);
  if (face == 3) return vec3(sc, -1.0, -tc);
  if (face == 4) return vec3(sc, -tc, 1.0);
  return vec3(-sc, -tc, -1.0);
}

void main() {
  vec3 d = normalize(faceDirection(uFace, vUv));
  fragColor = vec4(skyColor(d), 1.0);
}
