import type { Page } from '@playwright/test';
import { test, expect, loseContext, noCanvasExpected, restoreContext } from './fixtures.ts';

type El = HTMLElement & { wakefield: import('../../src/index.ts').Wakefield | null };

async function loaded(page: Page, selector: string): Promise<void> {
  await page.waitForFunction((sel) => {
    const el = document.querySelector(sel) as El | null;
    return !!el?.wakefield && el.wakefield.stats.frames > 0;
  }, selector, { timeout: 60_000 });
}

test.describe('embedding', () => {
  test('two elements in an article run independently; keys go only to the focused one', async ({ page }) => {
    await page.setViewportSize({ width: 900, height: 800 });
    await page.goto('examples/embed.html');
    await loaded(page, '#left');
    await loaded(page, '#right');
    // The library adds nothing to window (only index.html sets window.wakefield).
    expect(await page.evaluate(() => Object.keys(window).filter((k) => /wake/i.test(k)))).toEqual([]);
    // Switch both to the manual clock through their attribute (the instance is rebuilt), so
    // the picture below does not depend on how many real-time frames ran first.
    await page.evaluate(() =>
      Promise.all(
        ['left', 'right'].map((id) => {
          const el = document.getElementById(id) as El;
          const done = new Promise((res) => el.addEventListener('load', res, { once: true }));
          el.setAttribute('clock', 'manual');
          return done;
        }),
      ),
    );
    await page.locator('#left').focus();
    await page.keyboard.down('KeyW');
    await page.evaluate(() => (document.getElementById('left') as El).wakefield!.step(90));
    await page.evaluate(() => (document.getElementById('right') as El).wakefield!.step(90));
    await page.keyboard.up('KeyW');
    const [l, r] = await page.evaluate(() => ['left', 'right'].map((id) => (document.getElementById(id) as El).wakefield!.boat));
    expect(l.speedMps).toBeGreaterThan(2);
    expect(r.speedMps).toBe(0);
    // Typing in the host's text field moves neither.
    await page.locator('#note').focus();
    await page.keyboard.type('sssddd');
    await page.evaluate(() => (document.getElementById('right') as El).wakefield!.step(30));
    expect((await page.evaluate(() => (document.getElementById('right') as El).wakefield!.boat)).throttle).toBe(0);
    // The two elements, not the article around them: the host's text is in whatever serif the
    // machine has, which is not what this test is about.
    await expect(page.locator('#left')).toHaveScreenshot('embed-left.png', { maxDiffPixelRatio: 0.05 });
    await expect(page.locator('#right')).toHaveScreenshot('embed-right.png', { maxDiffPixelRatio: 0.05 });
  });

  test('removing the element frees every GL object, listener and timer', async ({ page }) => {
    await page.goto('examples/embed.html');
    await loaded(page, '#left');
    const r = await page.evaluate(async () => {
      const el = document.getElementById('left') as El;
      const wf = el.wakefield!;
      const live = wf.stats.liveObjects;
      el.remove();
      const frames = wf.stats.frames;
      await new Promise((res) => setTimeout(res, 400));
      return { live, after: wf.stats.liveObjects, framesGrew: wf.stats.frames - frames, instance: el.wakefield };
    });
    expect(r.live).toBeGreaterThan(10);
    expect(r.after).toBe(0);
    expect(r.framesGrew).toBe(0);
    expect(r.instance).toBeNull();
  });

  test('an attribute change takes effect, and a bad one is refused with an error while the boat runs on', async ({ page }) => {
    await page.goto('examples/csp.html');
    await loaded(page, '#csp');
    const r = await page.evaluate(async () => {
      const el = document.getElementById('csp') as El;
      el.wakefield!.setBoat({ x: 12, throttle: 0.5 });
      const first = el.wakefield!;
      el.setAttribute('quality', 'medium');
      await new Promise((res) => el.addEventListener('load', res, { once: true }));
      const second = el.wakefield!;
      const errors: string[] = [];
      el.addEventListener('error', (e) => errors.push(((e as unknown as CustomEvent).detail as Error).message));
      el.setAttribute('quality', 'ultra');
      await new Promise((res) => setTimeout(res, 50));
      return {
        rebuilt: first !== second,
        quality: second.options.quality,
        boatKept: second.boat.x,
        errors,
        stillSame: el.wakefield === second,
        panel: el.shadowRoot!.querySelector('.wf-error')?.textContent ?? '',
      };
    });
    expect(r.rebuilt).toBe(true);
    expect(r.quality).toBe('medium');
    expect(r.boatKept).toBe(12);
    expect(r.errors).toEqual([`Option "quality" must be one of 'auto', 'low', 'medium', 'high' (got "ultra").`]);
    expect(r.stillSame).toBe(true);
    expect(r.panel).toContain('must be one of');
  });

  test('a rebuild keeps the wake where the cells match, and starts calm where they do not', async ({ page }) => {
    await page.goto('examples/csp.html');
    await loaded(page, '#csp');
    const r = await page.evaluate(async () => {
      const el = document.getElementById('csp') as El;
      const first = el.wakefield!;
      first.setBoat({ throttle: 1 });
      first.step(120);
      const before = first.readWater();
      const boat = first.boat;
      el.setAttribute('seed', '7');
      await new Promise((res) => el.addEventListener('load', res, { once: true }));
      const second = el.wakefield!;
      const kept = second.readWater();
      let maxDiff = 0, maxH = 0;
      for (let k = 0; k < before.height.length; k++) {
        maxDiff = Math.max(maxDiff, Math.abs(kept.height[k] - before.height[k]), Math.abs(kept.velocity[k] - before.velocity[k]), Math.abs(kept.spray[k] - before.spray[k]));
        maxH = Math.max(maxH, Math.abs(before.height[k]));
      }
      const boatAfter = second.boat;
      const keptClock = second.timeS;
      // The sim goes on from the kept water.
      second.step(30);
      const onward = second.readWater();
      el.setAttribute('simsize', '128');
      await new Promise((res) => el.addEventListener('load', res, { once: true }));
      const third = el.wakefield!;
      const calm = third.readWater();
      return {
        rebuilt: first !== second && second !== third,
        clocks: [first.timeS, keptClock, third.timeS],
        maxH, maxDiff,
        sameOrigin: kept.originX === before.originX && kept.originZ === before.originZ,
        // What was set carries over; heave, pitch and roll are the new water's to decide.
        boatSame: (['x', 'z', 'headingRad', 'speedMps', 'throttle', 'rudder'] as const).every((k) => boatAfter[k] === boat[k]),
        onwardFinite: onward.height.every(Number.isFinite),
        calmSize: calm.size,
        calmMax: calm.height.reduce((m, h) => Math.max(m, Math.abs(h)), 0),
      };
    });
    expect(r.rebuilt).toBe(true);
    // The clock carries over (2 s at the seed's rebuild, 2.5 s at the size's).
    expect(r.clocks.map((t) => Math.round(t * 60))).toEqual([120, 120, 150]);
    expect(r.maxH).toBeGreaterThan(0.02);
    expect(r.maxDiff).toBeLessThan(1e-6);
    expect(r.sameOrigin).toBe(true);
    expect(r.boatSame).toBe(true);
    expect(r.onwardFinite).toBe(true);
    expect(r.calmSize).toBe(128);
    expect(r.calmMax).toBe(0);
  });

  test('writeWater refuses a copy that does not fit, naming what is wrong, and keeps the water', async ({ page }) => {
    await page.goto('examples/csp.html');
    await loaded(page, '#csp');
    const r = await page.evaluate(() => {
      const wf = (document.getElementById('csp') as El).wakefield!;
      wf.setBoat({ throttle: 1 });
      wf.step(60);
      const good = wf.readWater();
      const tryWrite = (w: unknown): string => {
        try {
          wf.writeWater(w as typeof good);
          return 'accepted';
        } catch (e) {
          return `${(e as Error).name}: ${(e as Error).message}`;
        }
      };
      const bad = good.height.slice();
      bad[1234] = NaN;
      const out = {
        small: tryWrite({ ...good, size: 128, height: new Float32Array(128 * 128), velocity: new Float32Array(128 * 128), spray: new Float32Array(128 * 128) }),
        nan: tryWrite({ ...good, height: bad }),
        short: tryWrite({ ...good, spray: new Float32Array(10) }),
        none: tryWrite(null),
        unchanged: false,
      };
      const now = wf.readWater();
      out.unchanged = now.height.every((h, k) => h === good.height[k]);
      return out;
    });
    expect(r.small).toBe('TypeError: writeWater: the copy is 128² cells of 0.5 m; this water is 256² cells of 0.5 m.');
    expect(r.nan).toBe('TypeError: writeWater: height[1234] is NaN, not a finite number.');
    expect(r.short).toBe('TypeError: writeWater: spray must be a Float32Array of 65536 values.');
    expect(r.none).toBe('TypeError: writeWater: expected a copy from readWater() (got null).');
    expect(r.unchanged).toBe(true);
  });

  test('the library finds its default model beside its own file, not beside the page', async ({ page }) => {
    const models: string[] = [];
    page.on('request', (r) => {
      if (r.url().endsWith('.obj')) models.push(new URL(r.url()).pathname);
    });
    // Both of the page's elements in view and drawn first, so neither fetches its model while
    // the requests below are counted.
    await page.setViewportSize({ width: 900, height: 800 });
    await page.goto('examples/embed.html'); // a page one folder down from dist/wakefield.js
    await loaded(page, '#left');
    await loaded(page, '#right');
    models.length = 0;
    // The model is fetched in the OBJ worker, whose failed request the page's console does not log.
    const r = await page.evaluate(async () => {
      const lib = (await import(new URL('../wakefield.js', location.href).href)) as typeof import('../../src/index.ts');
      const canvas = document.createElement('canvas');
      Object.assign(canvas.style, { width: '160px', height: '90px' });
      document.body.append(canvas);
      const wf = lib.createWakefield(canvas, { clock: 'manual', quality: 'low', hud: false, controls: false });
      await wf.ready;
      const frames = wf.stats.frames;
      wf.destroy();
      // A model given is still relative to the page.
      const given = lib.createWakefield(canvas, { clock: 'manual', quality: 'low', hud: false, controls: false, model: 'no-such-boat.obj' });
      const error = await given.ready.then(() => '', (e: Error) => e.message);
      given.destroy();
      return { frames, error };
    });
    expect(r.frames).toBeGreaterThan(0);
    expect(models).toEqual(['/models/boat.obj', '/examples/no-such-boat.obj']);
    expect(r.error).toContain('no-such-boat.obj');
  });

  test('under a strict Content Security Policy it runs with no violation', async ({ page }) => {
    const violations: string[] = [];
    await page.exposeFunction('reportViolation', (v: string) => violations.push(v));
    await page.addInitScript(() => {
      document.addEventListener('securitypolicyviolation', (e) => (window as unknown as { reportViolation(v: string): void }).reportViolation(`${e.violatedDirective} ${e.blockedURI}`));
    });
    await page.goto('examples/csp.html');
    await loaded(page, '#csp');
    const px = await page.evaluate(() => {
      const el = document.getElementById('csp') as El;
      el.wakefield!.step(1);
      const gl = el.shadowRoot!.querySelector('canvas')!.getContext('webgl2')!;
      const p = new Uint8Array(4);
      gl.readPixels(4, 4, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, p);
      return Array.from(p);
    });
    expect(violations).toEqual([]);
    expect(px[2]).toBeGreaterThan(40); // the sea, not a blank canvas
  });

  test('a model that 404s or is an HTML page gives a message in the element and an error event', async ({ page }) => {
    // The model is fetched in the OBJ worker, whose failed request the page's console does not log.
    await page.goto('examples/csp.html');
    await loaded(page, '#csp');
    for (const [model, words] of [
      ['../models/missing.obj', 'HTTP 404'],
      ['../index.html', 'not an OBJ file'],
    ] as const) {
      const r = await page.evaluate(async (model) => {
        const el = document.createElement('wake-field') as El;
        el.setAttribute('model', model);
        el.setAttribute('quality', 'low');
        el.setAttribute('clock', 'manual');
        const got = new Promise<string>((res) => el.addEventListener('error', (e) => res(((e as unknown as CustomEvent).detail as Error).message), { once: true }));
        document.body.append(el);
        const message = await got;
        const panel = el.shadowRoot!.querySelector('.wf-error')?.textContent ?? '';
        el.remove();
        return { message, panel };
      }, model);
      expect(r.message).toContain(words);
      expect(r.panel).toContain(words);
    }
  });

  test('a 0×0 element and one resized every frame raise no error', async ({ page, problems }) => {
    await page.goto('examples/csp.html');
    await loaded(page, '#csp');
    await page.evaluate(async () => {
      const el = document.getElementById('csp') as El;
      el.style.width = '0px';
      el.style.height = '0px';
      el.style.minHeight = '0px';
      el.wakefield!.step(2);
      await new Promise((r) => setTimeout(r, 100));
      el.wakefield!.step(1);
      el.wakefield!.start();
      for (let i = 0; i < 20; i++) {
        el.style.width = `${100 + ((i * 37) % 300)}px`;
        el.style.height = `${80 + ((i * 53) % 200)}px`;
        await new Promise((r) => requestAnimationFrame(r));
      }
      el.wakefield!.stop();
    });
    expect(problems).toEqual([]);
    const gl = await page.evaluate(() => (document.getElementById('csp') as El).shadowRoot!.querySelector('canvas')!.getContext('webgl2')!.getError());
    expect(gl).toBe(0);
  });

  test('the loop pauses off-screen and resumes without a jump', async ({ page }) => {
    await page.setViewportSize({ width: 800, height: 600 });
    await page.goto('examples/embed.html');
    await loaded(page, '#left');
    // Only the left element is under test; the right one's real-time loop would take a core.
    await page.evaluate(() => document.getElementById('right')!.remove());
    const r = await page.evaluate(async () => {
      const wf = (document.getElementById('left') as El).wakefield!;
      const wait = (ms: number) => new Promise((res) => setTimeout(res, ms));
      const spacer = document.createElement('div');
      spacer.style.height = '5000px';
      document.body.append(spacer);
      await wait(500);
      window.scrollTo(0, 4000);
      // The observer reports on a rendering step; give it a few seconds on a busy machine.
      for (let i = 0; i < 50 && !wf.paused; i++) await wait(100);
      const a = wf.stats.simSteps;
      const pausedFlag = wf.paused;
      await wait(1000);
      const b = wf.stats.simSteps;
      const t0 = performance.now();
      window.scrollTo(0, 0);
      // Until the loop is back and has run a few steps (a busy machine draws slowly).
      for (let i = 0; i < 100 && (wf.paused || wf.stats.simSteps - b < 3); i++) await wait(50);
      const steps = wf.stats.simSteps - b;
      const realSteps = (performance.now() - t0) / (1000 / 60);
      return { pausedFlag, whilePaused: b - a, steps, realSteps };
    });
    expect(r.pausedFlag).toBe(true);
    expect(r.whilePaused).toBe(0);
    // No jump: since scrolling back, the steps follow the real time elapsed (a catch-up for
    // the second it was paused would add up to 15 steps at once).
    expect(r.steps).toBeGreaterThan(0);
    expect(r.steps).toBeLessThanOrEqual(Math.ceil(r.realSteps) + 1);
  });

  test('the loop pauses while the page is hidden', async ({ page }) => {
    await page.setViewportSize({ width: 900, height: 800 });
    await page.goto('examples/embed.html');
    await loaded(page, '#left');
    await page.evaluate(() => document.getElementById('right')!.remove());
    const r = await page.evaluate(async () => {
      const wf = (document.getElementById('left') as El).wakefield!;
      Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => 'hidden' });
      document.dispatchEvent(new Event('visibilitychange'));
      const paused = wf.paused;
      const a = wf.stats.simSteps;
      await new Promise((res) => setTimeout(res, 600));
      const b = wf.stats.simSteps;
      Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => 'visible' });
      document.dispatchEvent(new Event('visibilitychange'));
      return { paused, hiddenSteps: b - a, resumed: !wf.paused };
    });
    expect(r.paused).toBe(true);
    expect(r.hiddenSteps).toBe(0);
    expect(r.resumed).toBe(true);
  });
});

test.describe('context loss', () => {
  test('the element says so, and on restore the wake comes back from its last copy', async ({ page }) => {
    await page.goto('examples/csp.html');
    await loaded(page, '#csp');
    const r = await page.evaluate(async () => {
      const el = document.getElementById('csp') as El;
      const wf = el.wakefield!;
      wf.setBoat({ throttle: 1 });
      wf.step(300); // a copy starts after the steps, and is collected once the GPU has made it
      // readWater() waits for the GPU to finish the 300 steps (the asynchronous copy does not),
      // so a moment later the copy has been collected.
      const before = wf.readWater();
      await new Promise((res) => setTimeout(res, 100));
      const gl = el.shadowRoot!.querySelector('canvas')!.getContext('webgl2')!;
      const ext = gl.getExtension('WEBGL_lose_context')!;
      const lost = new Promise((res) => el.shadowRoot!.querySelector('canvas')!.addEventListener('webglcontextlost', res, { once: true }));
      ext.loseContext();
      await lost;
      await new Promise((res) => setTimeout(res, 100));
      const notice = el.shadowRoot!.querySelector('.wf-notice')?.textContent ?? '';
      const restored = new Promise((res) => el.shadowRoot!.querySelector('canvas')!.addEventListener('webglcontextrestored', res, { once: true }));
      ext.restoreContext();
      await restored;
      await new Promise((res) => setTimeout(res, 50));
      const after = wf.readWater();
      let maxDiff = 0, maxH = 0;
      for (let k = 0; k < before.height.length; k++) {
        maxDiff = Math.max(maxDiff, Math.abs(after.height[k] - before.height[k]));
        maxH = Math.max(maxH, Math.abs(before.height[k]));
      }
      wf.step(10);
      return {
        notice,
        noticeAfter: el.shadowRoot!.querySelector('.wf-notice')?.textContent ?? null,
        maxDiff,
        maxH,
        sameOrigin: after.originX === before.originX && after.originZ === before.originZ,
        live: wf.stats.liveObjects,
        glError: gl.getError(),
      };
    });
    expect(r.notice).toContain('graphics context was lost');
    expect(r.noticeAfter).toBeNull();
    expect(r.maxH).toBeGreaterThan(0.02);
    expect(r.maxDiff).toBeLessThan(1e-6);
    expect(r.sameOrigin).toBe(true);
    expect(r.live).toBeGreaterThan(10);
    expect(r.glError).toBe(0);
  });

  test('the page says so too; lost before its first copy, the wake restarts calm and the notice says why', async ({ page, open }, testInfo) => {
    await page.setViewportSize({ width: 480, height: 270 });
    await open({ clock: 'manual', quality: 'low', hud: false });
    await page.evaluate(() => {
      const wf = window.wakefield!;
      wf.setBoat({ throttle: 1 });
      wf.step(20); // under the 30 steps of the first CPU copy
    });
    await loseContext(page);
    const lostText = await page.evaluate(() => ({ notice: document.querySelector('#app .wf-notice')?.textContent ?? '', focused: document.activeElement === document.querySelector('canvas') }));
    expect(lostText.notice).toContain('graphics context was lost');
    expect(lostText.focused, 'the canvas keeps the keys while its context is lost').toBe(true);
    await expect(page.locator('#app .wf-notice')).toBeVisible();
    await page.screenshot({ path: testInfo.outputPath('page-context-lost.png') });
    await restoreContext(page);
    const r = await page.evaluate(async () => {
      const wf = window.wakefield!;
      const canvas = document.querySelector('canvas')!;
      const gl = canvas.getContext('webgl2')!;
      await new Promise((res) => setTimeout(res, 50));
      const water = wf.readWater();
      let maxH = 0;
      for (let k = 0; k < water.height.length; k++) maxH = Math.max(maxH, Math.abs(water.height[k]));
      return { notice: document.querySelector('#app .wf-notice')?.textContent ?? null, maxH, glError: gl.getError(), focused: document.activeElement === canvas };
    });
    expect(r.notice).toContain('the wake was reset');
    expect(r.maxH).toBe(0);
    expect(r.glError).toBe(0);
    expect(r.focused).toBe(true);
    await page.screenshot({ path: testInfo.outputPath('page-context-restored.png') });
    // The reset notice reports something past: it goes by itself (after 6 s).
    await expect(page.locator('#app .wf-notice')).toHaveCount(0, { timeout: 15_000 });
  });
});

test.describe('context loss, the edges', () => {
  test('lost while the model loads: ready still resolves, and the restore draws the boat', async ({ page }) => {
    let release!: () => void;
    const held = new Promise<void>((res) => (release = res));
    await page.route('**/held/boat.obj', async (route) => {
      await held;
      await route.fulfill({ response: await route.fetch({ url: new URL('/models/boat.obj', route.request().url()).href }) });
    });
    await page.goto('examples/embed.html');
    await loaded(page, '#left');
    await page.evaluate(() => {
      const canvas = document.createElement('canvas');
      canvas.id = 'held';
      Object.assign(canvas.style, { width: '160px', height: '90px', opacity: '0.9' });
      document.body.append(canvas);
      const w = window as unknown as { held: unknown; heldNotices: (string | null)[]; heldExt: WEBGL_lose_context; heldReady: Promise<string> };
      w.heldNotices = [];
      return import(new URL('../wakefield.js', location.href).href).then((lib: typeof import('../../src/index.ts')) => {
        const wf = lib.createWakefield(canvas, { clock: 'manual', quality: 'low', hud: false, controls: false, model: '/held/boat.obj' });
        wf.onNotice((m) => w.heldNotices.push(m));
        w.held = wf;
        w.heldReady = wf.ready.then(() => 'ready', (e: Error) => `rejected: ${e.message}`);
        w.heldExt = canvas.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
        const lost = new Promise((res) => canvas.addEventListener('webglcontextlost', res, { once: true }));
        w.heldExt.loseContext();
        return lost;
      });
    });
    release();
    const r = await page.evaluate(async () => {
      const w = window as unknown as { held: import('../../src/index.ts').Wakefield; heldNotices: (string | null)[]; heldExt: WEBGL_lose_context; heldReady: Promise<string> };
      const canvas = document.getElementById('held') as HTMLCanvasElement;
      const outcome = await w.heldReady;
      const opacityLost = canvas.style.opacity;
      const framesLost = w.held.stats.frames;
      const restored = new Promise((res) => canvas.addEventListener('webglcontextrestored', res, { once: true }));
      w.heldExt.restoreContext();
      await restored;
      w.held.setBoat({ throttle: 1 });
      w.held.step(30);
      const gl = canvas.getContext('webgl2')!;
      const out = { outcome, opacityLost, opacityBack: canvas.style.opacity, framesLost, frames: w.held.stats.frames, glError: gl.getError(), notices: [...w.heldNotices] };
      w.held.destroy();
      return { ...out, afterDestroy: w.heldNotices.slice(out.notices.length), live: w.held.stats.liveObjects };
    });
    expect(r.outcome).toBe('ready');
    expect(r.opacityLost).toBe('0');
    expect(r.framesLost).toBe(0);
    expect(r.frames).toBeGreaterThan(0);
    expect(r.glError).toBe(0);
    // The canvas's own inline opacity comes back, not a blank one.
    expect(r.opacityBack).toBe('0.9');
    expect(r.notices[0]).toContain('graphics context was lost');
    expect(r.live).toBe(0);
    // Destroyed with the reset notice still up: listeners are told to clear it.
    expect(r.notices.at(-1)).toContain('the wake was reset');
    expect(r.afterDestroy).toEqual([null]);
  });

  test('after a failure, fixing the attribute builds the element again', async ({ page }) => {
    await page.goto('examples/csp.html');
    await loaded(page, '#csp');
    // The model is fetched in the OBJ worker, whose failed request the page's console does not log.
    const r = await page.evaluate(async () => {
      const el = document.getElementById('csp') as El;
      const failed = new Promise<string>((res) => el.addEventListener('error', (e) => res(((e as unknown as CustomEvent).detail as Error).message), { once: true }));
      el.setAttribute('model', '../models/no-such-boat.obj');
      const message = await failed;
      const instanceAfterFailure = el.wakefield;
      const loadedAgain = new Promise((res) => el.addEventListener('load', res, { once: true }));
      el.setAttribute('model', '../models/boat.obj');
      await loadedAgain;
      return { message, instanceAfterFailure, running: !!el.wakefield && el.wakefield.stats.frames > 0, panel: el.shadowRoot!.querySelector('.wf-error') === null };
    });
    expect(r.message).toContain('no-such-boat.obj');
    expect(r.instanceAfterFailure).toBeNull();
    expect(r.running).toBe(true);
    expect(r.panel).toBe(true);
  });
});

test.describe('capability fallbacks', () => {
  test('without 32-bit float render targets the sim runs in half float', async ({ page, open }) => {
    await page.addInitScript(() => {
      const get = WebGL2RenderingContext.prototype.getExtension;
      WebGL2RenderingContext.prototype.getExtension = function (name: string) {
        if (name === 'EXT_color_buffer_float') return null;
        return get.call(this, name);
      };
    });
    await open({ clock: 'manual', quality: 'low', simSize: 128, hud: false });
    const state = await page.evaluate(() => document.documentElement.dataset.state);
    const text = state === 'error' ? await page.locator('.wf-error').textContent() : '';
    expect(state, text ?? '').toBe('ready');
    const r = await page.evaluate(() => {
      const wf = window.wakefield!;
      wf.setBoat({ throttle: 1 });
      wf.step(120);
      const w = wf.readWater();
      return { max: Math.max(...Array.from(w.height, Math.abs)), finite: w.height.every(Number.isFinite) };
    });
    expect(r.finite).toBe(true);
    expect(r.max).toBeGreaterThan(0.02);
  });

  test('without any float render target, a clear message', async ({ page, open }) => {
    await page.addInitScript(() => {
      const get = WebGL2RenderingContext.prototype.getExtension;
      WebGL2RenderingContext.prototype.getExtension = function (name: string) {
        if (name === 'EXT_color_buffer_float' || name === 'EXT_color_buffer_half_float') return null;
        return get.call(this, name);
      };
    });
    await open({ quality: 'low' });
    await expect(page.locator('.wf-error')).toContainText('cannot render to floating-point textures');
  });

  test('a context lost as soon as it is made is said so, not blamed on a missing capability', async ({ page, open }) => {
    await page.addInitScript(() => {
      const get = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
        const ctx = (get as (...a: unknown[]) => unknown).call(this, type, ...rest) as WebGL2RenderingContext | null;
        if (type === 'webgl2' && ctx && !ctx.isContextLost()) ctx.getExtension('WEBGL_lose_context')?.loseContext();
        return ctx;
      } as typeof HTMLCanvasElement.prototype.getContext;
    });
    await open({ clock: 'manual' });
    const panel = page.locator('.wf-error');
    await expect(panel).toContainText('lost as soon as it was made');
    await expect(panel).not.toContainText('floating-point');
    noCanvasExpected('the only context was lost as it was made');
  });

  test('without WebGL2, the element shows a clear message and fires error', async ({ page }) => {
    await page.addInitScript(() => {
      const get = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
        if (type === 'webgl2') return null;
        return (get as (...a: unknown[]) => unknown).call(this, type, ...rest);
      } as typeof HTMLCanvasElement.prototype.getContext;
    });
    const errors: string[] = [];
    await page.exposeFunction('reportError', (m: string) => errors.push(m));
    await page.addInitScript(() => {
      document.addEventListener('error', (e) => {
        const d = (e as unknown as CustomEvent).detail as Error | undefined;
        if (d) (window as unknown as { reportError(m: string): void }).reportError(d.message);
      }, true);
    });
    await page.goto('examples/csp.html');
    const panel = page.locator('wake-field').locator('.wf-error');
    await expect(panel).toContainText('no WebGL2');
    expect(errors.some((m) => m.includes('no WebGL2'))).toBe(true);
    noCanvasExpected('the page has no WebGL2');
  });
});
