// The sky's radiance in a direction: one function, used to bake the cube map and nowhere else,
// so the sky the camera sees and the sky the sea reflects are the same sky.
uniform vec3 uSunDir;      // unit vector toward the sun (world space)
uniform vec3 uZenith;      // colour straight up
uniform vec3 uHorizon;     // colour at the horizon (also the haze colour of the far sea)
uniform vec3 uSunColor;
uniform float uCloudCover; // 0 clear .. 1 overcast

vec3 skyColor(vec3 d) {
  float e = d.y;
  float up = max(e, 0.0);
  // Rayleigh-like: saturated overhead, pale and bright toward the horizon.
  vec3 col = mix(uHorizon, uZenith, pow(up, 0.45));
  float sunCos = dot(d, uSunDir);
  float toward = max(sunCos, 0.0);
  // Aerosols brighten and warm the whole sky around the sun, most near the horizon.
  col += uSunColor * (0.10 * pow(toward, 4.0) + 0.22 * pow(toward, 32.0)) * (1.0 - 0.5 * up);
  col += uSunColor * 0.06 * pow(1.0 - up, 8.0);

  if (e > 0.0) {
    // Clouds on a flat layer: a direction meets it at d.xz / d.y; the small offset keeps the
    // projection finite at the horizon, where the layer's detail is faded out anyway.
    vec2 uv = d.xz / (e + 0.08) * 1.6;
    // The layer's coordinates bent by a slow noise of their own, so no edge follows the noise
    // lattice's rows (a sharp threshold of plain value noise draws straight, axis-aligned runs).
    uv += 1.2 * (vec2(fbm(uv * 1.1 + 23.0, 3), fbm(uv * 1.1 + 41.0, 3)) - 0.45);
    float n = fbm(uv + vec2(3.0, 7.0), 6);
    // Fair-weather cumulus: crisp edges (the fbm's threshold crossed over a narrow band), so
    // the sea mirrors them sharp and a wave's slope, which moves the mirrored direction, moves
    // an edge of strong contrast (docs/wake.md).
    float edge = 0.60 - 0.25 * uCloudCover;
    float cover = smoothstep(edge, edge + 0.06, n);
    float thick = smoothstep(edge, edge + 0.3, n) * fbm(uv * 2.1 + 11.0, 4);
    // Lit from the sun side, greyer underneath where the cloud is thick.
    vec3 cloudLit = mix(vec3(1.02, 1.0, 0.96), vec3(0.62, 0.65, 0.71), smoothstep(0.15, 0.45, thick));
    cloudLit += uSunColor * 0.35 * pow(toward, 6.0);
    float fade = smoothstep(0.0, 0.18, e);
    col = mix(col, cloudLit, cover * fade * 0.92);
  } else {
    // Below the horizon only the far sea reflects this, through wave normals: keep it the haze
    // colour at the horizon and darken slowly so the seam is invisible.
    col = mix(uHorizon, uHorizon * vec3(0.55, 0.65, 0.75), smoothstep(0.0, -0.35, e));
  }

  // The sun's disc (about 1.2° across, wider than the real 0.53° so it reads at low resolution).
  float disc = smoothstep(0.99989, 0.99995, sunCos);
  col = mix(col, uSunColor * 4.0, disc);
  return col;
}
