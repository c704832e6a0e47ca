#version 300 es
// The boat, one group at a time from a single vertex buffer. Positions are relative to the eye
// (uModel includes the boat's offset from the eye), so float32 holds far from the world origin.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;

uniform mat4 uModel;      // boat part → eye-relative world
uniform mat3 uNormalMat;  // inverse-transpose of uModel's 3×3
uniform mat4 uViewProj;   // eye-relative world → clip

out vec3 vPos;            // eye-relative world
out vec3 vNormal;
out vec2 vUv;

void main() {
  vec4 p = uModel * vec4(aPosition, 1.0);
  vPos = p.xyz;
  vNormal = uNormalMat * aNormal;
  vUv = aUv;
  gl_Position = uViewProj * p;
}
