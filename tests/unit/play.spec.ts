import { test, expect } from '@playwright/test';
import { EngineModel, engineTarget, firingHz, IDLE_RPM, MAX_RPM } from '../../src/audio/engine.ts';
import { deadZone, PAD_DEAD_ZONE } from '../../src/input/gamepad.ts';
import { createInputState } from '../../src/input/input-state.ts';
import { OptionError } from '../../src/errors.ts';
import { parseTextOptions, resolveOptions } from '../../src/options.ts';
import { Boat } from '../../src/world/boat.ts';
import { Camera } from '../../src/world/camera.ts';
import { applyInput, createDriveState, DRIVE } from '../../src/world/drive.ts';

test("sound: 'off' unless asked, 'on' or 'off' only, named when wrong", () => {
  expect(resolveOptions(undefined).sound).toBe('off');
  expect(resolveOptions({ sound: 'on' }).sound).toBe('on');
  expect(parseTextOptions([['sound', 'off']])).toEqual({ sound: 'off' });
  expect(() => parseTextOptions([['sound', 'loud']])).toThrow(OptionError);
  expect(() => parseTextOptions([['sound', 'loud']])).toThrow(`Option "sound" must be one of 'on', 'off' (got "loud").`);
});

test('the dead zone: 0 inside it, rescaled to reach ±1 at full tilt', () => {
  expect(deadZone(0, PAD_DEAD_ZONE)).toBe(0);
  expect(deadZone(PAD_DEAD_ZONE * 0.99, PAD_DEAD_ZONE)).toBe(0);
  expect(deadZone(-PAD_DEAD_ZONE, PAD_DEAD_ZONE)).toBe(0);
  expect(deadZone(1, PAD_DEAD_ZONE)).toBe(1);
  expect(deadZone(-1, PAD_DEAD_ZONE)).toBe(-1);
  expect(deadZone(Number.NaN, PAD_DEAD_ZONE)).toBe(0);
  expect(deadZone(0.5 + PAD_DEAD_ZONE / 2, PAD_DEAD_ZONE)).toBeCloseTo(0.5, 12);
});

test('a full pull and a full tilt drive exactly as the keys held', () => {
  const drive = (set: (s: ReturnType<typeof createInputState>) => void) => {
    const boat = new Boat();
    const camera = new Camera();
    const d = createDriveState();
    const input = createInputState();
    set(input);
    for (let i = 0; i < 120; i++) {
      applyInput(input, boat, camera, d, 1 / 60);
      boat.step(1 / 60);
    }
    return boat.public();
  };
  const keys = drive((s) => ((s.throttleUp = true), (s.left = true)));
  const pad = drive((s) => ((s.padThrottle = 1), (s.padRudder = -1)));
  expect(pad).toEqual(keys);
  // Half a pull moves the lever at half the rate; a stick half over asks for half a rudder.
  const half = drive((s) => ((s.padThrottle = 0.5), (s.padRudder = 0.5)));
  expect(half.throttle).toBeCloseTo(0.5 * DRIVE.throttleRate * 2, 10);
  expect(half.rudder).toBe(0.5);
});

test('the engine: idle to full revolutions with throttle, held down by load until the hull is moving; slaps only on a landing', () => {
  expect(engineTarget(0, 0)).toEqual({ rpm: IDLE_RPM, load: 0 });
  expect(engineTarget(1, 12.3).rpm).toBeCloseTo(MAX_RPM, 6);
  expect(engineTarget(1, 0).rpm).toBeLessThan(engineTarget(1, 12.3).rpm);
  expect(engineTarget(1, 0).load).toBe(1);
  expect(firingHz(MAX_RPM) / firingHz(IDLE_RPM)).toBeGreaterThan(2.5);
  const e = new EngineModel();
  let slaps = 0;
  // Falling at 1 m/s for 0.3 s, then stopped on the water.
  for (let i = 0; i < 120; i++) {
    const t = i / 60;
    const h = t < 0.5 ? 0.3 : t < 0.8 ? 0.3 - (t - 0.5) : 0;
    if (e.step(0.5, 5, h, 0, 1 / 60).slap > 0) slaps++;
  }
  expect(slaps).toBe(1);
});
