#version 300 es
// The sea grid: one P×P patch, placed per node (src/render/sea-grid.ts), morphed toward the
// next coarser lattice with distance (CDLOD), displaced by the wind sea (WIND_SEA 1: its
// cascades' chop and height, src/render/wind-sea-textures.ts) and by the simulation's height.
// Positions are relative to the render origin (a multiple of every node size, placed on the
// CPU in doubles: uViewProjRel, uEyeRel, aNode), so float32 keeps millimetres however far the
// boat has gone.
precision highp float;
precision highp int;

#include "sky-dome.glsl"

layout(location = 0) in vec3 aGrid;  // lattice i, j (0..P) and slot (eye-plane nodes)
layout(location = 1) in vec4 aNode;  // x, z relative to the origin (m), size (m), level

uniform mat4 uViewProjRel;   // view-projection for positions relative to the origin
uniform vec3 uEyeRel;        // the eye relative to the origin
uniform float uPatch;        // P
uniform vec2 uMorph;         // where morphing starts (a fraction of a level's range), level 0's range (m)
uniform int uLevels;
uniform bool uSplit;         // drawing eye-plane nodes: node data from uSlots
uniform vec4 uSlots[MAX_SPLIT_NODES];

// The surface texture (sim-surface.frag): R height (m), G ∂h/∂x, B ∂h/∂z, A spray.
uniform sampler2D uSurface;
uniform vec2 uSimOffset;     // texel (0,0)'s centre relative to the origin (m)
uniform float uSimCell;      // m
uniform float uSimSize;      // cells
uniform float uSimEdgeCells; // cells over which the sim calms its border (its sponge band)
// The far field (src/sim/far-field.ts: R height, G ∂h/∂x, B ∂h/∂z), drawn where the fine one
// fades out, so the wake goes on past the fine domain without a seam; uFarOn 0 where there is none.
uniform sampler2D uFarSurface;
uniform vec2 uFarOffset;     // its texel (0,0)'s centre relative to the origin (m)
uniform float uFarCell;
uniform float uFarSize;
uniform float uFarEdgeCells;
uniform float uFarOn;

#if WIND_SEA
// The wind sea's cascades: layer c of uSeaDisp holds (Dx, h, Dz) over a tile; uCascade[c] is
// (u, v of the render origin in the tile, 1 / tile (1/m), log2 of the tile's cell (m)).
uniform highp sampler2DArray uSeaDisp;
uniform highp sampler2DArray uSeaSlope;  // (∂h/∂x, ∂h/∂z, compression, 0), as sea.frag reads it
uniform vec4 uCascade[4];
uniform int uGeoCascades;
uniform int uVertexCascades;  // the first cascades, whose waves are long enough to shade per vertex
uniform float uSeaTopLod;    // the cascades' top mip level (log2 of their texels a side)
uniform vec2 uLod;           // the grid's finest spacing (m), and spacing per metre of distance
// The wake smoothed to the grid's spacing (src/sim/drawn-wake.ts): two box-filtered levels of
// the surface's height, blended by uWakeBlend, as a trilinear tap at drawnWakeLod would give it.
uniform sampler2D uWakeFine;
uniform sampler2D uWakeCoarse;
uniform float uWakeBlend;
out vec2 vRest;              // where the surface point rests before the chop, relative to the origin
out vec3 vWindSlope;         // the long cascades' slopes and compression (src/render/sea.ts)
#endif

uniform sampler2D uSkyDome;  // the sky's upper hemisphere (sky-dome.glsl)
uniform float uHazeM;        // distance over which haze reaches 1 − 1/e

out vec3 vPos;               // relative to the origin
out vec2 vSimUv;
out float vSimFade;
out vec2 vFarUv;
out float vFarWeight;        // the far field's share: (1 − the fine fade) × its own fade
out vec4 vHaze;              // rgb: the sky's colour just above the horizon this way; a: amount

// 1 inside the simulated square, fading to 0 over its absorbing band's width at the border,
// where the sponge has already calmed the water: no seam where the domain ends. The band's
// width comes from the sim (WaterSurface.edgeCells), so the two cannot drift apart.
float edgeFade(vec2 uv, float size, float edgeCells) {
  vec2 e = min(uv, 1.0 - uv) * size;
  return smoothstep(0.0, edgeCells, min(e.x, e.y));
}

void main() {
  vec4 node = uSplit ? uSlots[int(aGrid.z)] : aNode;
  float spacing = node.z / uPatch;
  vec2 pos = node.xy + aGrid.xy * spacing;
  // Cascade: morph toward level l+1's lattice by the distance; a vertex fully morphed is on
  // that lattice and may morph on toward l+2 (morph bands of neighbouring levels do not overlap),
  // so the vertex's place depends only on where it is, not on which node drew it.
  for (int l = int(node.w); l < 16; l++) {
    if (l >= uLevels - 1) break;
    float range = uMorph.y * exp2(float(l));
    float d = distance(vec3(pos.x, 0.0, pos.y), uEyeRel);
    float m = clamp((d - uMorph.x * range) / ((1.0 - uMorph.x) * range), 0.0, 1.0);
    if (m <= 0.0) break;
    float s = spacing * exp2(float(l) - node.w);
    vec2 g = floor(pos / s + 0.5);
    vec2 odd = g - 2.0 * floor(g * 0.5);
    pos -= odd * s * m;
    if (m < 1.0) break;
  }
  float sea = 0.0;
#if WIND_SEA
  vRest = pos;
  // Each cascade at the mip level whose cell matches the vertex spacing here: near the eye the
  // full tile (the surface seaHeightAt reads), farther its waves averaged, not aliased.
  float lodSpacing = max(uLod.x, distance(vec3(pos.x, 0.0, pos.y), uEyeRel) * uLod.y);
  vec3 d = vec3(0.0);
  vec3 ws = vec3(0.0);
  for (int c = 0; c < 4; c++) {
    if (c >= uGeoCascades && c >= uVertexCascades) break;
    vec4 k = uCascade[c];
    vec3 uvl = vec3(k.xy + pos * k.z, float(c));
    float lod = max(0.0, log2(lodSpacing) - k.w);
    // From the top level (1×1) on, a tap gives the tile's mean, which waves do not have (zero
    // to 1e-10 m): the taps are left out there, far away, and for every finer cascade too
    // (their levels lie further up). A branch the same for whole nodes skips its work.
    if (lod >= uSeaTopLod) break;
    if (c < uGeoCascades) d += textureLod(uSeaDisp, uvl, lod).xyz;
    // The longest waves' slopes, at their geometry's level: one filtered tap per vertex instead
    // of one per fragment (a software renderer pays about 4 ms a frame for each, sea.frag).
    if (c < uVertexCascades) ws += textureLod(uSeaSlope, uvl, lod).xyz;
  }
  vWindSlope = ws;
  pos += d.xz;
  sea = d.y;
#endif
  vec2 uv = ((pos - uSimOffset) / uSimCell + 0.5) / uSimSize;
  float fade = edgeFade(uv, uSimSize, uSimEdgeCells);
  vec2 farUv = ((pos - uFarOffset) / uFarCell + 0.5) / uFarSize;
  float farWeight = uFarOn * (1.0 - fade) * edgeFade(farUv, uFarSize, uFarEdgeCells);
  float far = farWeight > 0.0 ? textureLod(uFarSurface, farUv, 0.0).r * farWeight : 0.0;
#if WIND_SEA
  float h = sea + far + (fade > 0.0 ? mix(textureLod(uWakeFine, uv, 0.0).r, textureLod(uWakeCoarse, uv, 0.0).r, uWakeBlend) * fade : 0.0);
#else
  float h = far + (fade > 0.0 ? textureLod(uSurface, uv, 0.0).r * fade : 0.0);
#endif
  vPos = vec3(pos.x, h, pos.y);
  vSimUv = uv;
  vSimFade = fade;
  vFarUv = farUv;
  vFarWeight = farWeight;
  // Haze toward the horizon takes the colour of the sky just above it in this direction, so sea
  // and sky meet without a line. The sky varies slowly along the horizon and the amount slowly
  // with distance: per vertex is enough (one cube tap fewer per fragment).
  vec3 toEye = uEyeRel - vPos;
  float dist = length(toEye);
  vec3 horizonDir = normalize(vec3(-toEye.x, 0.002 * dist, -toEye.z));
  vHaze = vec4(textureLod(uSkyDome, domeUv(horizonDir), 0.0).rgb, 1.0 - exp(-dist / uHazeM));
  gl_Position = uViewProjRel * vec4(vPos, 1.0);
}
