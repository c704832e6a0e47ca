#version 300 es
// Bakes the sky: one face of a cube map per pass, or the dome. Runs at start-up, never per frame.
// DOME 1: the upper hemisphere, linear radiance, for the sea's reflections (sky-dome.glsl).
// DOME 0, DISPLAY 0: a cube face of linear radiance, for the boat's sky light.
// DOME 0, DISPLAY 1: a cube face tone-mapped and encoded for the canvas, which the sky pass
// shows with one tap and no arithmetic.
precision highp float;

#include "noise.glsl"
#include "tonemap.glsl"
#include "sky-dome.glsl"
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
#if DOME
  vec3 d = domeDirection(vUv);
#else
  vec3 d = normalize(faceDirection(uFace, vUv));
#endif
#if DISPLAY
  fragColor = vec4(tonemap(skyColor(d)), 1.0);
#else
  fragColor = vec4(skyColor(d), 1.0);
#endif
}
