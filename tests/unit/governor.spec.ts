import { test, expect } from '@playwright/test';
import { FAST_MS, FrameGovernor, MIN_SCALE, MIN_TIME_SCALE, SLOW_MS, TIME_FAST_MS, TIME_SLOW_MS, WINDOW_MS } from '../../src/governor.ts';
import { STEP_SECONDS } from '../../src/loop.ts';

/** A loaded machine's frame, most of it the pixels': 230 ms at full scale, 55 at the floor. */
const PIXEL_BOUND = (s: number): number => 30 + 200 * s * s;

/**
 * Feeds `seconds` of frames of `ms` each (or of what `ms` says for the scale now: a frame whose
 * cost follows its pixels), `steps` steps a frame; returns the scales seen after each.
 */
function run(g: FrameGovernor, ms: number | ((scale: number) => number), seconds: number, steps = 1): { scale: number; time: number }[] {
  const seen = [];
  for (let t = 0; t < seconds * 1000; ) {
    const dt = typeof ms === 'number' ? ms : ms(g.scale);
    g.frame(dt, steps, STEP_SECONDS);
    seen.push({ scale: g.scale, time: g.timeScale });
    t += dt;
  }
  return seen;
}

test('frames that hold 30 fps give nothing up', () => {
  const g = new FrameGovernor();
  run(g, 1000 / 60, 10);
  run(g, (SLOW_MS + FAST_MS) / 2, 10);
  expect(g.scale).toBe(1);
  expect(g.timeScale).toBe(1);
  expect(g.reduced).toBe(false);
});

test('slow frames lower the render scale while each step pays, and no lower', () => {
  const g = new FrameGovernor();
  // 65 ms at full scale, 25 of them the pixels': each step down pays less, and below about
  // half the scale a step buys under 5 %.
  run(g, (s) => 40 + 25 * s * s, 20);
  expect(g.scale).toBeLessThan(0.7);
  expect(g.scale).toBeGreaterThan(MIN_SCALE);
  // Still faster than 20 fps: the simulation keeps its speed.
  expect(g.timeScale).toBe(1);
});

test('a frame that does not follow its pixels keeps its sharpness; below 20 fps the time gives', () => {
  const g = new FrameGovernor();
  const seen = run(g, 60, 30);
  expect(g.timeScale).toBe(MIN_TIME_SCALE);
  // It tries a smaller picture now and then (the load may change), and takes it back at once.
  const smaller = seen.filter((s) => s.scale < 1).length / seen.length;
  expect(smaller).toBeLessThan(0.25);
  expect(Math.min(...seen.map((s) => s.scale))).toBeGreaterThan(0.8);
});

test('between 20 and 30 fps only the render scale gives: the simulation keeps its own speed', () => {
  const g = new FrameGovernor();
  // 42 ms (24 fps) at full scale, pixel-bound: the scale comes down to 30 fps; the time stays.
  const seen = run(g, (s) => 10 + 32 * s * s, 20);
  // Mostly one step down (33 ms); now and then a try of full sharpness, taken back.
  expect(seen.filter((x) => x.scale < 1).length / seen.length).toBeGreaterThan(0.6);
  expect(seen.every((x) => x.time === 1)).toBe(true);
  // A frame of 24 fps that smaller pictures do not speed up: nothing is kept given up.
  const h = new FrameGovernor();
  run(h, (SLOW_MS + TIME_SLOW_MS) / 2, 10);
  expect(h.timeScale).toBe(1);
});

test('a slowed simulation takes its speed back above 25 fps, before any sharpness', () => {
  const g = new FrameGovernor();
  run(g, PIXEL_BOUND, 10, 3);
  expect(g.timeScale).toBe(MIN_TIME_SCALE);
  // 27 fps, whatever the scale: fast enough for the sim's speed; sharpness only by tries, and
  // only once the speed is back.
  const seen = run(g, (TIME_FAST_MS + SLOW_MS) / 2, 5);
  expect(g.timeScale).toBe(1);
  const sharper = seen.findIndex((x) => x.scale > MIN_SCALE);
  expect(sharper).toBeGreaterThan(0);
  expect(seen.slice(0, sharper + 1).every((x, i) => i < sharper || x.time === 1)).toBe(true);
});

test('far too slow frames give up both at once, within a second or two', () => {
  const g = new FrameGovernor();
  run(g, (s) => 20 + 150 * s * s, 1.5, 3);
  expect(g.scale).toBeLessThan(0.75);
  expect(g.timeScale).toBeLessThan(1);
});

test('the time scale steps down from the rate the simulation really ran at', () => {
  const g = new FrameGovernor();
  // Already at the scale's floor; 100 ms frames of 3 steps ran 0.5 of real time.
  run(g, 50, 3, 3);
  const before = g.timeScale;
  run(g, 100, WINDOW_MS / 1000 + 0.1, 3);
  expect(g.timeScale).toBeLessThanOrEqual(Math.min(before, 0.5));
});

test('fast frames take back the time scale first, then the render scale: full within 10 s', () => {
  const g = new FrameGovernor();
  run(g, PIXEL_BOUND, 10, 3);
  expect(g.scale).toBe(MIN_SCALE);
  expect(g.timeScale).toBe(MIN_TIME_SCALE);
  const seen = run(g, 1000 / 60, 10);
  const fullTime = seen.findIndex((s) => s.time === 1);
  expect(fullTime).toBeGreaterThan(0);
  expect(seen[fullTime - 1].scale).toBe(MIN_SCALE);
  expect(g.scale).toBe(1);
  expect(g.timeScale).toBe(1);
  const full = seen.findIndex((s) => s.scale === 1 && s.time === 1);
  expect(full * (1000 / 60), 'ms to full').toBeLessThan(5000);
});

test('one hitch, or a frame of seconds (a background tab), changes nothing', () => {
  const g = new FrameGovernor();
  run(g, 1000 / 60, 1);
  g.frame(8000, 0, STEP_SECONDS);
  g.frame(120, 1, STEP_SECONDS);
  run(g, 1000 / 60, 1);
  expect(g.scale).toBe(1);
  expect(g.timeScale).toBe(1);
  for (const bad of [Number.NaN, -5, 0, Infinity]) expect(g.frame(bad, 1, STEP_SECONDS)).toBe(false);
});
