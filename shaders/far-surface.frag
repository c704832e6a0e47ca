#version 300 es
// The far field as the sea draws it (src/sim/far-field.ts), once a frame: its height between
// its last two states at the fine simulation's time (uFrac of the way from the state it last
// stepped from to the one it reached), and the slopes of that height.
//   R height (m) · G ∂h/∂x · B ∂h/∂z (central differences) · A 0
precision highp float;
precision highp int;

uniform highp sampler2D uPrev;  // the state the last far step started from, in the domain before it moved
uniform highp sampler2D uCur;   // the state it reached
uniform ivec2 uShift;           // the far domain's move at that step (uPrev's texel = ij + shift)
uniform float uFrac;
uniform float uCellSize;

out vec4 outSurface;

float heightAt(ivec2 p, ivec2 n) {
  p = clamp(p, ivec2(0), n - 1);
  ivec2 q = p + uShift;
  float before = q.x < 0 || q.y < 0 || q.x >= n.x || q.y >= n.y ? 0.0 : texelFetch(uPrev, q, 0).r;
  return mix(before, texelFetch(uCur, p, 0).r, uFrac);
}

void main() {
  ivec2 ij = ivec2(gl_FragCoord.xy);
  ivec2 n = textureSize(uCur, 0);
  float inv = 1.0 / (2.0 * max(uCellSize, 1e-3));
  float dx = (heightAt(ij + ivec2(1, 0), n) - heightAt(ij - ivec2(1, 0), n)) * inv;
  float dz = (heightAt(ij + ivec2(0, 1), n) - heightAt(ij - ivec2(0, 1), n)) * inv;
  outSurface = vec4(heightAt(ij, n), dx, dz, 0.0);
}
