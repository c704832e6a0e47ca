#version 300 es
// ?debug=sim: left half the height field as a diverging map (blue below still water, red above,
// full colour at ±uRange metres), right half the spray (black 0 .. white 1); the absorbing
// band is shaded darker. +x to the right, +z up.
precision highp float;

uniform sampler2D uSurface;
uniform float uRange;
uniform float uSpongeFraction;

in vec2 vUv;
out vec4 fragColor;

void main() {
  bool left = vUv.x < 0.5;
  vec2 uv = vec2(fract(vUv.x * 2.0), vUv.y);
  vec4 s = texture(uSurface, uv);
  vec3 col;
  if (left) {
    float t = clamp(s.r / uRange, -1.0, 1.0);
    col = t > 0.0 ? mix(vec3(0.5), vec3(0.95, 0.12, 0.08), t) : mix(vec3(0.5), vec3(0.08, 0.28, 0.95), -t);
  } else {
    col = vec3(max(s.a, 0.0));
  }
  vec2 e = min(uv, 1.0 - uv);
  if (min(e.x, e.y) < uSpongeFraction) col = col * 0.8 + 0.04;
  // A thin divider between the two views.
  if (abs(vUv.x - 0.5) < 0.002) col = vec3(1.0, 0.85, 0.2);
  fragColor = vec4(col, 1.0);
}
