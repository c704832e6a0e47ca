import { test, expect } from '@playwright/test';
import * as W from '../wake-analysis.ts';
import { cauchyPoissonField, fft2 } from '../deep-water-reference.ts';
import { PLAN, dispersiveReference, measureCalmAhead, measureDispersion, measureKelvin, measureTransverse } from '../wake-physics-plan.ts';
import { DEFAULT_HULL } from '../../src/sim/hull.ts';

// The measurements of tests/wake-analysis.ts on fields with a known answer: first synthetic
// ones built from the answer, then exact linear deep-water solutions (tests/deep-water-reference.ts)
// measured with the browser tests' own settings (tests/wake-physics-plan.ts).

const { PI, sin, cos, tan, exp, hypot } = Math;
const RAD = PI / 180;

/** A size² field of cellSizeM cells with texel (0, 0) at (originX, originZ), h (and v) from world (x, z). */
function field(size: number, cellSizeM: number, originX: number, originZ: number, h: (x: number, z: number) => number, v?: (x: number, z: number) => number): W.WaterField {
  const height = new Float32Array(size * size), velocity = new Float32Array(size * size);
  for (let j = 0; j < size; j++) {
    for (let i = 0; i < size; i++) {
      const x = originX + i * cellSizeM, z = originZ + j * cellSizeM;
      height[j * size + i] = h(x, z);
      if (v) velocity[j * size + i] = v(x, z);
    }
  }
  return { size, cellSizeM, originX, originZ, height, velocity };
}

/** A field given in the boat's frame: h(d, y) of d behind the reference point `apexAheadM` ahead of the boat, y to starboard. */
function boatField(boat: W.Pose, apexAheadM: number, h: (d: number, y: number) => number, size = 400): W.WaterField {
  const dx = 0.5;
  return field(size, dx, boat.x - (size / 2) * dx, boat.z - (size / 2) * dx, (x, z) => {
    const b = W.worldToBoat(boat, x, z);
    return h(apexAheadM - b.alongM, b.lateralM);
  });
}

test.describe('the boat frame and sampling', () => {
  test('forward and starboard follow src/world/boat.ts: heading 0 runs along −z with starboard +x', () => {
    expect(W.forwardOf(0)[0]).toBeCloseTo(0, 12);
    expect(W.forwardOf(0)[1]).toBe(-1);
    expect(W.starboardOf(0)).toEqual([1, -0]);
    // A left turn (positive heading) swings the bow toward −x.
    const f = W.forwardOf(PI / 2), s = W.starboardOf(PI / 2);
    expect(f[0]).toBeCloseTo(-1, 12);
    expect(s[1]).toBeCloseTo(-1, 12);
    const boat = { x: 3, z: -7, headingRad: 0.8 };
    const p = W.boatToWorld(boat, 12, -5);
    const back = W.worldToBoat(boat, p.x, p.z);
    expect(back.alongM).toBeCloseTo(12, 10);
    expect(back.lateralM).toBeCloseTo(-5, 10);
  });

  test('sampleHeight is bilinear between centres, NaN off the domain and inside the margin', () => {
    const f = field(16, 0.5, -4, 2, (x, z) => 2 * x - 3 * z + 1);
    expect(W.sampleHeight(f, -4, 2)).toBeCloseTo(2 * -4 - 3 * 2 + 1, 5);
    expect(W.sampleHeight(f, -1.3, 4.9)).toBeCloseTo(2 * -1.3 - 3 * 4.9 + 1, 4);
    // The last centre is at originX + 15·0.5 = 3.5.
    expect(W.sampleHeight(f, 3.5, 9.5)).toBeCloseTo(2 * 3.5 - 3 * 9.5 + 1, 4);
    expect(W.sampleHeight(f, 3.51, 5)).toBeNaN();
    expect(W.sampleHeight(f, -4.01, 5)).toBeNaN();
    expect(W.sampleHeight(f, -3.2, 5, 1)).toBeNaN();
    expect(W.sampleHeight(f, -2.9, 5, 1)).not.toBeNaN();
  });

  test('zeroCrossings: linear interpolation, and hysteresis keeps a flat stretch from counting', () => {
    const xs = [0, 1, 2, 3, 4, 5, 6, 7];
    expect(W.zeroCrossings(xs, [1, 1, -1, -1, 3, 3, -1, -1], 0.1)).toEqual([1.5, 3.25, 5.75]);
    // Wiggles of ±0.01 around zero between a crest and a trough make one crossing, not five.
    const ys = [1, 0.01, -0.01, 0.01, -0.01, 0.01, -1];
    expect(W.zeroCrossings([0, 1, 2, 3, 4, 5, 6], ys, 0.05)).toHaveLength(1);
    expect(W.zeroCrossings([0, 1, 2, 3, 4, 5, 6], ys, 0)).toHaveLength(5);
  });

  test('theilSenSlope ignores outliers and near pairs', () => {
    const xs = Array.from({ length: 40 }, (_, k) => k);
    const ys = xs.map((x) => 2 + 0.35 * x);
    ys[7] = 40;
    ys[30] = -5;
    expect(W.theilSenSlope(xs, ys, 10)).toBeCloseTo(0.35, 6);
  });
});

test.describe('largestAmplitudeAngle', () => {
  // A V of crests along two ridges: Gaussian across each ridge (width 1 m), oscillating along the track.
  const ridge = (d: number, y: number, starDeg: number, portDeg: number, lambda = 4): number => {
    if (d <= 0) return 0;
    const across = exp(-((y - tan(starDeg * RAD) * d) ** 2) / 2) + exp(-((y + tan(portDeg * RAD) * d) ** 2) / 2);
    return (0.1 / Math.sqrt(d)) * across * cos((2 * PI * d) / lambda);
  };

  test('finds a known V angle, at any heading', () => {
    for (const headingRad of [0, 0.6, -2.5]) {
      const boat = { x: 20, z: -35, headingRad };
      const f = boatField(boat, 0, (d, y) => ridge(d, y, W.KELVIN_DEG, W.KELVIN_DEG));
      const r = W.largestAmplitudeAngle(f, boat, { fromM: 10, toM: 60, windowM: 4 });
      expect(r.angleDeg).toBeGreaterThan(W.KELVIN_DEG - 0.5);
      expect(r.angleDeg).toBeLessThan(W.KELVIN_DEG + 0.5);
      expect(Math.abs(r.medianDeg - W.KELVIN_DEG)).toBeLessThan(0.6);
    }
  });

  test('tells starboard from port, and the fitted angle does not depend on where d starts', () => {
    const boat = { x: 0, z: 0, headingRad: 1.1 };
    // The V's apex 3 m ahead of the boat's position, measured from the position: the ridge is then
    // offset, the slope is not; the median of atan(offset/d) is biased by the 3 m.
    const f = boatField(boat, 3, (d, y) => ridge(d, y, 25, 15));
    const r = W.largestAmplitudeAngle(f, boat, { fromM: 10, toM: 60, windowM: 4, apexAheadM: 0 });
    expect(Math.abs(r.starboardDeg - 25)).toBeLessThan(0.6);
    expect(Math.abs(r.portDeg - 15)).toBeLessThan(0.6);
    expect(Math.abs(r.angleDeg - 20)).toBeLessThan(0.5);
    expect(r.medianDeg).toBeGreaterThan(20.5);
  });

  test('a weaker ridge further out is not the largest amplitude', () => {
    const boat = { x: 0, z: 0, headingRad: 0 };
    const f = boatField(boat, 0, (d, y) => ridge(d, y, 12, 12) + 0.4 * ridge(d, y, 35, 35));
    const r = W.largestAmplitudeAngle(f, boat, { fromM: 10, toM: 60, windowM: 4 });
    expect(Math.abs(r.angleDeg - 12)).toBeLessThan(0.5);
  });
});

test.describe('wedgeEdgeAngle', () => {
  test('the edge of a sharp wedge, with ripples under the threshold outside it', () => {
    const boat = { x: 5, z: 5, headingRad: -0.4 };
    const f = boatField(boat, 0, (d, y) => {
      const inside = d > 0 && Math.abs(y) <= tan(21 * RAD) * d ? 0.2 * cos(d) * cos(y) : 0;
      return inside + 0.005 * sin(3 * d + 2 * y); // 2.5 % of the peak everywhere
    });
    const r = W.wedgeEdgeAngle(f, boat, { fromM: 20, toM: 60 });
    // Read bilinearly, a sharp edge blurs by up to a cell (0.5 m): 1.2° at 20 m.
    expect(r.edgeDeg).toBeGreaterThan(20.5);
    expect(r.edgeDeg).toBeLessThan(Math.atan(tan(21 * RAD) + 0.5 / 20) / RAD);
    expect(r.peakM).toBeGreaterThan(0.19);
    expect(Math.abs(r.fitDeg - 21)).toBeLessThan(0.7);
    // A 10 % blob at 30°, 40 m behind, is disturbed water outside the wedge.
    const g = boatField(boat, 0, (d, y) => {
      const inside = d > 0 && Math.abs(y) <= tan(21 * RAD) * d ? 0.2 * cos(d) : 0;
      return inside + 0.02 * exp(-((d - 40) ** 2 + (y + tan(30 * RAD) * 40) ** 2));
    });
    const s = W.wedgeEdgeAngle(g, boat, { fromM: 20, toM: 60 });
    expect(Math.abs(s.edgeDeg - 30)).toBeLessThan(1);
    expect(s.portDeg).toBeCloseTo(s.edgeDeg, 6);
    expect(s.starboardDeg).toBeLessThan(Math.atan(tan(21 * RAD) + 0.5 / 20) / RAD);
    expect(s.atM).toBeCloseTo(40, 0);
  });
});

test.describe('crestSpacingAlongTrack', () => {
  test('the wavelength of a sinusoid on the track, over a trend and a decay', () => {
    const boat = { x: -10, z: 30, headingRad: 2.2 };
    const lambda = 7.3;
    const f = boatField(boat, -2, (d, y) => (d > 0 ? 0.05 + 0.002 * d + (0.1 / Math.sqrt(d + 1)) * cos((2 * PI * d) / lambda + 0.7) * exp(-y * y / 50) : 0));
    const r = W.crestSpacingAlongTrack(f, boat, { fromM: 5, toM: 60, apexAheadM: -2 });
    expect(Math.abs(r.spacingM / lambda - 1)).toBeLessThan(0.01);
    expect(Math.abs(r.meanSpacingM / lambda - 1)).toBeLessThan(0.01);
    expect(Math.abs(r.crestSpacingM / lambda - 1)).toBeLessThan(0.01);
    expect(r.crests.length).toBeGreaterThanOrEqual(6);
  });

  test('the band-pass finds long waves under short ones three times their height', () => {
    const boat = { x: 0, z: 0, headingRad: 0 };
    const lambda = 16;
    const f = boatField(boat, 0, (d) => (d > 0 ? 0.01 * cos((2 * PI * d) / lambda) + 0.03 * cos((2 * PI * d) / 4.1) + 0.02 * exp(-d / 40) : 0));
    const plain = W.crestSpacingAlongTrack(f, boat, { fromM: 10, toM: 10 + 4 * lambda });
    expect(plain.spacingM / lambda).toBeLessThan(0.5);
    const r = W.crestSpacingAlongTrack(f, boat, { fromM: 10, toM: 10 + 4 * lambda, lowPassM: lambda / 6, highPassM: lambda / 2 });
    expect(Math.abs(r.spacingM / lambda - 1)).toBeLessThan(0.02);
  });
});

test.describe('energyIn', () => {
  test('sums (v² + g·h²) over the cells of a boat-frame box', () => {
    const boat = { x: 0, z: 0, headingRad: 0 };
    // h = 0.1 m and v = 0.2 m/s ahead of the boat (−z), calm behind.
    const f = field(256, 0.5, -64, -64, (_x, z) => (z < 0 ? 0.1 : 0), (_x, z) => (z < 0 ? 0.2 : 0));
    const ahead = W.energyIn(f, boat, { alongFromM: 20, alongToM: 60, halfWidthM: 20 });
    // 81 × 81 cell centres lie in the 40 m × 40 m box (its edges on centres).
    expect(ahead.cells).toBe(81 * 81);
    expect(ahead.potential).toBeCloseTo(W.G * 0.01 * 0.25 * 81 * 81, 3);
    expect(ahead.kinetic).toBeCloseTo(0.04 * 0.25 * 81 * 81, 3);
    expect(ahead.energy).toBeCloseTo(ahead.potential + ahead.kinetic, 9);
    const behind = W.energyIn(f, boat, { alongFromM: -40, alongToM: -10, halfWidthM: 20 });
    expect(behind.energy).toBe(0);
    expect(behind.cells).toBe(61 * 81);
    // Turned by 90° the bow points along −x: the box ahead lies on x < 0.
    const g = field(256, 0.5, -64, -64, (x) => (x < 0 ? 0.1 : 0));
    const turned = W.energyIn(g, { x: 0, z: 0, headingRad: PI / 2 }, { alongFromM: 20, alongToM: 60, halfWidthM: 20 });
    expect(turned.potential).toBeCloseTo(W.G * 0.01 * 0.25 * 81 * 81, 3);
  });
});

test.describe('rings', () => {
  test('radialProfile averages around a centre off the grid', () => {
    const c = { x: 1.3, z: -0.7 };
    const f = field(200, 0.5, -50, -50, (x, z) => 0.01 * hypot(x - c.x, z - c.z));
    const p = W.radialProfile(f, c.x, c.z, 30);
    for (let k = 0; k < p.r.length; k += 7) expect(p.h[k]).toBeCloseTo(0.01 * p.r[k], 5);
    expect(p.count.reduce((a, b) => a + b, 0)).toBeGreaterThan(PI * 29.5 * 29.5 * 4);
  });

  test('ringWavelengthAt: a uniform ring and the Cauchy–Poisson chirp cos(g t²/4r)', () => {
    const c = { x: 0.25, z: 0.25 };
    const uniform = field(256, 0.5, -64, -64, (x, z) => 0.02 * cos((2 * PI * hypot(x - c.x, z - c.z)) / 6.5));
    for (const r of [10, 25, 40]) expect(W.ringWavelengthAt(uniform, c, r).wavelengthM).toBeCloseTo(6.5, 1);
    const t = 9;
    const chirp = field(400, 0.5, -100, -100, (x, z) => {
      const r = hypot(x - c.x, z - c.z);
      return r > 1 ? (0.01 * cos((W.G * t * t) / (4 * r))) / r : 0;
    });
    for (const lambda of [2, 4, 8, 14, 20]) {
      const r = W.cauchyPoissonRadius(lambda, t);
      const m = W.ringWavelengthAt(chirp, c, r);
      expect(Math.abs(m.rM - r)).toBeLessThan(lambda);
      // Placed at the geometric mean of its span's ends, a full wave of cos(A/r) is exact.
      expect(Math.abs(m.wavelengthM / W.cauchyPoissonWavelength(m.rM, t) - 1)).toBeLessThan(0.03);
      // Placed at the arithmetic mean it would read short by about (λ/2r)²: some 13 % for the 20 m wave.
      const k = m.crossings.findIndex((_, q) => q > 0 && Math.abs(Math.sqrt(m.crossings[q - 1] * m.crossings[q + 1]) - m.rM) < 1e-9);
      const mid = 0.5 * (m.crossings[k - 1] + m.crossings[k + 1]);
      if (lambda === 20) expect(m.wavelengthM / W.cauchyPoissonWavelength(mid, t) - 1).toBeLessThan(-0.08);
    }
  });

  test('ringPeak finds a single ring', () => {
    const f = field(256, 0.5, -64, -64, (x, z) => -0.03 * exp(-((hypot(x, z) - 21.6) ** 2) / 2));
    const p = W.ringPeak(W.radialProfile(f, 0, 0, 50));
    expect(p.rM).toBeCloseTo(21.6, 0);
    expect(p.heightM).toBeCloseTo(-0.03, 3);
    // A crest at 21.6 m with a trough behind it: ringDispersion's crest, and its front where the
    // crest has fallen to 5 % of the peak, √(2 ln 20) ≈ 2.45 m further out.
    const g = field(256, 0.5, -64, -64, (x, z) => 0.03 * exp(-((hypot(x, z) - 21.6) ** 2) / 2) - 0.04 * exp(-((hypot(x, z) - 18) ** 2) / 2));
    const d = W.ringDispersion(g, { x: 0, z: 0 }, 6, { minLambdaM: 2, maxLambdaM: 20, maxRM: 50 });
    expect(d.peak.heightM).toBeCloseTo(-0.04, 3);
    expect(d.crest.rM).toBeCloseTo(21.6, 0);
    expect(Math.abs(d.frontM - (21.6 + Math.sqrt(2 * Math.log(0.03 / (0.05 * 0.04)))))).toBeLessThan(0.3);
  });
});

// ---------------------------------------------------------------------------------------------
// Exact linear deep water, measured as the browser tests measure the sim: whether the thresholds
// of tests/wake-physics-plan.ts are what the right physics gives on a grid of 0.5 m cells.

test.describe('the exact deep-water references', () => {
  test('the FFT: a forward and inverse 2-D transform give the field back', () => {
    const n = 32;
    const re = new Float64Array(n * n).map((_, k) => sin(k * 0.37) + (k % 5));
    const im = new Float64Array(n * n);
    const orig = re.slice();
    fft2(re, im, n);
    // The mean is bin 0.
    expect(re[0] / (n * n)).toBeCloseTo(orig.reduce((a, b) => a + b, 0) / (n * n), 10);
    fft2(re, im, n, true);
    for (let k = 0; k < n * n; k++) expect(re[k]).toBeCloseTo(orig[k], 9);
  });

  test('Cauchy–Poisson: the exact rings keep λ = 8πr²/(g t²) within the test\'s 15 % from 2 to 20 m', () => {
    const d = PLAN.dispersion;
    const seen: number[] = [];
    for (const t of d.times) {
      const f = cauchyPoissonField({ size: 512, cellSizeM: 0.5, amplitudeM: d.amplitudeM, sigmaM: d.sigmaM, tS: t, ci: 256, cj: 256 });
      const m = measureDispersion(f, { x: 0, z: 0 }, t);
      console.log(`t = ${t} s: ${m.spans.map((s) => `λ ${s.expectedM.toFixed(1)} m at r ${s.rM.toFixed(1)} m: ×${s.ratio.toFixed(3)}`).join(', ')}`);
      expect(m.spans.length).toBeGreaterThanOrEqual(3);
      for (const s of m.spans) expect(Math.abs(s.ratio - 1)).toBeLessThan(d.tolerance / 3);
      seen.push(...m.spans.map((s) => s.expectedM));
    }
    expect(Math.min(...seen)).toBeLessThan(2.5);
    expect(Math.max(...seen)).toBeGreaterThan(15);
    // A wider hump (σ = 0.75 m) cannot make the 2 m waves by 8 s: they come out 15 % long.
    const wide = measureDispersion(cauchyPoissonField({ size: 512, cellSizeM: 0.5, amplitudeM: 0.05, sigmaM: 0.75, tS: 8, ci: 256, cj: 256 }), { x: 0, z: 0 }, 8);
    expect(Math.max(...wide.spans.map((s) => s.ratio))).toBeGreaterThan(1.12);
  });

  // The steady wake of the hull forced as the dispersive step forces it (tests/wake-physics-plan.ts,
  // dispersiveReference), in a 512 m square, the boat 100 m from its edge ahead: once per speed.
  const wakes = new Map<number, { field: W.WaterField; boat: W.Pose }>();
  const wake = (U: number) => {
    if (!wakes.has(U)) wakes.set(U, dispersiveReference(U, DEFAULT_HULL));
    return wakes.get(U)!;
  };
  const L = DEFAULT_HULL.halfLengthM;

  test('steady wakes: transverse crests 2πU²/g apart at 3, 4 and 5 m/s, within 2 %', () => {
    test.setTimeout(60_000);
    for (const U of PLAN.transverse.speeds) {
      const { field: f, boat } = wake(U);
      const t = measureTransverse(f, boat, U, L, 0);
      console.log(`${U} m/s: crests every ${t.spacingM.toFixed(2)} m, 2πU²/g = ${t.expectedM.toFixed(2)} m (×${t.ratio.toFixed(3)}; ${t.crossings.length} crossings)`);
      expect(Math.abs(t.ratio - 1)).toBeLessThan(0.02);
    }
  });

  test('steady wakes: calm ahead from 2 to 12 m/s; at 1 m/s the grid holds no wake (λ = 0.64 m is under two cells)', () => {
    test.setTimeout(60_000);
    for (const U of [...PLAN.calmAhead.speeds]) {
      const { field: f, boat } = wake(U);
      const c = measureCalmAhead(f, boat);
      console.log(`${U} m/s: energy ahead / behind ${c.ratio.toExponential(2)} (behind ${c.behind.energy.toExponential(2)} m⁴/s²)`);
      if (U >= 2) expect(c.ratio).toBeLessThan(PLAN.calmAhead.maxRatio);
      // At 1 m/s the water 10–40 m behind is as calm as ahead: nothing to compare.
      else expect(c.ratio).toBeGreaterThan(0.1);
    }
  });

  test('steady wakes: the angle of largest amplitude is Kelvin\'s at 3 m/s and falls with speed; the edge near the bow reaches past 22°, its slope does not', () => {
    test.setTimeout(60_000);
    const angle = new Map<number, number>();
    const edge = new Map<number, number>();
    for (const U of [2, 3, 6, 9, 12]) {
      const { field: f, boat } = wake(U);
      const k = measureKelvin(f, boat, U, L, 0);
      angle.set(U, k.angle.angleDeg);
      edge.set(U, k.wedge.edgeDeg);
      console.log(
        `${U} m/s: largest amplitude at ${k.angle.angleDeg.toFixed(1)}° (median ${k.angle.medianDeg.toFixed(1)}°), 5 % edge at ${k.wedge.edgeDeg.toFixed(1)}° ` +
          `(${k.wedge.atM.toFixed(0)} m behind the bow; 90th percentile ${k.wedge.p90Deg.toFixed(1)}°), its slope ${k.wedge.fitDeg.toFixed(1)}°`,
      );
      // The slope of the edge, whatever the apex: within the plan's 22° at every speed.
      expect(k.wedge.fitDeg, `the edge's slope at ${U} m/s`).toBeLessThanOrEqual(PLAN.wedge.maxDeg);
    }
    // The browser test's figures, which theory meets: Kelvin's angle ± 2° at 3 m/s (Fr 0.46),
    // smaller at 9 m/s and smaller again at 12.
    expect(Math.abs(angle.get(3)! - W.KELVIN_DEG)).toBeLessThan(PLAN.kelvin.toleranceDeg);
    expect(angle.get(9)!).toBeLessThan(angle.get(3)!);
    expect(angle.get(12)!).toBeLessThan(angle.get(9)!);
    // At 2 m/s the largest waves are 2 to 3 cells long, which the step damps: 17.4° (2026-12-16).
    expect(Math.abs(angle.get(2)! - W.KELVIN_DEG)).toBeLessThan(3);
    // What exact theory does not give, recorded so that a failure there is read as physics: seen
    // from the bow, the 5 % edge reaches past 22° from 3 to 6 m/s this near the hull (Kelvin's edge
    // is a caustic with an Airy tail, blurred over a wavelength or more, and the hull is 1.7 m
    // wide); only from about 12 m/s is it inside.
    expect(edge.get(3)!).toBeGreaterThan(PLAN.wedge.maxDeg);
    expect(edge.get(6)!).toBeGreaterThan(PLAN.wedge.maxDeg);
    expect(edge.get(12)!).toBeLessThan(PLAN.wedge.maxDeg);
  });

  test('compareWakes: a field matches itself, a boat moved by a cell matches itself, and half a wavelength apart the pattern reverses', () => {
    test.setTimeout(60_000);
    const { field: f, boat } = wake(6);
    const region = { alongFromM: L - PLAN.wedge.match.toM, alongToM: L - PLAN.wedge.match.fromM, halfWidthM: PLAN.wedge.match.halfWidthM };
    const self = W.compareWakes(f, boat, f, boat, region);
    expect(self.correlation).toBeCloseTo(1, 9);
    expect(self.relativeRms).toBe(0);
    // The same field moved one cell back, with its boat: sampled in the boat's frame, the same.
    const n = f.size, dx = f.cellSizeM;
    const moved = { ...f, originZ: f.originZ + dx };
    const m = W.compareWakes(moved, { ...boat, z: boat.z + dx }, f, boat, region);
    expect(m.correlation).toBeCloseTo(1, 9);
    // The boat put half a transverse wavelength (11.5 m at 6 m/s) ahead of where it is: the
    // transverse crests land on troughs.
    const half = W.transverseWavelength(6) / 2;
    const off = W.compareWakes(f, { ...boat, z: boat.z - half }, f, boat, { ...region, halfWidthM: 2 });
    console.log(`self ${self.correlation}, moved ${m.correlation.toFixed(6)}, half a wavelength on the track ${off.correlation.toFixed(3)} (rms ×${off.relativeRms.toFixed(2)}); ${n}² cells`);
    expect(off.correlation).toBeLessThan(-0.3);
    expect(off.relativeRms).toBeGreaterThan(1.2);
  });
});
