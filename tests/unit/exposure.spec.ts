import { test, expect } from '@playwright/test';
import { BASE_EXPOSURE, METER_ADAPTATION, METER_KEY, METER_RANGE, exposureFor, meterLuminance, skyLuminance, waterFresnel, type MeterSky } from '../../src/render/exposure.ts';
import { createView, updateView } from '../../src/world/camera.ts';
import { HAZE_M, WATER_COLOR } from '../../src/world/scene.ts';

// The camera's exposure metered for the scene in view (src/render/exposure.ts), in Node, on
// skies made here; the page's own sky is checked in the browser (sea.spec.ts).

/** A dome whose luminance is f(elevation sine) everywhere (grey: r = g = b). */
function dome(f: (y: number) => number, n = 48): MeterSky {
  const rgb = new Float32Array(3 * n * n);
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      // The inverse of the dome's projection (sky-dome.glsl's domeDirection).
      const qx = ((i + 0.5) / n) * 2 - 1, qz = ((j + 0.5) / n) * 2 - 1;
      const r2 = qx * qx + qz * qz;
      const v = f(Math.max((1 - r2) / (1 + r2), 0));
      rgb.fill(v, 3 * (j * n + i), 3 * (j * n + i) + 3);
    }
  }
  return { size: n, rgb };
}

const water = { color: WATER_COLOR, sunColor: [1, 0.9, 0.76], hazeM: HAZE_M };

function viewAt(pitchRad: number, mode: 'chase' | 'first' = 'chase', distanceM = 11) {
  const v = createView();
  updateView(v, { mode, yawRad: 0, pitchRad, distanceM }, 0, 0, 0, 16 / 9);
  return v;
}

test('Fresnel: 2 % straight down onto water (n = 1.333), all of it at grazing', () => {
  expect(waterFresnel(1)).toBeCloseTo(((1.333 - 1) / (1.333 + 1)) ** 2, 3);
  expect(waterFresnel(0.001)).toBeGreaterThan(0.98);
  // Rising all the way from the normal to the grazing ray.
  let last = 0;
  for (let c = 1; c > 0.01; c -= 0.01) {
    const f = waterFresnel(c);
    expect(f).toBeGreaterThanOrEqual(last);
    last = f;
  }
});

test('the dome look-up reads the sky at the elevation asked', () => {
  const sky = dome((y) => 0.2 + 0.6 * y);
  for (const e of [5, 20, 45, 70, 89]) {
    const y = Math.sin((e * Math.PI) / 180), h = Math.cos((e * Math.PI) / 180);
    expect(skyLuminance(sky, h * 0.6, y, h * 0.8)).toBeCloseTo(0.2 + 0.6 * y, 1);
  }
});

test('a view of the sky alone meters the sky; the exposure follows the key by the adaptation', () => {
  const L = 0.3;
  const sky = dome(() => L);
  // Looking up steeply: every metered ray sees the sky.
  expect(meterLuminance(viewAt(1.45), sky, water)).toBeCloseTo(L, 3);
  expect(exposureFor(METER_KEY)).toBeCloseTo(BASE_EXPOSURE, 10);
  expect(exposureFor(METER_KEY / 4)).toBeCloseTo(BASE_EXPOSURE * 4 ** METER_ADAPTATION, 10);
  expect(exposureFor(0)).toBeCloseTo(BASE_EXPOSURE * METER_RANGE[1], 10);
  expect(exposureFor(1e6)).toBeCloseTo(BASE_EXPOSURE * METER_RANGE[0], 10);
});

test('looking down onto the sea gives more exposure than the horizon, the more the steeper; the horizon view stays near the base', () => {
  // A sky bright at the horizon and deep blue overhead, as the page's (sky-color.glsl).
  const sky = dome((y) => 0.12 + 0.5 * (1 - y) ** 3);
  let last = 0;
  for (const pitch of [0.3, 0, -0.22, -0.5, -0.8, -1.1, -1.45]) {
    const e = exposureFor(meterLuminance(viewAt(pitch, 'chase', 40), sky, water));
    expect(e, `pitch ${pitch}`).toBeGreaterThanOrEqual(last);
    expect(e).toBeLessThanOrEqual(BASE_EXPOSURE * METER_RANGE[1] + 1e-9);
    last = e;
  }
  // Straight down only the water's own colour and 2 % of the zenith come back: dark.
  const down = meterLuminance(viewAt(-1.45, 'chase', 40), sky, water);
  expect(down).toBeLessThan(0.03);
  // The first-person view level with the horizon: half sky, half bright haze.
  const level = meterLuminance(viewAt(0, 'first'), sky, water);
  expect(level).toBeGreaterThan(0.1);
});

test("the sun's disc does not set the exposure", () => {
  const plain = dome(() => 0.3);
  const sunny = dome((y) => (y > 0.99 ? 40 : 0.3));
  const a = meterLuminance(viewAt(1.45), plain, water);
  const b = meterLuminance(viewAt(1.45), sunny, water);
  expect(b / a).toBeLessThan(1.3);
});
