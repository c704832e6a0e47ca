#version 300 es
// The sea's shading: normals from the simulation per fragment plus fine ripples from the detail
// texture; mostly the sky's reflection weighted by Fresnel, a slight diffuse body colour, the
// sun's glint, foam where the spray passes a threshold, and haze toward the horizon (its colour
// and amount come per vertex). Every fragment makes four taps (software rendering pays per tap,
// docs/performance.md): the sim's surface, two detail layers and the sky's reflection on a
// glassy sea; under a wind sea (WIND_SEA 1) the drifting detail layer gives way to one tap of
// the finest cascades' sum, the longer cascades' slopes coming per vertex (src/render/sea.ts).
precision highp float;

#include "tonemap.glsl"
#include "sky-dome.glsl"
#include "white-water.glsl"

uniform vec3 uEyeRel;
uniform vec3 uSunDir;
uniform vec3 uSunColor;
uniform vec3 uWaterColor;    // the body colour seen looking straight down at level water (linear)
uniform sampler2D uSkyDome;  // the sky's upper hemisphere (sky-dome.glsl)
uniform sampler2D uSurface;  // R height, G ∂h/∂x, B ∂h/∂z, A spray
uniform sampler2D uDetail;   // RG ripple slope (0.5 = flat), B foam noise ÷ 2, A ripple height
uniform float uDetailTileM;  // metres per detail tile; the render origin is a whole number of tiles
uniform float uTime;         // simulation seconds
uniform float uFoamThreshold;
#if WIND_SEA
// The wind sea's slopes and whitecaps (src/render/sea.ts): the longest cascades' per vertex
// (vWindSlope), cascades uVertexCascades…uCascades−1 with a tap each (sea.vert has the layout
// of uCascade), and the finest one or two in one tap of their sum (uSeaSum: its tile's place
// and 1 / tile in uSum, as uCascade's).
uniform highp sampler2DArray uSeaSlope;
uniform vec4 uCascade[4];
uniform highp int uVertexCascades;  // highp: sea.vert declares it too (ints are highp there)
uniform int uCascades;
uniform sampler2D uSeaSum;    // bytes: 127 is zero, 0 and 254 ∓uSumRange (slopes, compression)
uniform vec4 uSum;
uniform vec2 uSumRange;
uniform vec2 uWhitecap;      // the summed compression where whitecaps start, and where they are full
in vec2 vRest;
in vec3 vWindSlope;
#endif

in vec3 vPos;
in vec2 vSimUv;
in float vSimFade;
in vec2 vFarUv;
in float vFarWeight;
uniform sampler2D uFarSurface;  // the far field beyond the fine one (sea.vert)
in vec4 vHaze;
out vec4 fragColor;

#if DEBUG_SURFACE
// debug=surface-xz / surface-y (src/types.ts): the surface's world position, 16 bits in two
// 8-bit channels (hi, lo) each.
uniform vec2 uOriginMod;     // the render origin's x, z mod 256 m
vec2 pack16(float t) {
  float v = floor(clamp(t, 0.0, 1.0) * 65535.0 + 0.5);
  float hi = floor(v / 256.0);
  return vec2(hi, v - hi * 256.0) / 255.0;
}
#endif


void main() {
#if DEBUG_SURFACE
  // The canvas's alpha is not kept (it is opaque), so each page carries one 16-bit number in RG
  // and a byte of z in B: x and z's high byte, or the height and z's low byte.
  vec2 w = mod(vPos.xz + uOriginMod, 256.0) / 256.0;
  vec2 z = pack16(w.y);
#if DEBUG_SURFACE == 1
  fragColor = vec4(pack16(w.x), z.x, 1.0);
#else
  fragColor = vec4(pack16((vPos.y + 32.0) / 64.0), z.y, 1.0);
#endif
  return;
#endif
  vec3 toEye = uEyeRel - vPos;
  float dist = length(toEye);
  vec3 V = toEye / dist;

  // Every cell's slope (level 0), also where the wake's geometry is drawn smoothed (sea.vert).
  // A is the white water above 0 and the slick it leaves below (sim-surface.frag): one field,
  // so filtering across the foam's edge stays right.
  vec4 surf = textureLod(uSurface, vSimUv, 0.0);
  vec2 slope = surf.gb * vSimFade;
  float spray = max(surf.a, 0.0) * vSimFade;
  float slick = slickOf(surf.a) * vSimFade;
  // Beyond the fine domain the far field's slopes, and the slick it carries on for minutes
  // (one more tap, only where it has a share).
  if (vFarWeight > 0.0) {
    vec4 far = textureLod(uFarSurface, vFarUv, 0.0);
    slope += far.gb * vFarWeight;
    spray += max(far.a, 0.0) * vFarWeight;
    slick += slickOf(far.a) * vFarWeight;
  }
  // The still detail layer: its tap holds the foam's lace (B) and, under wind, the ripples
  // shorter than any cascade (period uDetailTileM / 8 = 8 m, which divides the render origin's
  // spacing, so the pattern never jumps).
  vec4 fine = texture(uDetail, vPos.xz * (8.0 / uDetailTileM));
  float whitecap = 0.0;
#if WIND_SEA
  // The wind sea's slopes from every cascade (mip-mapped: far away, averaged), and whitecaps
  // where their summed compression nears a fold (src/sea/wind-sea.ts). The slick damps the
  // short waves (the finest cascades' sum and the ripples), not the long ones.
  float calm = 1.0 - 0.85 * slick;
  vec3 ws = vWindSlope + (texture(uSeaSum, uSum.xy + vRest * uSum.z).xyz * (255.0 / 127.0) - 1.0) * uSumRange.xxy * calm;
  for (int c = 0; c < 4; c++) {
    if (c >= uCascades) break;
    if (c < uVertexCascades) continue;
    vec4 k = uCascade[c];
    ws += texture(uSeaSlope, vec3(k.xy + vRest * k.z, float(c))).xyz;
  }
  slope += ws.xy;
  float squeeze = ws.z;
  whitecap = smoothstep(uWhitecap.x, uWhitecap.y, squeeze);
  slope += (fine.rg * 2.0 - 1.0) * 0.05 * calm;
#endif
  // Without wind the sea is glassy: the wake's slopes alone, the sky mirrored.
  vec3 N = normalize(vec3(-slope.x, 1.0, -slope.y));

  vec3 R = reflect(-V, N);
  // A reflection pointing below the horizon would see the sea itself; mirror it up instead.
  R.y = abs(R.y);
  vec3 sky = texture(uSkyDome, domeUv(R)).rgb;

  // Fresnel's reflectance of unpolarised light on water (n = 1.333), not Schlick's fit, which
  // gives half of it at 50–65° from the normal, the angles a chase camera sees (docs/wake.md).
  float cosV = clamp(dot(N, V), 1e-4, 1.0);
  float g = sqrt(0.7769 + cosV * cosV);
  float fa = (g - cosV) / (g + cosV);
  float fb = (cosV * (g + cosV) - 1.0) / (cosV * (g - cosV) + 1.0);
  float fresnel = 0.5 * fa * fa * (1.0 + fb * fb);

  float diffuse = max(dot(N, uSunDir), 0.0);
  // Light scattered back out of the water, in proportion to the light that entered it under
  // this patch of sea: the sky's share (a quarter with the sun 24° up) whatever the slope, the
  // sun's as the facet meets it, per unit of level area (N·L / (N_y·L_y), 1 on flat water). A
  // slope s toward a sun of elevation e lets in 1 + s / tan e as much: the faces that turn to
  // a low sun are lighter (docs/wake.md, "Why it is seen").
  float sunIn = diffuse / (N.y * max(uSunDir.y, 0.05));
  vec3 body = uWaterColor * (0.25 + 0.75 * sunIn) * (0.6 + 0.4 * uSunColor);
  vec3 col = mix(body, sky, fresnel);

  // The sun's glint: a sharp lobe about the mirror direction, broadened by the ripples.
  // x^n = exp(n·ln x) ≈ exp(−n·(1 − x)) near x = 1, where the lobe is; away from it both are ~0.
  vec3 H = normalize(uSunDir + V);
  float nh = 1.0 - dot(N, H);
#if WIND_SEA
  float spec = exp2(nh * (-1600.0 * 1.442695)) * 40.0 + exp2(nh * (-160.0 * 1.442695)) * 0.4;
#else
  // Glassy water has no ripples to spread the sun: its image is about the sun's own size (a
  // normal within 0.6° of the half vector, the mirrored ray within 1.2° of the sun), so only
  // the facets of the wake that face it light up: glitter along its crests.
  float spec = exp2(nh * (-16000.0 * 1.442695)) * 60.0;
#endif
  col += uSunColor * spec * fresnel * 4.0;

  // White water: solid where the spray is near 1 (churned), and as it thins, holes open in the
  // lace's cells (B: a cellular network, 1 on the cells' edges) and grow until only threads
  // are left, so the lane breaks into lace and streaks rather than clumps (docs/wake.md,
  // "White water"). Whitecaps take the same lace.
  float lace = 2.0 * fine.b;
  float white = max(spray, whitecap);
  float left = max(1.0 - white, 0.0);  // the fine and far shares may sum past 1 by a rounding
  float open = left * sqrt(left);
  float foam = smoothstep(open, open + 0.25, lace) * smoothstep(uFoamThreshold * 0.5, uFoamThreshold, white);
  vec3 foamColor = whiteWaterLight(diffuse, uSunColor, sky);
  col = mix(col, foamColor, foam);

  col = mix(col, vHaze.rgb, vHaze.a);
  fragColor = vec4(tonemap(col), 1.0);
}
