import { test, expect } from '@playwright/test';
import { FixedStepClock, MAX_STEPS_PER_FRAME, MAX_TIMESTAMP_LAG_MS, frameTimeMs } from '../../src/loop.ts';

test('60 Hz frames give one step each', () => {
  const c = new FixedStepClock();
  let steps = 0;
  for (let i = 0; i < 600; i++) steps += c.advance(1 / 60);
  expect(steps).toBe(600);
});

test('144 Hz frames give 60 steps a second and alpha between them', () => {
  const c = new FixedStepClock();
  let steps = 0;
  const alphas: number[] = [];
  for (let i = 0; i < 144; i++) {
    steps += c.advance(1 / 144);
    alphas.push(c.alpha);
  }
  expect(steps).toBeGreaterThanOrEqual(59);
  expect(steps).toBeLessThanOrEqual(60);
  expect(Math.min(...alphas)).toBeGreaterThanOrEqual(0);
  expect(Math.max(...alphas)).toBeLessThanOrEqual(1);
  expect(new Set(alphas.map((a) => a.toFixed(2))).size).toBeGreaterThan(3);
});

test('a long pause (background tab) is clamped, not replayed', () => {
  const c = new FixedStepClock();
  expect(c.advance(30)).toBe(MAX_STEPS_PER_FRAME);
  expect(c.slowed).toBe(true);
  expect(c.advance(Number.NaN)).toBe(0);
  expect(c.advance(-5)).toBe(0);
});

test('30 Hz frames give two steps each', () => {
  const c = new FixedStepClock();
  const counts = Array.from({ length: 10 }, () => c.advance(1 / 30));
  expect(counts.every((n) => n === 2)).toBe(true);
});

test('slow frames run at most MAX_STEPS_PER_FRAME steps and owe nothing: no spiral', () => {
  const c = new FixedStepClock();
  // 8 fps, as a busy machine gave: each frame would owe 7.5 steps, and more the next.
  const counts = Array.from({ length: 20 }, () => c.advance(1 / 8));
  expect(counts.every((n) => n === MAX_STEPS_PER_FRAME)).toBe(true);
  expect(c.slowed).toBe(true);
  expect(c.alpha).toBe(0);
  // When the machine frees up, 60 Hz frames are one step each again at once, not a catch-up;
  // `slowed` says so for a second more, then clears.
  const after = Array.from({ length: 30 }, () => c.advance(1 / 60));
  expect(after.every((n) => n === 1)).toBe(true);
  expect(c.slowed).toBe(true);
  for (let i = 0; i < 35; i++) c.advance(1 / 60);
  expect(c.slowed).toBe(false);
  expect(c.lastSteps).toBe(1);
});

test('20 Hz frames, at the cap, keep real time', () => {
  const c = new FixedStepClock();
  let steps = 0;
  for (let i = 0; i < 40; i++) steps += c.advance(1 / 20);
  expect(steps).toBeGreaterThanOrEqual(119);
  expect(steps).toBeLessThanOrEqual(120);
  expect(c.slowed).toBe(false);
});

test('a frame is counted at its rAF timestamp, or at the wall clock where the timestamp lags it', () => {
  // Timestamps a frame behind (every frame starts a little before its callback runs): kept.
  expect(frameTimeMs(1000, 1004)).toBe(1000);
  expect(frameTimeMs(1000, 1050)).toBe(1000);
  expect(frameTimeMs(1000, 1000 + MAX_TIMESTAMP_LAG_MS)).toBe(1000);
  // Seconds behind (Chromium with its frame-rate limit lifted): the wall clock, less the lag allowed.
  expect(frameTimeMs(1000, 13420)).toBe(13420 - MAX_TIMESTAMP_LAG_MS);
  // 24 fps frames whose timestamps barely move still give the simulation its real time.
  const clock = new FixedStepClock();
  let last = -1;
  let steps = 0;
  for (let i = 0; i < 240; i++) {
    const t = frameTimeMs(5000 + i * 0.1, 5000 + i * (1000 / 24));
    if (last >= 0) steps += clock.advance((t - last) / 1000);
    last = t;
  }
  // 239 intervals of 1/24 s: 9.96 s of real time, less the second of lag allowed before the
  // wall clock takes over: 537 steps of 1/60 s (under the cap of 3 a frame); the timestamps
  // alone gave 1.
  expect(steps).toBeGreaterThanOrEqual(530);
});
