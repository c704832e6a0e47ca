import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { test, expect } from '@playwright/test';

// Every browser test goes through tests/browser/fixtures.ts, whose teardown fails a test on any
// console, page or GL error: a spec that took `test` from '@playwright/test' would skip it.
const dir = join(import.meta.dirname, '..', 'browser');
const specs = readdirSync(dir).filter((f) => f.endsWith('.spec.ts'));

test('every browser spec takes test and expect from the fixture, and only types from @playwright/test', () => {
  expect(specs.length).toBeGreaterThan(5);
  const wrong = specs.flatMap((f) => {
    const src = readFileSync(join(dir, f), 'utf8');
    const fromFixture = /^import\s*\{[^}]*\btest\b[^}]*\}\s*from\s*'\.\/fixtures\.ts';/m.test(src);
    const valueFromPlaywright = /^import\s+(?!type\b)[^;]*from\s*'@playwright\/test';/m.test(src);
    return [...(fromFixture ? [] : [`${f}: does not import test from ./fixtures.ts`]), ...(valueFromPlaywright ? [`${f}: imports a value from @playwright/test`] : [])];
  });
  expect(wrong).toEqual([]);
});
