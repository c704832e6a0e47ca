import { test, expect, expectReady } from './fixtures.ts';

// Pictures of the deep-water wake (issue 14), each a baseline that was looked at: chase and
// top-down views with the boat held at 3, 6 and 12 m/s (hull Froude numbers 0.46, 0.91 and 1.8
// for the 4.4 m waterline), and the view back from the helm seat at 12 m/s. 'low' quality at
// 480×270 (a 240×135 drawing buffer, 256² sim): small for software rendering, large enough to
// show the pattern, the trail and the spray. tests/browser/wake-physics.spec.ts measures what
// these show.

/** The throttle that holds `u` m/s (the drag balance of src/world/boat.ts's BOAT_TUNING). */
const holding = (u: number): number => (0.06 * u + 0.016 * u * u) / 3.2;

for (const speed of [3, 6, 12]) {
  test(`the wake at ${speed} m/s: chase and top-down${speed === 12 ? ', and from the helm looking back' : ''}`, async ({ page, open }) => {
    test.setTimeout(300_000);
    await page.setViewportSize({ width: 480, height: 270 });
    await open({ clock: 'manual', quality: 'low', hud: false, controls: false });
    await expectReady(page);
    // Long enough for the pattern to fill the view behind the boat: 100 m of track.
    await page.evaluate(([u, throttle]) => {
      const wf = window.wakefield!;
      wf.setBoat({ speedMps: u, throttle });
      wf.step(Math.round((100 / u) * 60));
    }, [speed, holding(speed)] as const);
    const shot = async (name: string, camera: Record<string, unknown>) => {
      await page.evaluate((c) => {
        const wf = window.wakefield!;
        wf.setCamera(c as never);
        wf.step(1);
      }, camera);
      await expect(page.locator('canvas')).toHaveScreenshot(name);
    };
    await shot(`wake-${speed}mps-chase.png`, { mode: 'chase', yawRad: 0.35, pitchRad: -0.3, distanceM: 14 });
    await shot(`wake-${speed}mps-top.png`, { mode: 'chase', yawRad: 0, pitchRad: -1.45, distanceM: 40 });
    if (speed === 12) await shot('wake-12mps-helm-back.png', { mode: 'first', yawRad: Math.PI - 0.25, pitchRad: -0.12 });
  });
}
