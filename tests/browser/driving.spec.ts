import { test, expect, expectReady } from './fixtures.ts';

// Real input events (Playwright keyboard, mouse and touch); the manual clock advances the
// fixed steps that read the input state.

// The page these tests drive: the wave mode is not what they test, and the springs' first frame
// costs a fraction of the dispersive step's under the software renderer (docs/testing.md).
const INPUT_PAGE = { clock: 'manual', quality: 'low', simSize: 128, waves: 'springs' } as const;

const boat = (page: import('@playwright/test').Page) => page.evaluate(() => window.wakefield!.boat);
const step = (page: import('@playwright/test').Page, n: number) => page.evaluate((n) => window.wakefield!.step(n), n);

test.describe('driving', () => {
  test.beforeEach(async ({ page, open }) => {
    await open(INPUT_PAGE);
    await expectReady(page);
    await page.locator('canvas').focus();
  });

  test('holding W moves the boat forward and leaves a wake', async ({ page }) => {
    await page.keyboard.down('KeyW');
    await step(page, 240);
    await page.keyboard.up('KeyW');
    await step(page, 60);
    const b = await boat(page);
    expect(b.throttle).toBeGreaterThan(0.9);
    expect(b.speedMps).toBeGreaterThan(5);
    expect(b.z).toBeLessThan(-15); // heading 0 is −z
    expect(Math.abs(b.x)).toBeLessThan(0.01);
    const wake = await page.evaluate(() => {
      const w = window.wakefield!.readWater();
      return Math.max(...Array.from(w.height, Math.abs));
    });
    expect(wake).toBeGreaterThan(0.02);
    await expect(page.locator('.wf-hud')).toContainText('kn');
    await expect(page.locator('.wf-hud')).toContainText('throttle  100%');
  });

  test('A turns left (heading grows), D turns right, the rudder centres on release', async ({ page }) => {
    await page.keyboard.down('ArrowUp');
    await step(page, 180);
    await page.keyboard.up('ArrowUp');
    const h0 = (await boat(page)).headingRad;
    await page.keyboard.down('KeyA');
    await step(page, 60);
    await page.keyboard.up('KeyA');
    const h1 = (await boat(page)).headingRad;
    expect(h1 - h0).toBeGreaterThan(0.2);
    await step(page, 30);
    expect((await boat(page)).rudder).toBe(0);
    const h2 = (await boat(page)).headingRad;
    await page.keyboard.down('KeyD');
    await step(page, 60);
    await page.keyboard.up('KeyD');
    expect((await boat(page)).headingRad - h2).toBeLessThan(-0.2);
  });

  test('no turning on the spot at rest, and Space cuts the throttle', async ({ page }) => {
    await page.keyboard.down('KeyD');
    await step(page, 120);
    expect((await boat(page)).headingRad).toBe(0);
    await page.keyboard.up('KeyD');
    await page.keyboard.down('KeyW');
    await step(page, 60);
    await page.keyboard.up('KeyW');
    expect((await boat(page)).throttle).toBeGreaterThan(0.5);
    await page.keyboard.press('Space');
    await step(page, 1);
    expect((await boat(page)).throttle).toBe(0);
  });

  test('C switches the camera and the picture changes', async ({ page }) => {
    await step(page, 1);
    const before = await page.locator('canvas').screenshot();
    expect((await page.evaluate(() => window.wakefield!.camera)).mode).toBe('chase');
    await page.keyboard.press('KeyC');
    await step(page, 1);
    expect((await page.evaluate(() => window.wakefield!.camera)).mode).toBe('first');
    const after = await page.locator('canvas').screenshot();
    expect(after.equals(before)).toBe(false);
    await expect(page.locator('.wf-hud')).toContainText('first person');
  });

  test('a drag changes the camera yaw; the chase orbit eases back when released', async ({ page }) => {
    const box = (await page.locator('canvas').boundingBox())!;
    await page.mouse.move(box.x + 100, box.y + 100);
    await page.mouse.down();
    await page.mouse.move(box.x + 180, box.y + 110, { steps: 4 });
    await step(page, 1);
    const during = await page.evaluate(() => window.wakefield!.camera);
    expect(during.yawRad).toBeCloseTo(-80 * 0.005, 3); // right looks right (yaw is positive left)
    expect(during.pitchRad).toBeLessThan(-0.22);
    await page.mouse.up();
    await step(page, 300);
    expect(Math.abs((await page.evaluate(() => window.wakefield!.camera)).yawRad)).toBeLessThan(0.05);
  });

  test('the wheel sets the chase distance within limits', async ({ page }) => {
    const box = (await page.locator('canvas').boundingBox())!;
    await page.mouse.move(box.x + 50, box.y + 50);
    await page.mouse.wheel(0, 4000);
    await step(page, 1);
    expect((await page.evaluate(() => window.wakefield!.camera)).distanceM).toBe(40);
    await page.mouse.wheel(0, -8000);
    await step(page, 1);
    expect((await page.evaluate(() => window.wakefield!.camera)).distanceM).toBe(5);
  });

  test('H shows the help overlay listing the controls', async ({ page }) => {
    await expect(page.locator('.wf-help')).toBeHidden();
    await page.keyboard.press('KeyH');
    await step(page, 1);
    await expect(page.locator('.wf-help')).toBeVisible();
    for (const k of ['W / ↑', 'A / ←', 'Space', 'C', 'Wheel', 'Touch']) await expect(page.locator('.wf-help')).toContainText(k);
  });

  test('the help sits beside the read-out where there is room, under it on a narrow screen', async ({ page }, testInfo) => {
    const boxes = async () => ({ hud: (await page.locator('.wf-hud').boundingBox())!, help: (await page.locator('.wf-help').boundingBox())! });
    await page.setViewportSize({ width: 1000, height: 560 });
    await page.keyboard.press('KeyH');
    await step(page, 1);
    const wide = await boxes();
    // Beside the read-out, under the page's own buttons (settings, mute) in the top right.
    const pageButtons = (await page.locator('.wf-page-buttons').boundingBox())!;
    expect(wide.help.y).toBe(pageButtons.y + pageButtons.height + 8);
    expect(wide.help.y).toBeLessThan(wide.hud.y + wide.hud.height);
    expect(wide.help.x).toBeGreaterThan(wide.hud.x + wide.hud.width);
    await page.keyboard.press('KeyH');
    await page.setViewportSize({ width: 390, height: 740 });
    await page.keyboard.press('KeyH');
    await step(page, 1);
    const narrow = await boxes();
    expect(narrow.help.y).toBeGreaterThanOrEqual(narrow.hud.y + narrow.hud.height);
    expect(narrow.help.x + narrow.help.width).toBeLessThanOrEqual(390);
    await page.screenshot({ path: testInfo.outputPath('help-narrow.png') });
  });

  test('keys typed into a text field of the page do not move the boat', async ({ page }) => {
    await page.evaluate(() => {
      const input = document.createElement('input');
      input.id = 'host-field';
      document.body.append(input);
    });
    await page.locator('#host-field').focus();
    await page.keyboard.type('wwwwaaaassssdddd c h');
    await page.keyboard.down('KeyW');
    await step(page, 60);
    await page.keyboard.up('KeyW');
    const b = await boat(page);
    expect(b.throttle).toBe(0);
    expect(b.z).toBe(0);
    expect((await page.evaluate(() => window.wakefield!.camera)).mode).toBe('chase');
    expect(await page.locator('#host-field').inputValue()).toContain('wwww');
  });

  test('no on-screen touch controls with a mouse', async ({ page }) => {
    await page.mouse.click(60, 60);
    await step(page, 1);
    await expect(page.locator('.wf-touch')).toHaveCount(0);
    await expect(page.locator('.wf-touch-camera, .wf-touch-help')).toHaveCount(0);
    await expect(page.locator('.wf-hud')).toContainText('H: help');
  });
});

test.describe('touch', () => {
  test.use({ hasTouch: true, isMobile: true, viewport: { width: 400, height: 300 } });

  test('on-screen throttle and rudder drive the boat; a drag looks around', async ({ page, open }) => {
    await open(INPUT_PAGE);
    await expectReady(page);
    await expect(page.locator('.wf-touch')).toHaveCount(1);
    const tracks = page.locator('.wf-touch > div');
    const lever = (await tracks.nth(0).boundingBox())!;
    const pad = (await tracks.nth(1).boundingBox())!;
    // Touch emulation through CDP: push the lever to the top, hold the pad to the left.
    const cdp = await page.context().newCDPSession(page);
    const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', points: { x: number; y: number; id: number }[]) =>
      cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map((p) => ({ x: p.x, y: p.y, id: p.id })) });
    await touch('touchStart', [{ x: lever.x + lever.width / 2, y: lever.y + lever.height - 10, id: 1 }]);
    await touch('touchMove', [{ x: lever.x + lever.width / 2, y: lever.y + 4, id: 1 }]);
    await touch('touchEnd', []);
    await step(page, 120);
    const b1 = await page.evaluate(() => window.wakefield!.boat);
    expect(b1.throttle).toBeGreaterThan(0.9);
    expect(b1.speedMps).toBeGreaterThan(3);
    await touch('touchStart', [{ x: pad.x + pad.width / 2, y: pad.y + pad.height / 2, id: 2 }]);
    await touch('touchMove', [{ x: pad.x + 4, y: pad.y + pad.height / 2, id: 2 }]);
    await step(page, 60);
    const b2 = await page.evaluate(() => window.wakefield!.boat);
    expect(b2.rudder).toBeLessThan(-0.9);
    expect(b2.headingRad).toBeGreaterThan(b1.headingRad + 0.1);
    await touch('touchEnd', []);
    await step(page, 30);
    expect((await page.evaluate(() => window.wakefield!.boat)).rudder).toBe(0);
    // Drag on the open water to look.
    await touch('touchStart', [{ x: 200, y: 100, id: 3 }]);
    await touch('touchMove', [{ x: 140, y: 100, id: 3 }]);
    await step(page, 1);
    expect((await page.evaluate(() => window.wakefield!.camera)).yawRad).toBeGreaterThan(0.2);
    await touch('touchEnd', []);
  });

  test('the lever shows the throttle set some other way (the keys, setBoat)', async ({ page, open }) => {
    await open(INPUT_PAGE);
    await expectReady(page);
    const knobTop = () => page.locator('.wf-touch > div').nth(0).locator('div').evaluate((k) => (k as HTMLElement).offsetTop);
    await step(page, 1);
    const neutral = await knobTop();
    await page.evaluate(() => window.wakefield!.setBoat({ throttle: 1 }));
    await step(page, 1);
    const full = await knobTop();
    await page.evaluate(() => window.wakefield!.setBoat({ throttle: -1 }));
    await step(page, 1);
    const astern = await knobTop();
    // Top of the track is full ahead, the bottom full astern, the middle neutral.
    expect(full).toBe(0);
    expect(neutral).toBe(66);
    expect(astern).toBe(132);
  });
});

// A phone held upright: the keys C and H have buttons on a touch screen.
test.describe('touch buttons', () => {
  test.use({ hasTouch: true, isMobile: true, viewport: { width: 390, height: 844 } });
  type Box = { x: number; y: number; width: number; height: number };
  const overlap = (a: Box, b: Box) => a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
  const centre = (b: Box) => ({ x: b.x + b.width / 2, y: b.y + b.height / 2 });
  // A short wait: an element that is not there fails the test in seconds, not at its timeout.
  const box = async (page: import('@playwright/test').Page, sel: string) => (await page.locator(sel).first().boundingBox({ timeout: 5_000 }))!;

  test.beforeEach(async ({ page, open }) => {
    await open(INPUT_PAGE);
    await expectReady(page);
    await page.locator('canvas').focus();
    await step(page, 1);
  });

  test('a tap on the camera button switches the camera; the canvas keeps the focus', async ({ page }) => {
    await expect(page.locator('.wf-touch-camera')).toBeVisible();
    expect((await page.evaluate(() => window.wakefield!.camera)).mode).toBe('chase');
    await page.touchscreen.tap(centre(await box(page, '.wf-touch-camera')).x, centre(await box(page, '.wf-touch-camera')).y);
    await step(page, 1);
    expect((await page.evaluate(() => window.wakefield!.camera)).mode).toBe('first');
    await expect(page.locator('.wf-hud')).toContainText('first person');
    expect(await page.evaluate(() => document.activeElement?.tagName)).toBe('CANVAS');
    await page.touchscreen.tap(centre(await box(page, '.wf-touch-camera')).x, centre(await box(page, '.wf-touch-camera')).y);
    await step(page, 1);
    expect((await page.evaluate(() => window.wakefield!.camera)).mode).toBe('chase');
    // The tap was the button's, not a look drag on the water.
    expect((await page.evaluate(() => window.wakefield!.camera)).yawRad).toBe(0);
  });

  test('a tap on ? opens and closes the help; the hint names the input in use', async ({ page }, testInfo) => {
    // A coarse pointer: the touch controls are there from the start, and so is the touch hint.
    await expect(page.locator('.wf-hint')).toHaveText('tap ? for help');
    await expect(page.locator('.wf-help')).toBeHidden();
    const help = centre(await box(page, '.wf-touch-help'));
    await page.touchscreen.tap(help.x, help.y);
    await step(page, 1);
    await expect(page.locator('.wf-help')).toBeVisible();
    await expect(page.locator('.wf-help')).toContainText('camera and help');
    await page.screenshot({ path: testInfo.outputPath('phone-help.png') });
    await page.touchscreen.tap(help.x, help.y);
    await step(page, 1);
    await expect(page.locator('.wf-help')).toBeHidden();
    // A key: the keyboard is in use now; a touch on the water: touch again.
    await page.keyboard.press('KeyW');
    await step(page, 1);
    await expect(page.locator('.wf-hint')).toHaveText('H: help');
    await page.touchscreen.tap(195, 400);
    await step(page, 1);
    await expect(page.locator('.wf-hint')).toHaveText('tap ? for help');
  });

  for (const [w, h] of [[390, 844], [844, 390], [320, 240]] as const) {
    test(`at ${w}×${h} the buttons are 44 px or more, on screen, and clear of everything else`, async ({ page }, testInfo) => {
      await page.setViewportSize({ width: w, height: h });
      await step(page, 1);
      const tracks = page.locator('.wf-touch > div:not(.wf-touch-buttons)');
      const lever = (await tracks.nth(0).boundingBox())!;
      const pad = (await tracks.nth(1).boundingBox())!;
      const hud = await box(page, '.wf-hud');
      const buttons = [await box(page, '.wf-touch-camera'), await box(page, '.wf-touch-help')];
      // The page's own buttons (mute, settings) go under them.
      const pageButtons = [await box(page, '.wf-mute'), await box(page, '.wf-settings-button')];
      await page.touchscreen.tap(centre(buttons[1]).x, centre(buttons[1]).y);
      await step(page, 1);
      await expect(page.locator('.wf-help')).toBeVisible();
      const help = await box(page, '.wf-help');
      expect(overlap(help, hud)).toBe(false);
      for (const b of buttons) {
        expect(b.width).toBeGreaterThanOrEqual(44);
        expect(b.height).toBeGreaterThanOrEqual(44);
        expect(b.x).toBeGreaterThanOrEqual(0);
        expect(b.y).toBeGreaterThanOrEqual(0);
        expect(b.x + b.width).toBeLessThanOrEqual(w);
        expect(b.y + b.height).toBeLessThanOrEqual(h);
        for (const other of [lever, pad, hud, help]) expect(overlap(b, other)).toBe(false);
      }
      expect(overlap(buttons[0], buttons[1])).toBe(false);
      for (const b of pageButtons) {
        expect(b.width).toBeGreaterThanOrEqual(44);
        expect(b.y + b.height).toBeLessThanOrEqual(h);
        for (const other of [lever, pad, hud, help, ...buttons]) expect(overlap(b, other)).toBe(false);
      }
      expect(overlap(pageButtons[0], pageButtons[1])).toBe(false);
      await page.screenshot({ path: testInfo.outputPath(`touch-${w}x${h}.png`) });
    });
  }
});
