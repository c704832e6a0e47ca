#version 300 es
// The far field takes the fine simulation's water where the fine one holds it (src/sim/far-field.ts):
// each far cell whose box lies inside the fine domain, away from its band, becomes the fine
// state's mean over the cell (R fine cells wide, centred on the far cell's centre: for an odd R
// the R cells about the one that shares its centre; for an even R, R + 1 of them with the outer
// rows and columns at half weight), blended in over two far cells at that region's edge; the
// far state is kept everywhere else. All four channels: the white water and the slick it leaves
// go on with the water as its waves do (the slick outlasts the fine domain by minutes).
//   R height (m) · G vertical velocity (m/s) · B spray · A slick, as the fine state's
precision highp float;
precision highp int;

uniform highp sampler2D uFar;
uniform highp sampler2D uFine;
uniform ivec2 uFineOffset;  // the fine texel whose centre is the far texel (0,0)'s centre
uniform int uRatio;         // fine cells per far cell
uniform float uFineBand;    // fine cells at the fine border that are not taken

out vec4 outState;

void main() {
  ivec2 ij = ivec2(gl_FragCoord.xy);
  vec4 far = texelFetch(uFar, ij, 0);
  ivec2 n = textureSize(uFine, 0);
  int h = uRatio / 2;
  ivec2 c = uFineOffset + ij * uRatio;
  ivec2 lo = c - h;
  ivec2 hi = c + h;
  float e = float(min(min(lo.x, lo.y), min(n.x - 1 - hi.x, n.y - 1 - hi.y)));
  float w = smoothstep(uFineBand, uFineBand + 2.0 * float(uRatio), e);
  if (w <= 0.0) {
    outState = far;
    return;
  }
  vec4 sum = vec4(0.0);
  // The outer taps' weight: half for an even R (R + 1 taps), whole for an odd one (R taps).
  float outer = uRatio % 2 == 0 ? 0.5 : 1.0;
  for (int b = -h; b <= h; b++) {
    float wb = b == -h || b == h ? outer : 1.0;
    for (int a = -h; a <= h; a++) {
      float wa = a == -h || a == h ? outer : 1.0;
      sum += (wa * wb) * texelFetch(uFine, c + ivec2(a, b), 0);
    }
  }
  outState = mix(far, sum / float(uRatio * uRatio), w);
}
