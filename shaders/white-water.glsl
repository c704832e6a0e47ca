// The white water. The foam and the slick it leaves share one channel of a surface texture
// (written by sim-surface.frag and far-surface.frag, read by sea.frag): the spray (0..1) where
// there is any, else minus the slick (−1..0), blended over the foam's last 5 % so the field has
// no step and filtering across the foam's edge stays right.
float packWhiteWater(float spray, float slick) {
  return spray - slick * (1.0 - smoothstep(0.0, 0.05, spray));
}

// The slick (0..1) of a packed value: under the foam it is whole.
float slickOf(float packed) {
  return clamp(-packed, 0.0, 1.0) + smoothstep(0.0, 0.05, packed);
}

// The light white water sends back (linear): its albedo under the sun, `diffuse` being how
// squarely its surface meets the sun (N·L, 1 for a droplet's lit side), plus a quarter of the
// sky's light `sky`. The sea's foam and the spray's droplets are both lit so.
vec3 whiteWaterLight(float diffuse, vec3 sunColor, vec3 sky) {
  return vec3(0.82, 0.86, 0.9) * (0.45 + 0.55 * diffuse) * sunColor + 0.25 * sky;
}
