// The white water and the slick it leaves, in one channel of a surface texture (written by
// sim-surface.frag and far-surface.frag, read by sea.frag): the spray (0..1) where there is any,
// else minus the slick (−1..0), blended over the foam's last 5 % so the field has no step and
// filtering across the foam's edge stays right.
float packWhiteWater(float spray, float slick) {
  return spray - slick * (1.0 - smoothstep(0.0, 0.05, spray));
}

// The slick (0..1) of a packed value: under the foam it is whole.
float slickOf(float packed) {
  return clamp(-packed, 0.0, 1.0) + smoothstep(0.0, 0.05, packed);
}
