import { test, expect } from '@playwright/test';
import { FixedStepClock, MAX_FRAME_SECONDS, STEP_SECONDS } from '../../src/loop.ts';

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
  expect(c.advance(30)).toBe(Math.floor(MAX_FRAME_SECONDS / STEP_SECONDS + 1e-6));
  expect(c.advance(Number.NaN)).toBe(0);
  expect(c.advance(-5)).toBe(0);
});

test('30 Hz frames give two steps each', () => {
  const c = new FixedStepClock();
  const counts = Array.from({ length: 10 }, () => c.advance(1 / 30));
  expect(counts.every((n) => n === 2)).toBe(true);
});
