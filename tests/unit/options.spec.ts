import { test, expect } from '@playwright/test';
import { OptionError } from '../../src/errors.ts';
import { parseTextOptions, resolveOptions, QUALITY_PROFILES } from '../../src/options.ts';

test('defaults: realtime, chase, medium, sim size from quality', () => {
  const o = resolveOptions(undefined);
  expect(o).toMatchObject({ clock: 'realtime', camera: 'chase', quality: 'medium', simSize: 512, controls: true, hud: true, debug: 'none' });
  expect(resolveOptions({ quality: 'low' }).simSize).toBe(QUALITY_PROFILES.low.simSize);
  expect(resolveOptions({ quality: 'high' }).simSize).toBe(1024);
  expect(resolveOptions({ quality: 'low', simSize: 128 }).simSize).toBe(128);
});

test("quality 'auto' (the default) is 'medium', or 'low' on a software renderer, asked only when needed", () => {
  let asked = 0;
  const software = () => (asked++, true);
  expect(resolveOptions(undefined, software)).toMatchObject({ quality: 'low', simSize: 256 });
  expect(resolveOptions({ quality: 'auto', simSize: 128 }, software)).toMatchObject({ quality: 'low', simSize: 128 });
  expect(resolveOptions({ quality: 'auto' }, () => false)).toMatchObject({ quality: 'medium', simSize: 512 });
  expect(asked).toBe(2);
  // A quality given outright is kept, and the renderer is not probed.
  expect(resolveOptions({ quality: 'high' }, software).quality).toBe('high');
  expect(parseTextOptions([['quality', 'auto']])).toEqual({ quality: 'auto' });
  expect(asked).toBe(2);
  // A bad option is refused before anything is probed.
  expect(() => resolveOptions({ seed: -1 }, software)).toThrow(OptionError);
  expect(asked).toBe(2);
});

test('text options are typed: integers, booleans, enums', () => {
  const o = parseTextOptions(new URLSearchParams('clock=manual&seed=42&hud=false&controls&simSize=64&camera=first').entries());
  expect(o).toEqual({ clock: 'manual', seed: 42, hud: false, controls: true, simSize: 64, camera: 'first' });
  // Attribute names are case-insensitive in HTML.
  expect(parseTextOptions([['simsize', '96']])).toEqual({ simSize: 96 });
  // So are enumerated values given as text, spaces around them aside; in JavaScript they are exact.
  expect(parseTextOptions([['quality', 'Low'], ['camera', ' FIRST '], ['hud', 'False'], ['controls', ' TRUE'], ['debug', 'Surface-XZ']])).toEqual({ quality: 'low', camera: 'first', hud: false, controls: true, debug: 'surface-xz' });
  expect(optionError(() => resolveOptions({ quality: 'Low' as never })).message).toBe(`Option "quality" must be one of 'auto', 'low', 'medium', 'high' (got "Low").`);
  expect(optionError(() => parseTextOptions([['quality', 'lo w']])).message).toContain('(got "lo w")');
});

function optionError(fn: () => unknown): OptionError {
  try {
    fn();
  } catch (e) {
    expect(e).toBeInstanceOf(OptionError);
    return e as OptionError;
  }
  throw new Error('expected an OptionError');
}

test('an unknown option is named, with the known ones listed', () => {
  const e = optionError(() => resolveOptions({ qualty: 'low' } as never));
  expect(e.option).toBe('qualty');
  expect(e.message).toContain('Unknown option "qualty"');
  expect(e.message).toContain('quality');
  expect(optionError(() => parseTextOptions([['foo', '1']])).message).toContain('"foo"');
});

test('a malformed value names the option and the allowed values', () => {
  const q = optionError(() => resolveOptions({ quality: 'ultra' as never }));
  expect(q.message).toBe(`Option "quality" must be one of 'auto', 'low', 'medium', 'high' (got "ultra").`);
  const c = optionError(() => parseTextOptions([['clock', 'fast']]));
  expect(c.message).toContain(`'realtime', 'manual'`);
  for (const bad of ['abc', '-1', '1.5', '4294967296', '']) {
    expect(optionError(() => parseTextOptions([['seed', bad]])).option).toBe('seed');
  }
  for (const bad of ['8', '100', '4096', 'x']) {
    const e = optionError(() => parseTextOptions([['simSize', bad]]));
    expect(e.message).toContain('multiple of 16');
  }
  expect(optionError(() => parseTextOptions([['hud', 'yes']])).message).toContain('true or false');
  expect(optionError(() => resolveOptions({ seed: 1.5 })).option).toBe('seed');
  expect(optionError(() => resolveOptions({ model: '' })).option).toBe('model');
  expect(optionError(() => resolveOptions({ hud: 'false' as never })).option).toBe('hud');
});
