// The example from docs/testing.md, exactly but for the import: a deterministic screenshot test
// against an embedded <wake-field>. Keep the two in step. Here `test` comes from the fixture, so
// the example is held to the same console, page and GL error checks as every other test.
import { test, expect } from './fixtures.ts';

test('a wake after two seconds at full throttle looks the same every run', async ({ page }) => {
  await page.goto('examples/csp.html'); // any page with <wake-field clock="manual" …>
  const field = page.locator('wake-field');
  // `load` fires when the first frame is drawn; wakefield is the element's instance.
  await field.evaluate((el) =>
    (el as HTMLElement & { wakefield: unknown }).wakefield
      ? (el as HTMLElement & { wakefield: { ready: Promise<void> } }).wakefield.ready
      : new Promise((resolve) => el.addEventListener('load', resolve, { once: true })),
  );
  await field.evaluate((el) => {
    const wf = (el as HTMLElement & { wakefield: import('../../src/index.ts').Wakefield }).wakefield;
    wf.setBoat({ x: 0, z: 0, headingRad: 0, throttle: 1 });
    wf.setCamera({ mode: 'chase', yawRad: 0.6, pitchRad: -0.35 });
    wf.step(120); // exactly 120 fixed 1/60 s steps, then one frame
  });
  await expect(field).toHaveScreenshot('wake-two-seconds.png', { maxDiffPixelRatio: 0.002 });
});
