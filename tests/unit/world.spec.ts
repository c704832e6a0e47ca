import { test, expect } from '@playwright/test';
import { BUOYANCY, Buoyancy, PROBE_POINTS } from '../../src/world/buoyancy.ts';
import { createBoatPose, World, type WaterSampler } from '../../src/world/world.ts';
import { createInputState } from '../../src/input/input-state.ts';
import { WindSea } from '../../src/sea/wind-sea.ts';
import { DEFAULT_HULL } from '../../src/sim/hull.ts';
import { GRAVITY_MPS2 } from '../../src/math/physics.ts';
import { CpuWater, steps } from '../cpu-water.ts';
import { holdThrottle } from '../wake-physics-plan.ts';

// The world (boat, cameras, how they step) and the boat's ride on the water, in Node: the
// buoyancy against a rigid body's response, and the page's own World stepped on the CPU wind
// sea and the sim's CPU twin, as the page steps it (move, the water's step, ride).

const DT = 1 / 60;
const DEG = 180 / Math.PI;

const sd = (a: number[]): number => {
  const m = a.reduce((s, v) => s + v, 0) / a.length;
  return Math.sqrt(a.reduce((s, v) => s + (v - m) ** 2, 0) / a.length);
};

/** Heights under the buoyancy's points from a function of (forward, starboard) in the boat's frame. */
function under(b: Buoyancy, h: (f: number, s: number) => number): Float64Array {
  const out = new Float64Array(PROBE_POINTS);
  for (let i = 0; i < PROBE_POINTS; i++) out[i] = h(b.forward[i]!, b.starboard[i]!);
  return out;
}

test.describe('buoyancy', () => {
  test('the points cover the hull\'s waterplane, their weights sum to one', () => {
    const b = new Buoyancy(DEFAULT_HULL);
    expect(b.weight.reduce((a, w) => a + w, 0)).toBeCloseTo(1, 12);
    for (let i = 0; i < PROBE_POINTS; i++) {
      expect(Math.abs(b.forward[i]!)).toBeLessThan(DEFAULT_HULL.halfLengthM);
      expect(Math.abs(b.starboard[i]!)).toBeLessThan(DEFAULT_HULL.halfBeamM);
    }
  });

  test('a level rise: heave settles on it, ringing at the natural period with its damping', () => {
    const b = new Buoyancy(DEFAULT_HULL);
    const level = under(b, () => 0);
    b.step(level, DT);
    const rise = under(b, () => 0.2);
    const heave: number[] = [];
    for (let k = 0; k < steps(12); k++) {
      b.step(rise, DT);
      heave.push(b.heaveM);
    }
    expect(heave.at(-1)!).toBeCloseTo(0.2, 4);
    expect(b.pitchRad).toBeCloseTo(0, 9);
    expect(b.rollRad).toBeCloseTo(0, 9);
    // The damped period 2π/(ω·√(1 − ζ²)) between the first two upward crossings of the level.
    const ups: number[] = [];
    for (let k = 1; k < heave.length; k++) if (heave[k - 1]! < 0.2 && heave[k]! >= 0.2) ups.push(k * DT);
    const { heavePeriodS: T, heaveDamping: z } = BUOYANCY;
    const want = T / Math.sqrt(1 - z * z);
    console.log(`heave: overshoot ${(Math.max(...heave) - 0.2).toFixed(4)} m; damped period ${(ups[1]! - ups[0]!).toFixed(3)} s against ${want.toFixed(3)} s`);
    expect(Math.abs(ups[1]! - ups[0]! - want) / want).toBeLessThan(0.05);
    // An underdamped spring overshoots; with ζ = 0.35 by about e^(−πζ/√(1−ζ²)) of the step.
    expect(Math.max(...heave) - 0.2).toBeGreaterThan(0.2 * Math.exp((-Math.PI * z) / Math.sqrt(1 - z * z)) * 0.5);
  });

  test('a slope: bow up where the water is higher forward, starboard down where it is lower to starboard', () => {
    const b = new Buoyancy(DEFAULT_HULL);
    const slope = 0.05;
    const ahead = under(b, (f) => slope * f);
    for (let k = 0; k < steps(15); k++) b.step(ahead, DT);
    expect(b.pitchRad).toBeCloseTo(Math.atan(slope), 4);
    expect(b.rollRad).toBeCloseTo(0, 6);
    b.reset();
    const port = under(b, (_f, s) => -slope * s);
    for (let k = 0; k < steps(20); k++) b.step(port, DT);
    expect(b.rollRad).toBeCloseTo(Math.atan(slope), 3);
  });

  test('a boat shorter than the waves rides them; waves shorter than the hull mostly cancel', () => {
    const ride = (lambdaM: number): number => {
      const b = new Buoyancy(DEFAULT_HULL);
      const k = (2 * Math.PI) / lambdaM, w = Math.sqrt(GRAVITY_MPS2 * k);
      const heave: number[] = [], surf: number[] = [];
      for (let n = 0; n < steps(60); n++) {
        const t = n * DT;
        b.step(under(b, (f) => 0.1 * Math.cos(k * f - w * t)), DT);
        if (t > 20) {
          heave.push(b.heaveM);
          surf.push(0.1 * Math.cos(-w * t));
        }
      }
      return sd(heave) / sd(surf);
    };
    const long = ride(40), short = [ride(1.5), ride(2)];
    console.log(`heave over surface σ: 40 m waves ×${long.toFixed(2)}, 1.5 and 2 m waves ×${short.map((r) => r.toFixed(2)).join(', ×')}`);
    expect(Math.abs(long - 1)).toBeLessThan(0.25);
    // Waves of half the hull's length or less. Not those about 1 m long: the stations lie about
    // 1 m apart, so such waves are sampled in one phase at all of them and read as a level.
    for (const r of short) expect(r).toBeLessThan(0.3);
  });
});

test.describe('the world', () => {
  test('pose(alpha) is the boat between its last two steps; a teleport is not interpolated', () => {
    const w = new World();
    const input = createInputState();
    w.setBoat({ speedMps: 10, throttle: 0.5 });
    w.move(input, DT);
    w.ride(DT);
    const pose = createBoatPose();
    w.pose(0, pose);
    expect(pose.x).toBeCloseTo(w.prev.x, 12);
    expect(pose.z).toBeCloseTo(w.prev.z, 12);
    w.pose(1, pose);
    expect(pose.z).toBeCloseTo(w.boat.z, 12);
    w.pose(0.5, pose);
    expect(pose.z).toBeCloseTo(0.5 * (w.prev.z + w.boat.z), 12);
    w.setBoat({ x: 100, z: -50 });
    w.pose(0, pose);
    expect([pose.x, pose.z]).toEqual([100, -50]);
  });

  test('the chase camera trails a turn and catches up: the heading it follows eases toward the boat\'s', () => {
    const w = new World();
    const input = createInputState();
    w.setBoat({ speedMps: 8, throttle: holdThrottle(8), rudder: -1 });
    const pose = createBoatPose();
    let lag = 0;
    for (let k = 0; k < steps(2); k++) {
      w.move(input, DT);
      w.ride(DT);
      lag = Math.max(lag, Math.abs(w.boat.headingRad - w.pose(1, pose)));
    }
    w.setBoat({ rudder: 0 });
    for (let k = 0; k < steps(3); k++) {
      w.move(input, DT);
      w.ride(DT);
    }
    const follow = w.pose(1, pose);
    console.log(`chase camera: largest lag in the turn ${(lag * DEG).toFixed(1)}°, 3 s after it ${(Math.abs(w.boat.headingRad - follow) * DEG).toFixed(3)}°`);
    expect(lag).toBeGreaterThan(0.05);
    expect(Math.abs(w.boat.headingRad - follow)).toBeLessThan(0.01);
  });

  test('wind 10, boat at rest: heave follows the surface (σ within 40 %), pitch and roll move (σ > 0.5°)', () => {
    const sea = new WindSea({ windMps: 10, windFromDeg: 225, seed: 5, geoWavelengthM: 8 });
    const w = new World();
    const input = createInputState();
    let t = 0;
    const water: WaterSampler = {
      heights(xs, zs, n, out) {
        sea.update(t);
        for (let i = 0; i < n; i++) out[i] = sea.heightAt(xs[i]!, zs[i]!);
      },
    };
    // Beam on to the wind (from 225°: the waves run toward 45°), so it rolls as well as pitches.
    w.setBoat({ headingRad: Math.PI / 4 });
    const heave: number[] = [], surf: number[] = [], pitch: number[] = [], roll: number[] = [];
    for (let k = 0; k < 300 + 3600; k++) {
      t += DT;
      w.move(input, DT);
      w.ride(DT, water);
      if (k >= 300 && k % 6 === 5) {
        heave.push(w.boat.heaveM);
        pitch.push(w.boat.pitchRad);
        roll.push(w.boat.rollRad);
        surf.push(sea.heightAt(w.boat.x, w.boat.z));
      }
    }
    console.log(`wind 10 at rest: σ heave ${sd(heave).toFixed(3)} m, σ surface ${sd(surf).toFixed(3)} m (×${(sd(heave) / sd(surf)).toFixed(2)}); σ pitch ${(sd(pitch) * DEG).toFixed(2)}°, σ roll ${(sd(roll) * DEG).toFixed(2)}°`);
    expect(Math.abs(sd(heave) / sd(surf) - 1)).toBeLessThan(0.4);
    expect(sd(pitch) * DEG).toBeGreaterThan(0.5);
    expect(sd(roll) * DEG).toBeGreaterThan(0.5);
  });

  test('wind 0, 8 m/s: after a full circle the boat runs into its own wake and its pitch shows it (> 1° peak to peak within 3 s)', () => {
    // The page at 'low': the dispersive sim at 256², stepped between the world's two halves.
    const w = new World();
    const water = new CpuWater('dispersive', 256, { boat: w.boat, whiteWater: false });
    const input = createInputState();
    const wake: WaterSampler = {
      heights(xs, zs, n, out) {
        for (let i = 0; i < n; i++) out[i] = water.heightAt(xs[i]!, zs[i]!);
      },
    };
    const step = (): void => {
      w.move(input, DT);
      water.water(w.prev.x, w.prev.z, w.prev.headingRad);
      w.ride(DT, wake);
    };
    const U = 8;
    w.setBoat({ speedMps: U, throttle: holdThrottle(U) });
    for (let k = 0; k < 240; k++) step();
    // Full left rudder until the heading has come round once.
    w.setBoat({ rudder: -1 });
    let turned = 0, prev = w.boat.headingRad, n = 0;
    while (turned < 2 * Math.PI - 0.15 && n < 3000) {
      step();
      n++;
      let d = w.boat.headingRad - prev;
      if (d > Math.PI) d -= 2 * Math.PI;
      if (d < -Math.PI) d += 2 * Math.PI;
      turned += Math.abs(d);
      prev = w.boat.headingRad;
    }
    w.setBoat({ rudder: 0 });
    const pitch: number[] = [];
    for (let k = 0; k < 360; k++) {
      step();
      pitch.push(w.boat.pitchRad);
    }
    // The largest peak-to-peak change within any 3 s window.
    let best = 0;
    for (let a = 0; a < pitch.length; a++) {
      const win = pitch.slice(a, a + 180);
      best = Math.max(best, Math.max(...win) - Math.min(...win));
    }
    console.log(`own wake at 8 m/s: the turn took ${(n / 60).toFixed(1)} s; largest pitch change within 3 s after it ${(best * DEG).toFixed(2)}° (speed ${w.boat.speedMps.toFixed(2)} m/s)`);
    expect(best * DEG).toBeGreaterThan(1);
  });
});
