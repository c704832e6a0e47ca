import type { View } from '../world/camera.ts';

/**
 * The camera's exposure, metered for what it sees (docs/wake.md, "Exposure"). One exposure for
 * every view suits a view with the horizon in it, where the bright sky fills part of the frame;
 * a view down onto the sea alone would then use the bottom third of the grey levels, where a
 * change of the light the water sends back (a wave's slope, its foam) moves the picture by few
 * of them. A camera, or an eye, sets its exposure from the scene in front of it. Here that is
 * done from a model of the scene without waves, wake or boat: the sky where a ray looks up, and
 * where it looks down still water (the sky mirrored by Fresnel's reflectance over the water's
 * own colour, fading into the haze toward the horizon), as sea.frag shades level water. So the
 * exposure depends only on the camera and the sky: it is the same with the wake and without
 * it, never pumps with the waves, and costs a few hundred multiplications a frame on the CPU,
 * no GPU pass or read-back.
 */

/** The exposure for the reference scene (a view with the horizon across its middle). */
export const BASE_EXPOSURE = 1.4;
/**
 * The log-average scene luminance (linear) at which the exposure is BASE_EXPOSURE: the default
 * chase view's under the page's sky (tests/browser/sea.spec.ts checks that view's exposure).
 */
export const METER_KEY = 0.194;
/**
 * How far the exposure follows the scene: exposure ∝ (KEY / L)^ADAPTATION. A camera's averaging
 * meter follows fully (1); half keeps a view onto dark water darker than one with the bright sky
 * in it, as the eye sees it, while its tones move up out of the bottom of the range.
 */
export const METER_ADAPTATION = 0.5;
/** The exposure stays within these factors of BASE_EXPOSURE. */
export const METER_RANGE = [0.5, 2.5] as const;
/** Rays across and up the view that are metered (at the centres of a grid over the frame). */
export const METER_GRID = [16, 9] as const;
/** A ray's luminance counts at most this much (linear): the sun's disc is not a scene's brightness. */
const METER_CLAMP = 1.5;

/** The sky's linear radiance over its upper hemisphere, in the dome's projection (sky-dome.glsl). */
export interface MeterSky {
  /** Texels a side. */
  readonly size: number;
  /** RGB triples, row by row (v up the rows, as the texture's). */
  readonly rgb: Float32Array;
}

/** What flat water sends back besides the sky it mirrors (sea.ts gives sea.frag the same). */
export interface MeterWater {
  /** The water's own colour (linear). */
  readonly color: ArrayLike<number>;
  readonly sunColor: ArrayLike<number>;
  /** Distance over which the haze reaches 1 − 1/e (m). */
  readonly hazeM: number;
}

const lum = (r: number, g: number, b: number): number => 0.2126 * r + 0.7152 * g + 0.0722 * b;

/** The sky's luminance in unit direction (x, y, z), y ≥ 0, bilinear in the dome. */
export function skyLuminance(sky: MeterSky, x: number, y: number, z: number): number {
  const n = sky.size;
  const k = 0.5 / (1 + Math.max(y, 0));
  const u = (x * k + 0.5) * n - 0.5, v = (z * k + 0.5) * n - 0.5;
  const i0 = Math.max(0, Math.min(n - 1, Math.floor(u))), j0 = Math.max(0, Math.min(n - 1, Math.floor(v)));
  const i1 = Math.min(n - 1, i0 + 1), j1 = Math.min(n - 1, j0 + 1);
  const fu = Math.max(0, Math.min(1, u - i0)), fv = Math.max(0, Math.min(1, v - j0));
  const a = texelLuminance(sky, i0, j0) + (texelLuminance(sky, i1, j0) - texelLuminance(sky, i0, j0)) * fu;
  const b = texelLuminance(sky, i0, j1) + (texelLuminance(sky, i1, j1) - texelLuminance(sky, i0, j1)) * fu;
  return a + (b - a) * fv;
}

function texelLuminance(sky: MeterSky, i: number, j: number): number {
  const p = 3 * (j * sky.size + i);
  return lum(sky.rgb[p]!, sky.rgb[p + 1]!, sky.rgb[p + 2]!);
}

/** Fresnel's reflectance of unpolarised light on water (n = 1.333) at cos θ from the normal, as sea.frag. */
export function waterFresnel(cosV: number): number {
  const c = Math.min(Math.max(cosV, 1e-4), 1);
  const g = Math.sqrt(0.7769 + c * c);
  const fa = (g - c) / (g + c);
  const fb = (c * (g + c) - 1) / (c * (g - c) + 1);
  return 0.5 * fa * fa * (1 + fb * fb);
}

/** The log-average luminance of the scene the view sees, without waves, wake or boat. */
export function meterLuminance(view: View, sky: MeterSky, water: MeterWater): number {
  const m = view.view, pr = view.proj;
  const eyeY = Math.max(view.eye[1]!, 0.05);
  // Flat water's own light: lit by sky and sun as sea.frag's body term on level water.
  const c = water.color, s = water.sunColor;
  const body = lum(c[0]! * (0.6 + 0.4 * s[0]!), c[1]! * (0.6 + 0.4 * s[1]!), c[2]! * (0.6 + 0.4 * s[2]!));
  const [nx, ny] = METER_GRID;
  let sum = 0;
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const ax = ((2 * (i + 0.5)) / nx - 1) / pr[0]!, ay = ((2 * (j + 0.5)) / ny - 1) / pr[5]!;
      // The camera's right, up and back in world space are the view matrix's rows.
      let x = ax * m[0]! + ay * m[1]! - m[2]!, y = ax * m[4]! + ay * m[5]! - m[6]!, z = ax * m[8]! + ay * m[9]! - m[10]!;
      const len = Math.hypot(x, y, z);
      x /= len;
      y /= len;
      z /= len;
      let L: number;
      if (y >= 0) {
        L = skyLuminance(sky, x, y, z);
      } else {
        const f = waterFresnel(-y);
        const mirrored = skyLuminance(sky, x, -y, z);
        const dist = eyeY / -y;
        const haze = 1 - Math.exp(-dist / water.hazeM);
        L = body + (mirrored - body) * f;
        // The haze takes the sky's colour just above the horizon this way (sea.vert's
        // normalize(pos − eye with its y put at 0.002 of the distance)).
        const hl = Math.hypot(x, 0.002, z);
        L += (skyLuminance(sky, x / hl, 0.002 / hl, z / hl) - L) * haze;
      }
      sum += Math.log(1e-4 + Math.min(L, METER_CLAMP));
    }
  }
  return Math.exp(sum / (nx * ny));
}

/** The exposure for a scene of log-average luminance L. */
export function exposureFor(L: number): number {
  const gain = Math.pow(METER_KEY / Math.max(L, 1e-6), METER_ADAPTATION);
  return BASE_EXPOSURE * Math.min(Math.max(gain, METER_RANGE[0]), METER_RANGE[1]);
}
