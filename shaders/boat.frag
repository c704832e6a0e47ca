#version 300 es
// The boat's parts: diffuse and specular light from the scene's one sun, with a strength per
// part, a texture per material, and sky light from the cube map as ambient.
precision highp float;

#include "tonemap.glsl"

uniform sampler2D uTex;
uniform samplerCube uSky;
uniform float uSkyLod;  // the sky-light cube's level that averages it over tens of degrees (src/render/sky.ts)
uniform vec3 uColor;       // the part's paint or material colour (linear)
uniform vec3 uMaterial;    // diffuse strength, specular strength, shininess
uniform vec2 uTexScale;    // texture repeats along u, v
uniform vec3 uSunDir;
uniform vec3 uSunColor;

in vec3 vPos;
in vec3 vNormal;
in vec2 vUv;
out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormal);
  // Two-sided where a part's back face is seen (thin trim, blades).
  if (!gl_FrontFacing) N = -N;
  vec3 V = normalize(-vPos);
  vec3 albedo = uColor * texture(uTex, vUv * uTexScale).rgb;
  float diffuse = max(dot(N, uSunDir), 0.0) * uMaterial.x;
  vec3 H = normalize(uSunDir + V);
  float spec = pow(max(dot(N, H), 0.0), uMaterial.z) * uMaterial.y * step(0.0, dot(N, uSunDir));
  // Sky light from the direction the surface faces: the sky averaged about it (a coarse mip),
  // so a surface turning under a cloud's edge does not flicker between cloud and blue.
  vec3 ambient = textureLod(uSky, N, uSkyLod).rgb * 0.55 + vec3(0.02);
  vec3 col = albedo * (ambient + uSunColor * diffuse) + uSunColor * spec;
  fragColor = vec4(tonemap(col), 1.0);
}
