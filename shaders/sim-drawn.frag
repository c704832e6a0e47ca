#version 300 es
// The wake as the sea's vertices draw it under a wind sea (src/sim/drawn-wake.ts): each texel
// holds the mean height of a uBlock × uBlock square of uSrc's texels, what a box-filtered mip
// level holds, made by a pass instead of generateMipmap.
precision highp float;
precision highp int;

uniform highp sampler2D uSrc;
uniform int uBlock;  // 1 or an even number of texels a side

out vec4 outHeight;

void main() {
  ivec2 o = ivec2(gl_FragCoord.xy) * uBlock;
  if (uBlock == 1) {
    outHeight = vec4(texelFetch(uSrc, o, 0).r, 0.0, 0.0, 0.0);
    return;
  }
  // A bilinear tap on the corner that four texels share is their mean, so (uBlock / 2)² taps.
  vec2 texel = 1.0 / vec2(textureSize(uSrc, 0));
  int hb = uBlock / 2;
  float sum = 0.0;
  for (int j = 0; j < hb; j++) {
    for (int i = 0; i < hb; i++) sum += textureLod(uSrc, vec2(o + ivec2(2 * i + 1, 2 * j + 1)) * texel, 0.0).r;
  }
  outHeight = vec4(sum / float(hb * hb), 0.0, 0.0, 0.0);
}
