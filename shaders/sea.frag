#version 300 es
// The sea's shading: normals from the simulation per fragment plus fine ripples from the detail
// texture; mostly the sky's reflection weighted by Fresnel, a slight diffuse body colour, the
// sun's glint, foam where the spray passes a threshold, and haze toward the horizon.
precision highp float;

#include "tonemap.glsl"

uniform vec3 uEyeRel;
uniform vec3 uSunDir;
uniform vec3 uSunColor;
uniform vec3 uWaterColor;    // the body colour seen looking straight down (linear)
uniform samplerCube uSky;
uniform sampler2D uSurface;  // R height, G ∂h/∂x, B ∂h/∂z, A spray
uniform sampler2D uDetail;   // RG ripple slope (0.5 = flat), B foam noise, A ripple height
uniform float uDetailTileM;  // metres per detail tile; the render origin is a whole number of tiles
uniform float uTime;         // simulation seconds
uniform float uHazeM;        // distance over which haze reaches 1 − 1/e
uniform float uFoamThreshold;

in vec3 vPos;
in vec2 vSimUv;
in float vSimFade;
out vec4 fragColor;

vec2 ripple(vec2 p, float scale, vec2 drift, float bias) {
  vec4 t = texture(uDetail, (p / uDetailTileM) * scale + drift * uTime, bias);
  return t.rg * 2.0 - 1.0;
}

void main() {
  vec3 toEye = uEyeRel - vPos;
  float dist = length(toEye);
  vec3 V = toEye / dist;

  vec4 surf = texture(uSurface, vSimUv);
  vec2 slope = surf.gb * vSimFade;
  // Two layers of small ripples drifting in different directions: the sea is never a mirror.
  // Their strength is an open-ocean calm; the wake's slopes from the simulation add on top.
  vec2 r = ripple(vPos.xz, 1.0, vec2(0.011, 0.004), 0.0) * 0.09 + ripple(vPos.xz, 4.0, vec2(-0.006, 0.017), 0.0) * 0.05;
  slope += r;
  vec3 N = normalize(vec3(-slope.x, 1.0, -slope.y));

  vec3 R = reflect(-V, N);
  // A reflection pointing below the horizon would see the sea itself; mirror it up instead.
  R.y = abs(R.y);
  vec3 sky = texture(uSky, R).rgb;

  float cosV = max(dot(N, V), 0.0);
  float fresnel = 0.02 + 0.98 * pow(1.0 - cosV, 5.0);

  float diffuse = max(dot(N, uSunDir), 0.0);
  // Light scattered back out of the water: a little sun, a little sky.
  vec3 body = uWaterColor * (0.35 + 0.65 * diffuse) * (0.6 + 0.4 * uSunColor);
  vec3 col = mix(body, sky, fresnel);

  // The sun's glint: a sharp lobe about the mirror direction, broadened by the ripples.
  // Away from the lobe both terms are below 1e-7 (0.9^160): skip the pow()s there, which in
  // software rendering is most of the screen.
  vec3 H = normalize(uSunDir + V);
  float nh = dot(N, H);
  if (nh > 0.9) {
    float spec = pow(nh, 1600.0) * 40.0 + pow(nh, 160.0) * 0.4;
    col += uSunColor * spec * fresnel * 4.0;
  }

  // Foam and spray: white where the spray passes the threshold, broken up by two scales of noise.
  float spray = surf.a * vSimFade;
  // Derivatives are taken here, in uniform control flow; inside the branch the taps use them.
  vec2 dpx = dFdx(vPos.xz);
  vec2 dpy = dFdy(vPos.xz);
  // The noise can at most scale spray by 1.7: below threshold / 1.7 there is no foam, and the
  // two taps are skipped (nearly all of the open sea).
  if (spray * 1.7 > uFoamThreshold) {
    // Periods of 8 m and 2 m divide the render origin's spacing, so the pattern never jumps.
    float n1 = textureGrad(uDetail, vPos.xz / 8.0, dpx / 8.0, dpy / 8.0).b;
    float n2 = textureGrad(uDetail, vPos.xz / 2.0 + 0.37, dpx / 2.0, dpy / 2.0).b;
    float foam = smoothstep(uFoamThreshold, uFoamThreshold + 0.25, spray * (0.1 + 1.1 * n1 * n1 + 0.5 * n2));
    vec3 foamColor = vec3(0.82, 0.86, 0.9) * (0.45 + 0.55 * diffuse) * uSunColor + 0.25 * sky;
    col = mix(col, foamColor, foam);
  }

  // Haze toward the horizon: the colour of the sky just above the horizon in this direction,
  // so sea and sky meet without a line.
  vec3 horizonDir = normalize(vec3(-V.x, 0.0, -V.z) + vec3(0.0, 0.002, 0.0));
  vec3 haze = texture(uSky, horizonDir).rgb;
  col = mix(col, haze, 1.0 - exp(-dist / uHazeM));

  fragColor = vec4(tonemap(col), 1.0);
}
