// The sky dome: the upper hemisphere of the sky in one 2-D texture, by stereographic projection
// from the nadir (zenith at the centre, the horizon on the circle of radius 1, finest there,
// where grazing reflections look). The sea reflects the sky through it: a 2-D tap costs about a
// third of a cube-map tap in software rendering (docs/performance.md).
vec2 domeUv(vec3 d) {
  return d.xz / (1.0 + d.y) * 0.5 + 0.5;
}

// The inverse, for baking: the direction texel uv shows (below the horizon outside the circle).
vec3 domeDirection(vec2 uv) {
  vec2 q = uv * 2.0 - 1.0;
  float r2 = dot(q, q);
  return vec3(2.0 * q.x, 1.0 - r2, 2.0 * q.y) / (1.0 + r2);
}
