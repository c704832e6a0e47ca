#version 300 es
// The sky where sea and boat left the far plane: one tap of the display cube (sky.ts), which
// holds the sky already tone-mapped, so this costs a look-up per pixel and nothing more.
precision highp float;

uniform samplerCube uSkyDisplay;

in vec3 vDir;
out vec4 fragColor;

void main() {
  fragColor = vec4(texture(uSkyDisplay, vDir).rgb, 1.0);
}
