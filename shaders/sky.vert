#version 300 es
// The sky cube around the camera. Only the camera's rotation applies (uViewRotProj has no
// translation), so the sky turns with the camera but never moves: it is infinitely far away.
layout(location = 0) in vec3 aPosition;

uniform mat4 uViewRotProj;

out vec3 vDir;

void main() {
  vDir = aPosition;
  vec4 p = uViewRotProj * vec4(aPosition, 1.0);
  // z = w puts every sky fragment on the far plane, so with LEQUAL it only fills what the sea
  // and boat left empty (the sky is drawn last, each pixel once).
  gl_Position = p.xyww;
}
