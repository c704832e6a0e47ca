import type { Page } from '@playwright/test';
import { test, expect, expectReady, noCanvasExpected } from './fixtures.ts';

// Held-out findings, one test each: what a user or a fuzzer did that corrupted the
// sea, leaked a context, froze the page or gave a mangled error, and what must happen instead.

type El = HTMLElement & { wakefield: import('../../src/index.ts').Wakefield | null };

/** Serves `text` as a model at models/<name> and opens the page on it. */
async function openWithModel(page: Page, open: (p: Record<string, string | number | boolean>) => Promise<void>, name: string, text: string): Promise<void> {
  await page.route(`**/test-models/${name}`, (route) => route.fulfill({ status: 200, contentType: 'text/plain', body: text }));
  await open({ clock: 'manual', quality: 'low', hud: false, model: `test-models/${name}` });
}

/** Counts the non-finite values in a readWater() copy, and the largest |height|. */
async function waterHealth(page: Page): Promise<{ nonFinite: number; maxH: number }> {
  return page.evaluate(() => {
    const w = window.wakefield!.readWater();
    let nonFinite = 0;
    let maxH = 0;
    for (const a of [w.height, w.velocity, w.spray]) for (const v of a) if (!Number.isFinite(v)) nonFinite++;
    for (const v of w.height) if (Number.isFinite(v)) maxH = Math.max(maxH, Math.abs(v));
    return { nonFinite, maxH };
  });
}

test.describe('models that parse but cannot float', () => {
  const cases = {
    // The repro from the issue: every face in the plane z = 0, so the hull had no length.
    'flat.obj': { text: 'v -1 -0.3 0\nv 1 -0.3 0\nv 1 0.5 0\nv -1 0.5 0\nf 1 2 3 4\n', says: /0 m long/ },
    // A 4 m hull reaching 70 m below the waterline (as one of tinyobjloader's test models does).
    'deep.obj': { text: 'v -1 -70 -2\nv 1 -70 -2\nv 1 0.5 2\nv -1 0.5 2\nf 1 2 3 4\n', says: /70 m below the waterline/ },
    'huge.obj': { text: 'v -20 -1 -200\nv 20 -1 -200\nv 20 1 200\nv -20 1 200\nf 1 2 3 4\n', says: /400 m long/ },
  };
  for (const [name, c] of Object.entries(cases)) {
    test(`${name} is refused with a LoadError that says what is wrong, and the water stays finite`, async ({ page, open }) => {
      await openWithModel(page, open, name, c.text);
      expect(await page.evaluate(() => document.documentElement.dataset.state)).toBe('error');
      const err = await page.evaluate(() => {
        const e = window.wakefieldError as Error & { url?: string };
        return { name: e.name, message: e.message, url: e.url ?? '' };
      });
      expect(err.name).toBe('LoadError');
      expect(err.message).toMatch(c.says);
      expect(err.message).toContain(name);
      expect(err.message).toMatch(/1–30 m long/);
      await expect(page.locator('.wf-error')).toContainText('cannot float');
      // The instance that refused the model still has its sim: full throttle for 3 s, as in
      // the repro, leaves every cell finite.
      await page.evaluate(() => {
        window.wakefield!.setBoat({ throttle: 1 });
        window.wakefield!.step(180);
      });
      const health = await waterHealth(page);
      expect(health.nonFinite).toBe(0);
      expect(health.maxH).toBeLessThan(1);
    });
  }
});

test.describe('values that are finite but absurd', () => {
  test('setBoat and setCamera refuse values outside their ranges, all or nothing, naming the field', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false, waves: 'springs' });
    await expectReady(page);
    const r = await page.evaluate(() => {
      const wf = window.wakefield!;
      wf.setBoat({ x: 1, z: 2, headingRad: 0.5, speedMps: 3, throttle: 0.25 });
      const before = wf.boat;
      const camBefore = wf.camera;
      const out = {
        speed: wfAttempt(() => wf.setBoat({ speedMps: 1e6 })),
        far: wfAttempt(() => wf.setBoat({ x: 1e308 })),
        partial: wfAttempt(() => wf.setBoat({ x: 5, z: NaN })),
        throttle: wfAttempt(() => wf.setBoat({ throttle: 2 })),
        unknown: wfAttempt(() => wf.setBoat({ speed: 3 } as never)),
        nul: wfAttempt(() => wf.setBoat(null as never)),
        pitch: wfAttempt(() => wf.setCamera({ yawRad: 1, pitchRad: 3 })),
        distance: wfAttempt(() => wf.setCamera({ distanceM: 1000 })),
        mode: wfAttempt(() => wf.setCamera({ mode: 'top' as never, yawRad: 1 })),
        camNull: wfAttempt(() => wf.setCamera(undefined as never)),
        stepHuge: wfAttempt(() => wf.step(100000)),
        stepFraction: wfAttempt(() => wf.step(1.5)),
        boatAfter: wf.boat,
        camAfter: wf.camera,
        before,
        camBefore,
      };
      wf.step(60);
      return { ...out, boatStepped: wf.boat };
    });
    expect(r.speed).toBe('RangeError: setBoat: speedMps must be from -10 … 25 m/s (got 1000000).');
    expect(r.far).toBe('RangeError: setBoat: x must be from -1000000 … 1000000 m (got 1e+308).');
    expect(r.partial).toBe('TypeError: setBoat: z must be a finite number from -1000000 … 1000000 m (got NaN).');
    expect(r.throttle).toBe('RangeError: setBoat: throttle must be from -1 … 1 (got 2).');
    expect(r.unknown).toBe("TypeError: setBoat: 'speed' is not a field of state; the fields are x, z, headingRad, speedMps, throttle, rudder.");
    expect(r.nul).toMatch(/^TypeError: setBoat: state must be an object .*\(got null\)\.$/);
    expect(r.pitch).toBe('RangeError: setCamera: pitchRad must be from -1.45 … 1.45 rad (got 3).');
    expect(r.distance).toBe('RangeError: setCamera: distanceM must be from 5 … 40 m (got 1000).');
    expect(r.mode).toBe("TypeError: setCamera: mode must be 'first' or 'chase' (got \"top\").");
    expect(r.camNull).toMatch(/^TypeError: setCamera: state must be an object/);
    expect(r.stepHuge).toBe('RangeError: step(frames): frames must be from 0 to 3600 (one minute) per call (got 100000); call it again for longer runs.');
    expect(r.stepFraction).toMatch(/^TypeError: step\(frames\): frames must be a whole number/);
    // Nothing of a refused call was applied.
    expect(r.boatAfter).toEqual(r.before);
    expect(r.camAfter).toEqual(r.camBefore);
    for (const v of Object.values(r.boatStepped)) expect(Number.isFinite(v)).toBe(true);
    const health = await waterHealth(page);
    expect(health.nonFinite).toBe(0);
  });

  test('setTime puts the wind sea where it is at that time; a value outside 0 … 1e6 s is refused, naming the range', async ({ page, open }) => {
    const points = [[30, 40], [-55, 12], [8, -70]] as const;
    await open({ clock: 'manual', quality: 'low', hud: false, waves: 'springs', simSize: 64, wind: 8, seed: 4 });
    await expectReady(page);
    const stepped = await page.evaluate((pts) => {
      const wf = window.wakefield!;
      wf.step(150);
      return { timeS: wf.timeS, h: pts.map(([x, z]) => wf.seaHeightAt(x, z)) };
    }, points);
    expect(stepped.timeS).toBeCloseTo(2.5, 9);
    await open({ clock: 'manual', quality: 'low', hud: false, waves: 'springs', simSize: 64, wind: 8, seed: 4 });
    await expectReady(page);
    const set = await page.evaluate((pts) => {
      const wf = window.wakefield!;
      const atStart = pts.map(([x, z]) => wf.seaHeightAt(x, z));
      const refused = {
        negative: wfAttempt(() => wf.setTime(-1)),
        nan: wfAttempt(() => wf.setTime(NaN)),
        huge: wfAttempt(() => wf.setTime(1e7)),
        text: wfAttempt(() => wf.setTime('2' as never)),
      };
      const unchanged = wf.timeS;
      wf.setTime(2.5);
      wf.step(0);
      return { atStart, refused, unchanged, timeS: wf.timeS, simSteps: wf.stats.simSteps, h: pts.map(([x, z]) => wf.seaHeightAt(x, z)) };
    }, points);
    expect(set.refused.negative).toBe('RangeError: setTime: seconds must be from 0 … 1000000 s (got -1).');
    expect(set.refused.nan).toBe('TypeError: setTime: seconds must be a finite number from 0 … 1000000 s (got NaN).');
    expect(set.refused.huge).toBe('RangeError: setTime: seconds must be from 0 … 1000000 s (got 10000000).');
    expect(set.refused.text).toMatch(/^TypeError: setTime: seconds must be a finite number/);
    expect(set.unchanged).toBe(0);
    expect(set.timeS).toBeCloseTo(2.5, 9);
    expect(set.simSteps, 'the step count is the steps run, not the clock').toBe(0);
    // The wind sea 2.5 s on, as the page that stepped there has it (no wake this far from a boat at rest).
    for (let i = 0; i < points.length; i++) {
      expect(Math.abs(set.h[i]! - stepped.h[i]!), `at (${points[i]!.join(', ')})`).toBeLessThan(1e-5);
      expect(Math.abs(set.atStart[i]! - stepped.h[i]!), 'the sea moved in 2.5 s').toBeGreaterThan(1e-3);
    }
  });

  test('writeWater refuses values outside its ranges; the sim itself never keeps a non-finite value', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false, simSize: 128 });
    await expectReady(page);
    const r = await page.evaluate(() => {
      const wf = window.wakefield!;
      const w = wf.readWater();
      const huge = { ...w, height: w.height.slice() };
      huge.height[77] = 3e38;
      const spray = { ...w, spray: w.spray.slice() };
      spray.spray[5] = 2;
      const origin = { ...w, originX: 1e300 };
      const slick = { ...w, slick: w.slick!.slice() };
      slick.slick![9] = -0.5;
      const out = {
        huge: wfAttempt(() => wf.writeWater(huge)),
        spray: wfAttempt(() => wf.writeWater(spray)),
        origin: wfAttempt(() => wf.writeWater(origin)),
        slick: wfAttempt(() => wf.writeWater(slick)),
        short: wfAttempt(() => wf.writeWater({ ...w, slick: new Float32Array(3) })),
      };
      // Past the checks, straight into the GPU state (as a driver fault or a future bug might):
      // the step's guard keeps every cell finite, and the rest of the sea is untouched.
      const sim = (wf as unknown as { gpu: { sim: { write(h: Float32Array, v: Float32Array, s: Float32Array): void } } }).gpu.sim;
      const bad = w.height.slice();
      bad[64 * 128 + 64] = 3e38;
      bad[10 * 128 + 20] = NaN;
      bad[100 * 128 + 90] = Infinity;
      sim.write(bad, w.velocity, w.spray);
      wf.setBoat({ throttle: 1 });
      wf.step(60);
      const after = wf.readWater();
      let nonFinite = 0;
      let maxH = 0;
      for (const a of [after.height, after.velocity, after.spray]) for (const v of a) if (!Number.isFinite(v)) nonFinite++;
      for (const v of after.height) maxH = Math.max(maxH, Math.abs(v));
      return { ...out, nonFinite, maxH };
    });
    expect(r.huge).toMatch(/^RangeError: writeWater: height\[77\] is 3\.0*\d*e\+38; it must be from -20 … 20 m\.$/);
    expect(r.spray).toBe('RangeError: writeWater: spray[5] is 2; it must be from 0 … 1.');
    expect(r.origin).toBe('RangeError: writeWater: originX must be from -1000512 … 1000512 m (got 1e+300).');
    expect(r.slick).toBe('RangeError: writeWater: slick[9] is -0.5; it must be from 0 … 1.');
    expect(r.short).toBe('TypeError: writeWater: slick must be a Float32Array of 16384 values.');
    expect(r.nonFinite).toBe(0);
    expect(r.maxH).toBeLessThanOrEqual(20);
  });

  test('readWater carries the slick the white water leaves; writeWater puts it back, and a copy without one clears it', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false, simSize: 128 });
    await expectReady(page);
    const r = await page.evaluate(() => {
      const wf = window.wakefield!;
      wf.setBoat({ throttle: 0.6 });
      wf.step(300);
      wf.setBoat({ throttle: 0, speedMps: 0 });
      const w = wf.readWater();
      const max = (a: Float32Array | undefined): number => (a ? a.reduce((m, v) => Math.max(m, v), 0) : NaN);
      // Back as it was: the same slick, cell for cell.
      wf.writeWater(w);
      const back = wf.readWater();
      let diff = 0;
      for (let k = 0; k < w.slick!.length; k++) diff = Math.max(diff, Math.abs(back.slick![k]! - w.slick![k]!));
      // A copy without it (as one made by hand might be): the slick starts clear.
      const { slick: _, ...bare } = w;
      wf.writeWater(bare);
      const cleared = wf.readWater();
      return { slickMax: max(w.slick), sprayMax: max(w.spray), diff, clearedMax: max(cleared.slick), sprayKept: max(cleared.spray) };
    });
    console.log(`after 5 s at 9 m/s: slick up to ${r.slickMax.toFixed(3)}, spray up to ${r.sprayMax.toFixed(3)}; written back, the slick differs by ${r.diff}; a copy without it leaves ${r.clearedMax}`);
    expect(r.slickMax).toBeGreaterThan(0.5);
    expect(r.diff).toBe(0);
    expect(r.clearedMax).toBe(0);
    expect(r.sprayKept).toBeCloseTo(r.sprayMax, 6);
  });

  test('a null canvas, or one holding another kind of context, is named as the problem', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false, waves: 'springs' });
    await expectReady(page);
    const r = await page.evaluate(() => {
      const Ctor = window.wakefield!.constructor as new (c: unknown, o?: unknown) => { destroy(): void };
      const with2d = document.createElement('canvas');
      with2d.getContext('2d');
      const withGl1 = document.createElement('canvas');
      withGl1.getContext('webgl');
      return {
        nul: wfAttempt(() => new Ctor(null)),
        div: wfAttempt(() => new Ctor(document.createElement('div'))),
        with2d: wfAttempt(() => new Ctor(with2d, { clock: 'manual' })),
        withGl1: wfAttempt(() => new Ctor(withGl1, { clock: 'manual' })),
      };
    });
    expect(r.nul).toMatch(/^TypeError: createWakefield\(canvas\): canvas must be an HTMLCanvasElement .*\(got null\)\.$/);
    expect(r.div).toMatch(/^TypeError: createWakefield\(canvas\).*\(got a HTMLDivElement\)\.$/);
    expect(r.with2d).toMatch(/already has a 2-D context/);
    expect(r.withGl1).toMatch(/already has a WebGL 1 context/);
    for (const v of Object.values(r)) expect(v).not.toMatch(/no WebGL2|Cannot read properties/);
  });
});

test.describe('contexts', () => {
  test('a canvas whose Wakefield was destroyed takes a new one, which gets the context back', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false });
    await expectReady(page);
    const r = await page.evaluate(async () => {
      type W = { ready: Promise<void>; destroy(): void; step(n?: number): void; readonly contextLost: boolean; readonly stats: { frames: number; liveObjects: number } };
      const Ctor = window.wakefield!.constructor as new (c: unknown, o?: unknown) => W;
      const canvas = document.createElement('canvas');
      Object.assign(canvas.style, { width: '160px', height: '90px' });
      document.body.append(canvas);
      const opts = { clock: 'manual', quality: 'low', hud: false, controls: false };
      const first = new Ctor(canvas, opts);
      await first.ready;
      first.destroy();
      const releasedLost = canvas.getContext('webgl2')!.isContextLost();
      // At once, in the same task (as a framework's remount does), and again after a while.
      const second = new Ctor(canvas, opts);
      await second.ready;
      // ready waits for the context to come back: the instance is whole as soon as it resolves.
      const lostAtReady = second.contextLost;
      second.step(5);
      const secondOk = { lostAtReady, lost: second.contextLost, frames: second.stats.frames, live: second.stats.liveObjects };
      second.destroy();
      await new Promise((res) => setTimeout(res, 200));
      const third = new Ctor(canvas, opts);
      await third.ready;
      await new Promise((res) => setTimeout(res, 200));
      third.step(5);
      const p = new Uint8Array(4);
      const gl = canvas.getContext('webgl2')!;
      gl.readPixels(10, 10, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, p);
      const thirdOk = { lost: third.contextLost, frames: third.stats.frames, pixel: Array.from(p) };
      third.destroy();
      canvas.remove();
      return { releasedLost, secondOk, thirdOk, notice: document.querySelector('.wf-notice')?.textContent ?? null };
    });
    expect(r.releasedLost, 'destroy() gave the context back').toBe(true);
    expect(r.secondOk.lostAtReady, 'ready resolves only once the context is back').toBe(false);
    expect(r.secondOk.lost).toBe(false);
    expect(r.secondOk.frames).toBeGreaterThan(0);
    expect(r.secondOk.live).toBeGreaterThan(10);
    expect(r.thirdOk.lost).toBe(false);
    expect(r.thirdOk.pixel.slice(0, 3).some((c) => c > 20), 'the third draws the scene').toBe(true);
    expect(r.notice, 'no loss notice for a context that was given back on purpose').toBeNull();
  });

  test('destroy() gives the context back; one element survives 40 append/remove cycles of another', async ({ page }) => {
    test.setTimeout(180_000);
    await page.goto('examples/embed.html');
    await page.waitForFunction(() => {
      const el = document.querySelector('wake-field') as El | null;
      return !!el?.wakefield && el.wakefield.stats.frames > 0;
    }, null, { timeout: 60_000 });
    const r = await page.evaluate(async () => {
      const kept = document.querySelector('wake-field') as El;
      const keptCanvas = kept.shadowRoot!.querySelector('canvas')!;
      let lostEvents = 0;
      keptCanvas.addEventListener('webglcontextlost', () => lostEvents++);
      const releasedCanvases: boolean[] = [];
      for (let i = 0; i < 40; i++) {
        const el = document.createElement('wake-field') as El;
        el.setAttribute('model', '../models/boat.obj'); // as the page's own elements: left out, it is looked for beside this page
        el.setAttribute('quality', 'low');
        el.setAttribute('clock', 'manual');
        el.setAttribute('hud', 'false');
        el.style.width = '64px';
        el.style.height = '48px';
        document.body.append(el);
        const canvas = el.shadowRoot!.querySelector('canvas')!;
        const gl = canvas.getContext('webgl2')!;
        await new Promise((res) => setTimeout(res, 0));
        el.remove();
        releasedCanvases.push(gl.isContextLost());
      }
      await new Promise((res) => setTimeout(res, 200));
      kept.wakefield!.step(1);
      return { lostEvents, keptLost: kept.wakefield!.contextLost, released: releasedCanvases.filter(Boolean).length, frames: kept.wakefield!.stats.frames };
    });
    expect(r.released, 'every removed element gave its context back').toBe(40);
    expect(r.lostEvents, 'the mounted element never lost its context').toBe(0);
    expect(r.keptLost).toBe(false);
  });

  test('the context-loss copy is at most 1 s old, and taking it never reads pixels synchronously', async ({ page, open }) => {
    test.setTimeout(180_000);
    await open({ clock: 'manual', quality: 'low', hud: false, simSize: 128 });
    await expectReady(page);
    const r = await page.evaluate(async () => {
      const wf = window.wakefield!;
      const canvas = wf.canvas;
      const gl = canvas.getContext('webgl2')!;
      // Count read-backs into CPU memory (the synchronous kind) apart from those into a
      // pixel-pack buffer (a byte offset as the last argument).
      let syncReads = 0;
      let counting = true;
      const readPixels = gl.readPixels.bind(gl) as (...a: unknown[]) => void;
      (gl as unknown as { readPixels: (...a: unknown[]) => void }).readPixels = (...a: unknown[]) => {
        if (counting && typeof a[6] !== 'number') syncReads++;
        readPixels(...a);
      };
      wf.setBoat({ throttle: 1, rudder: 0.4 });
      // Frames as the real-time loop has them: a step, then back to the event loop. The test
      // keeps its own record of the truth (read outside the count) to date the restored copy.
      const history: Float32Array[] = [];
      const realRead = () => {
        counting = false;
        const h = wf.readWater().height;
        counting = true;
        return h;
      };
      for (let f = 0; f < 100; f++) {
        wf.step(1);
        if (f >= 20) history.push(realRead());
        await new Promise((res) => setTimeout(res, 0));
      }
      const steps = wf.stats.simSteps;
      const ext = gl.getExtension('WEBGL_lose_context')!;
      const lost = new Promise((res) => canvas.addEventListener('webglcontextlost', res, { once: true }));
      ext.loseContext();
      await lost;
      // The browser allows the restore only once the lost event's dispatch is over.
      await new Promise((res) => setTimeout(res, 0));
      const restored = new Promise((res) => canvas.addEventListener('webglcontextrestored', res, { once: true }));
      ext.restoreContext();
      await restored;
      await new Promise((res) => setTimeout(res, 50));
      counting = false;
      const back = wf.readWater().height;
      // Which frame's water came back: the one it matches exactly.
      let match = -1;
      for (let k = history.length - 1; k >= 0; k--) {
        let d = 0;
        for (let c = 0; c < back.length; c++) d = Math.max(d, Math.abs(back[c] - history[k][c]));
        if (d < 1e-6) {
          match = k;
          break;
        }
      }
      return { syncReads, ageSteps: match < 0 ? -1 : history.length - 1 - match, steps, notice: document.querySelector('.wf-notice')?.textContent ?? null };
    });
    expect(r.syncReads, 'no synchronous readPixels on the frame path').toBe(0);
    expect(r.notice, 'the wake came back, it was not reset').toBeNull();
    console.log(`context-loss copy: ${r.ageSteps} steps old at the loss (limit 60)`);
    expect(r.ageSteps, 'the restored water is one the sim had').toBeGreaterThanOrEqual(0);
    expect(r.ageSteps, 'at most 1 s (60 steps) old').toBeLessThanOrEqual(60);
  });
});

test.describe('error names', () => {
  test('every error class keeps its name in the built library and page', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false, seed: -3 });
    const pageError = await page.evaluate(() => (window.wakefieldError as Error).name);
    expect(pageError).toBe('OptionError');
    const names = await page.evaluate(async () => {
      const lib = (await import(new URL('wakefield.js', document.baseURI).href)) as Record<string, new (...a: string[]) => Error> & {
        parseObj(text: string, name: string): unknown;
      };
      let obj = '';
      try {
        lib.parseObj('v 0 0 0\nf 1 2 3\n', 'bad.obj');
      } catch (e) {
        obj = `${(e as Error).name}: ${(e as Error).message}`;
      }
      const out: Record<string, string> = { obj };
      for (const n of ['WakefieldError', 'UnsupportedError', 'ShaderError', 'FramebufferError', 'OptionError', 'SimulationError', 'LoadError']) {
        const e = new lib[n]!('a', 'b', 'c');
        out[n] = `${e.name}|${String(e).split(':')[0]}`;
      }
      return out;
    });
    expect(names.obj).toMatch(/^ObjParseError: bad\.obj:2: /);
    for (const n of ['WakefieldError', 'UnsupportedError', 'ShaderError', 'FramebufferError', 'OptionError', 'SimulationError', 'LoadError']) {
      expect(names[n]).toBe(`${n}|${n}`);
    }
    noCanvasExpected('the page refused its options before making a context');
  });
});
