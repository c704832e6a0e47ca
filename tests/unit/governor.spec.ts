import { test, expect } from '@playwright/test';
import { FAST_MS, FrameGovernor, MIN_SCALE, MIN_TIME_SCALE, SLOW_MS, TIME_FAST_MS, TIME_SLOW_MS, WINDOW_MS } from '../../src/governor.ts';
import { STEP_SECONDS } from '../../src/loop.ts';

/** Feeds `seconds` of frames of `ms` each, `steps` steps a frame; returns the scales seen after each. */
function run(g: FrameGovernor, ms: number, seconds: number, steps = 1): { scale: number; time: number }[] {
  const seen = [];
  for (let t = 0; t < seconds * 1000; t += ms) {
    g.frame(ms, steps, STEP_SECONDS);
    seen.push({ scale: g.scale, time: g.timeScale });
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

test('slow frames lower the render scale first, then the time scale, to their floors and no further', () => {
  const g = new FrameGovernor();
  // 17 fps: slower than 20, not yet twice too slow.
  const seen = run(g, (TIME_SLOW_MS + 2 * SLOW_MS) / 2, 20);
  const firstTime = seen.findIndex((s) => s.time < 1);
  expect(firstTime).toBeGreaterThan(0);
  expect(seen[firstTime - 1].scale).toBe(MIN_SCALE);
  expect(g.scale).toBe(MIN_SCALE);
  expect(g.timeScale).toBe(MIN_TIME_SCALE);
  expect(g.reduced).toBe(true);
  expect(Math.min(...seen.map((s) => s.scale))).toBe(MIN_SCALE);
});

test('between 20 and 30 fps only the render scale gives: the simulation keeps its own speed', () => {
  const g = new FrameGovernor();
  run(g, (SLOW_MS + TIME_SLOW_MS) / 2, 20);
  expect(g.scale).toBe(MIN_SCALE);
  expect(g.timeScale).toBe(1);
});

test('a slowed simulation takes its speed back above 25 fps, before any sharpness', () => {
  const g = new FrameGovernor();
  run(g, 200, 10, 3);
  expect(g.timeScale).toBe(MIN_TIME_SCALE);
  // 27 fps: fast enough for the sim's speed, not for the render scale.
  run(g, (TIME_FAST_MS + SLOW_MS) / 2, 5);
  expect(g.timeScale).toBe(1);
  expect(g.scale).toBe(MIN_SCALE);
});

test('far too slow frames give up both at once, within a second or two', () => {
  const g = new FrameGovernor();
  run(g, 150, 1.5, 3);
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
  run(g, 200, 10, 3);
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
