#version 300 es
// Spray thrown off the bow at planing speed (src/render/spray.ts): droplets as points, each on
// a ballistic flight from the bow wave's first crest, with no state on the GPU or the CPU. A
// droplet's flight repeats with its own lifetime and phase; its launch point is on the bow's
// waterline where the bow was when it flew off (the boat's straight track back from now), its
// launch velocity part of the boat's own plus a throw outward and up that grows with speed.
precision highp float;
precision highp int;

uniform mat4 uViewProjRel;  // view-projection for positions relative to the eye
uniform vec3 uStemRel;      // the bow's stem at the waterline, relative to the eye (m)
uniform vec2 uFwd;          // the boat's heading as a unit vector in (x, z)
uniform float uSpeed;       // the boat's speed (m/s)
uniform float uStrength;    // 0 below planing speed, rising to 1
uniform float uTime;        // the sim's clock (s): the same picture for the same step
uniform vec2 uHull;         // half length, half beam (m)
uniform float uPixelsPerM;  // a droplet's size in pixels per metre, one metre from the eye

out float vShade;

uint mixBits(uint x) {
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  x *= 0x846ca68bu;
  x ^= x >> 16u;
  return x;
}
// Droplet i's k-th number (k < 16): each droplet its own sixteen, none shared with a neighbour.
float rand(uint i, uint k) { return float(mixBits(i * 16u + k + 0x9e3779b9u) >> 8u) / 16777216.0; }

void main() {
  uint id = uint(gl_VertexID);
  float life = 0.5 + 0.7 * rand(id, 0u);
  float age = mod(uTime + life * rand(id, 1u), life);
  float side = rand(id, 2u) < 0.5 ? -1.0 : 1.0;
  // Along the first divergent crest: from the stem to a third of the hull aft, widening to the beam.
  float along = rand(id, 3u);
  float aftM = along * 0.66 * uHull.x;
  vec2 stb = vec2(-uFwd.y, uFwd.x);  // starboard: (cos h, −sin h) for fwd (−sin h, −cos h)
  float outM = side * uHull.y * sqrt(along);
  // Thrown out and up, faster and higher the faster the boat; some droplets barely leave.
  float k = uStrength * uSpeed / 10.0;
  float throwOut = (1.0 + 2.5 * rand(id, 4u)) * k;
  float throwUp = (0.8 + 3.2 * rand(id, 5u) * rand(id, 12u)) * k;
  // Where the bow was at launch, then the flight: the droplet keeps half the boat's speed.
  vec2 launch = -uFwd * (aftM + uSpeed * age) + stb * outM;
  vec2 ground = launch + (0.5 * uSpeed * uFwd + side * throwOut * stb) * age;
  float y = throwUp * age - 4.9 * age * age;
  vec3 rel = uStemRel + vec3(ground.x, y, ground.y);
  vec4 clip = uViewProjRel * vec4(rel, 1.0);
  // Under the water, or with the boat too slow: no droplet (a point of size 0 off the screen).
  bool alive = y > 0.0 && k > 0.0;
  float sizeM = 0.05 * (1.0 - 0.6 * age / life) * (0.6 + 0.8 * rand(id, 6u));
  float px = sizeM * uPixelsPerM / max(clip.w, 0.1);
  gl_PointSize = alive ? clamp(px, 1.0, 8.0) : 0.0;
  gl_Position = alive ? clip : vec4(2.0, 2.0, 2.0, 1.0);
  vShade = 0.85 + 0.15 * rand(id, 7u);
}
