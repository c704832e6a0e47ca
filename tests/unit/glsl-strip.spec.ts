import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { test, expect } from '@playwright/test';
import { stripGlsl } from '../../scripts/glsl-strip.ts';

const dir = join(import.meta.dirname, '../../shaders');

test('comments and indentation go; every line stays on its line', () => {
  const src = ['#version 300 es', '// a comment', 'precision highp float;  ', '  float x = 1.0; // trailing', '#include "noise.glsl"', '', '\tvec2 y;'].join('\n');
  expect(stripGlsl(src)).toBe(['#version 300 es', '', 'precision highp float;', 'float x = 1.0;', '#include "noise.glsl"', '', 'vec2 y;'].join('\n'));
  // A preprocessor line is only trimmed: a path may hold what looks like a comment.
  expect(stripGlsl('  #include "a//b.glsl"')).toBe('#include "a//b.glsl"');
});

test('each shader keeps its line count and its code, token for token', () => {
  const files = readdirSync(dir).filter((f) => /\.(glsl|vert|frag)$/.test(f));
  expect(files.length).toBeGreaterThan(10);
  let before = 0, after = 0;
  for (const f of files) {
    const src = readFileSync(join(dir, f), 'utf8');
    const out = stripGlsl(src);
    expect(out.split('\n').length, f).toBe(src.split('\n').length);
    // No block comments to miss, and no code lost: the tokens outside comments are the same.
    expect(src.includes('/*'), f).toBe(false);
    expect(/\\\s*$/m.test(src), `${f} has a line continuation`).toBe(false);
    const tokens = (s: string) => s.split('\n').map((l) => l.replace(/\/\/.*$/, '')).join(' ').split(/\s+/).filter(Boolean);
    expect(tokens(out), f).toEqual(tokens(src));
    before += src.length;
    after += out.length;
  }
  expect(after).toBeLessThan(before * 0.7);
});
