#version 300 es
// The water at a few points (src/sim/probe.ts): fragment i of a row samples the sim's state at
// uPoints[i] (texel coordinates in the domain, texel (0,0)'s centre at 0) the way the sea's
// vertices see it: bilinear between texel centres, clamped at the border, times the fade the
// sea applies over the absorbing band (shaders/sea.vert, simFade).
//   R height (m) · G vertical velocity (m/s) · BA 0
precision highp float;
precision highp int;

// DRAWN 1: uState and uCoarse are the drawn wake instead (src/sim/drawn-wake.ts, R height),
// blended by uBlend, as the sea's vertices sample it under a wind sea (shaders/sea.vert); uCells
// is the domain's size in cells.
uniform highp sampler2D uState;
uniform vec2 uPoints[16];
uniform float uEdgeCells;
#if DRAWN
uniform highp sampler2D uCoarse;
uniform float uBlend;
uniform float uCells;
#endif

out vec4 outProbe;

vec2 hv(ivec2 p, ivec2 n) {
  return texelFetch(uState, clamp(p, ivec2(0), n - 1), 0).rg;
}

void main() {
  int i = int(gl_FragCoord.x);
  vec2 p = uPoints[i];
#if DRAWN
  {
    vec2 uv = (p + 0.5) / uCells;
    vec2 e = min(uv, 1.0 - uv) * uCells;
    float fade = smoothstep(0.0, uEdgeCells, min(e.x, e.y));
    float h = mix(textureLod(uState, uv, 0.0).r, textureLod(uCoarse, uv, 0.0).r, uBlend);
    outProbe = vec4(h * fade, 0.0, 0.0, 0.0);
    return;
  }
#endif
  ivec2 n = textureSize(uState, 0);
  vec2 f = floor(p);
  vec2 t = p - f;
  ivec2 q = ivec2(f);
  vec2 a = mix(hv(q, n), hv(q + ivec2(1, 0), n), t.x);
  vec2 b = mix(hv(q + ivec2(0, 1), n), hv(q + ivec2(1, 1), n), t.x);
  vec2 uv = (p + 0.5) / vec2(n);
  vec2 e = min(uv, 1.0 - uv) * vec2(n);
  float fade = smoothstep(0.0, uEdgeCells, min(e.x, e.y));
  outProbe = vec4(mix(a, b, t.y) * fade, 0.0, 0.0);
}
