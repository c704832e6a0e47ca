#version 300 es
precision highp float;

#include "tonemap.glsl"

uniform samplerCube uSky;

in vec3 vDir;
out vec4 fragColor;

void main() {
  vec3 col = texture(uSky, normalize(vDir)).rgb;
  fragColor = vec4(tonemap(col), 1.0);
}
