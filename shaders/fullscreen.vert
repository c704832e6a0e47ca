#version 300 es
// One triangle over the whole viewport, from gl_VertexID alone (no vertex buffer).
// vUv runs 0..1 across the viewport; texel centres land on (i + 0.5) / size.
out vec2 vUv;

void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  vUv = p;
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
