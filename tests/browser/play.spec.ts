import { GRAVITY_MPS2 } from '../../src/math/physics.ts';
import type { Page } from '@playwright/test';
import { rolldown } from 'rolldown';
import { test, expect, expectReady, loseContext, noCanvasExpected, restoreContext } from './fixtures.ts';

// The page people play with: the settings panel driven by real clicks, a gamepad (a stand-in
// for navigator.getGamepads with the standard mapping) against the keys, and the sound, heard
// by rendering its graph offline (src/audio/synth.ts on an OfflineAudioContext, fed the engine
// states src/audio/engine.ts makes) and watched on the page (no context before a gesture or
// with sound=off; suspended with the page hidden; closed by destroy()). Figures are logged.
// The pages run the springs: the wave mode is not what these test, and the springs' first frame
// costs a fraction of the dispersive step's under the software renderer (docs/testing.md).

const G = GRAVITY_MPS2;
type WF = NonNullable<Window['wakefield']>;

async function run<T>(page: Page, script: (wf: WF, arg: never) => T, arg?: unknown): Promise<T> {
  return page.evaluate(`(${script.toString()})(window.wakefield, ${JSON.stringify(arg ?? null)})`) as Promise<T>;
}

/** 4σ of seaHeightAt over 50 × 50 points 4 m apart in four squares far from the boat, at one time. */
function significantHeight(wf: WF): number {
  let sum = 0, sum2 = 0, count = 0;
  for (let k = 0; k < 4; k++) {
    const cx = -600 + 400 * k, cz = 400 - 300 * k;
    for (let j = 0; j < 50; j++) for (let i = 0; i < 50; i++) {
      const h = wf.seaHeightAt(cx + i * 4, cz + j * 4);
      sum += h;
      sum2 += h * h;
      count++;
    }
  }
  const mean = sum / count;
  return 4 * Math.sqrt(sum2 / count - mean * mean);
}

test.describe('settings panel', () => {
  test('wind 5 → 12 by clicks: the sea follows 0.21·U²/g, the URL follows, the boat and the wake survive; a reload keeps it', async ({ page, open }) => {
    test.setTimeout(300_000);
    await open({ clock: 'manual', quality: 'low', simSize: 64, waves: 'springs', wind: 5, seed: 3 });
    await expectReady(page);
    const before = await run(page, (wf) => {
      wf.setBoat({ throttle: 1 });
      wf.step(150);
      const w = wf.readWater();
      (window as unknown as { waterBefore: Float32Array }).waterBefore = w.height;
      return { boat: wf.boat, timeS: wf.timeS, wakeMax: Math.max(...Array.from(w.height, Math.abs)) };
    });
    const hs5 = await page.evaluate(`(${significantHeight.toString()})(window.wakefield)`) as number;
    expect(before.wakeMax).toBeGreaterThan(0.01);

    await expect(page.locator('.wf-settings')).toBeHidden();
    await page.locator('.wf-settings-button').click();
    await expect(page.locator('.wf-settings')).toBeVisible();
    const more = page.locator('.wf-setting-wind .wf-more');
    for (let i = 0; i < 7; i++) await more.click();
    await expect(page.locator('.wf-setting-wind .wf-settings-value')).toHaveText('12 m/s');
    await page.waitForFunction(() => window.wakefield?.options.wind === 12 && document.documentElement.dataset.state === 'ready', null, { timeout: 60_000 });
    expect(new URL(page.url()).searchParams.get('wind')).toBe('12');
    // The other parameters are kept.
    expect(new URL(page.url()).searchParams.get('clock')).toBe('manual');

    const after = await run(page, (wf) => {
      const w = wf.readWater();
      const old = (window as unknown as { waterBefore: Float32Array }).waterBefore;
      let diff = 0;
      for (let i = 0; i < old.length; i++) diff = Math.max(diff, Math.abs(w.height[i]! - old[i]!));
      return { boat: wf.boat, timeS: wf.timeS, size: w.height.length, sizeBefore: old.length, diff };
    });
    expect(after.timeS, 'the clock goes on through the rebuild').toBe(before.timeS);
    for (const f of ['x', 'z', 'headingRad', 'speedMps', 'throttle', 'rudder'] as const) expect(after.boat[f], f).toBe(before.boat[f]);
    expect(after.size).toBe(after.sizeBefore);
    expect(after.diff, 'the wake, read back after the rebuild').toBeLessThan(1e-6);

    const hs12 = await page.evaluate(`(${significantHeight.toString()})(window.wakefield)`) as number;
    const want = (u: number) => (0.21 * u * u) / G;
    console.log(`panel: 4σ at wind 5 ${hs5.toFixed(3)} m (0.21·U²/g ${want(5).toFixed(3)}), at wind 12 ${hs12.toFixed(3)} m (${want(12).toFixed(3)}, ×${(hs12 / want(12)).toFixed(3)}); boat at (${after.boat.x.toFixed(2)}, ${after.boat.z.toFixed(2)}) both sides of the rebuild; the wake's largest change ${after.diff}`);
    expect(Math.abs(hs5 / want(5) - 1)).toBeLessThan(0.2);
    expect(Math.abs(hs12 / want(12) - 1)).toBeLessThan(0.2);

    // Live settings: the camera, without a rebuild.
    const frames = await run(page, (wf) => wf.stats.frames);
    await page.locator('.wf-setting-camera select').selectOption('first');
    expect(await run(page, (wf) => wf.camera.mode)).toBe('first');
    expect(await run(page, (wf) => wf.stats.frames)).toBeGreaterThanOrEqual(frames);
    expect(new URL(page.url()).searchParams.get('camera')).toBe('first');

    await page.reload();
    await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading', null, { timeout: 60_000 });
    await expectReady(page);
    expect(await run(page, (wf) => [wf.options.wind, wf.options.windFromDeg, wf.options.camera, wf.options.seed])).toEqual([12, 225, 'first', 3]);
    await page.keyboard.press('KeyO');
    await expect(page.locator('.wf-settings')).toBeVisible();
    await expect(page.locator('.wf-setting-wind input')).toHaveValue('12');
    await expect(page.locator('.wf-setting-camera select')).toHaveValue('first');
    await page.keyboard.press('Escape');
    await expect(page.locator('.wf-settings')).toBeHidden();
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('wakefield');
  });

  test('closed, the panel takes no keys from the boat; with hud=false there is none', async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', simSize: 64, waves: 'springs' });
    await expectReady(page);
    await page.locator('canvas').focus();
    await page.keyboard.down('KeyW');
    await page.keyboard.down('KeyA');
    await run(page, (wf) => wf.step(30));
    await page.keyboard.up('KeyW');
    await page.keyboard.up('KeyA');
    const b = await run(page, (wf) => wf.boat);
    expect(b.throttle).toBeGreaterThan(0.3);
    expect(b.rudder).toBeLessThan(-0.5);
    await expect(page.locator('.wf-help')).toContainText('settings');
    await open({ clock: 'manual', quality: 'low', simSize: 64, waves: 'springs', hud: false });
    await expectReady(page);
    await page.locator('canvas').focus();
    await page.keyboard.press('KeyO');
    expect(await page.locator('.wf-settings, .wf-page-buttons').count()).toBe(0);
  });
});

/** A standard-mapping pad in place of navigator.getGamepads: window.pad, connected by window.padOn. */
function fakeGamepad(): void {
  const buttons = Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 }));
  const pad = { id: 'Test pad (STANDARD GAMEPAD)', index: 0, connected: true, mapping: 'standard', timestamp: 0, axes: [0, 0, 0, 0], buttons, vibrationActuator: null };
  const w = window as unknown as { pad: typeof pad; padOn: boolean };
  w.pad = pad;
  w.padOn = false;
  Object.defineProperty(Navigator.prototype, 'getGamepads', { configurable: true, value: () => [w.padOn ? pad : null, null, null, null] });
}

test.describe('gamepad', () => {
  test('the pad turns and drives the boat exactly as the keys do; the dead zone holds the rudder at 0; the help shows the pad', async ({ page, open }) => {
    test.setTimeout(240_000);
    await page.addInitScript(fakeGamepad);
    const opts = { clock: 'manual', quality: 'low', simSize: 64, waves: 'springs' };
    // Full tilt left and the right trigger, then full right alone, then a stick at rest.
    const phases = [90, 45, 60];
    await open(opts);
    await expectReady(page);
    await page.locator('canvas').focus();
    const keys = [['KeyA', 'KeyW'], ['KeyD'], []];
    const byKeys = [];
    for (let p = 0; p < phases.length; p++) {
      for (const k of keys[p]!) await page.keyboard.down(k);
      await run(page, (wf, n: number) => wf.step(n), phases[p]);
      for (const k of keys[p]!) await page.keyboard.up(k);
      byKeys.push(await run(page, (wf) => wf.boat));
    }

    await open(opts);
    await expectReady(page);
    await expect(page.locator('.wf-help-pad')).toBeHidden();
    const byPad = [];
    const sticks = [{ x: -1, rt: 1 }, { x: 1, rt: 0 }, { x: 0.12, rt: 0 }];
    for (let p = 0; p < phases.length; p++) {
      byPad.push(await run(page, (wf, a: { x: number; rt: number; n: number }) => {
        const w = window as unknown as { pad: { axes: number[]; buttons: { pressed: boolean; value: number }[] }; padOn: boolean };
        // As a browser does once a pad is used on the page.
        if (!w.padOn) window.dispatchEvent(new Event('gamepadconnected'));
        w.padOn = true;
        w.pad.axes[0] = a.x;
        w.pad.buttons[7]!.value = a.rt;
        w.pad.buttons[7]!.pressed = a.rt > 0;
        wf.step(a.n);
        return wf.boat;
      }, { ...sticks[p], n: phases[p] }));
    }
    console.log(`gamepad against keys: ${byPad.map((b) => `(${b.x.toFixed(3)}, ${b.z.toFixed(3)}, ${b.headingRad.toFixed(4)} rad, ${b.speedMps.toFixed(3)} m/s, rudder ${b.rudder.toFixed(3)})`).join(' ')}`);
    for (let p = 0; p < phases.length; p++) {
      for (const f of ['x', 'z', 'headingRad', 'speedMps', 'throttle', 'rudder'] as const) expect(byPad[p]![f], `phase ${p}: ${f}`).toBe(byKeys[p]![f]);
    }
    expect(byPad[0]!.headingRad).toBeGreaterThan(0.05); // a left turn
    expect(byPad[0]!.throttle).toBeGreaterThan(0.9);

    // A stick off centre by less than the dead zone leaves a centred rudder where it is.
    const rest = await run(page, (wf) => {
      const w = window as unknown as { pad: { axes: number[]; buttons: { pressed: boolean; value: number }[] } };
      w.pad.axes[0] = -0.15;
      w.pad.axes[2] = 0.1;
      w.pad.buttons[7]!.value = 0;
      const yaw = wf.camera.yawRad;
      wf.step(60);
      return { rudder: wf.boat.rudder, yaw: wf.camera.yawRad - yaw };
    });
    expect(rest.rudder).toBe(0);
    expect(rest.yaw).toBe(0);
    await expect(page.locator('.wf-help-pad')).toBeAttached();
    // Start shows the help, with the pad's controls; A switches the camera.
    const press = (i: number) => run(page, (wf, b: number) => {
      const w = window as unknown as { pad: { buttons: { pressed: boolean; value: number }[] } };
      w.pad.buttons[b] = { pressed: true, value: 1 };
      wf.step(1);
      w.pad.buttons[b] = { pressed: false, value: 0 };
      wf.step(1);
      return wf.camera.mode;
    }, i);
    await press(9);
    await expect(page.locator('.wf-help')).toBeVisible();
    await expect(page.locator('.wf-help-pad')).toBeVisible();
    await expect(page.locator('.wf-help-pad')).toContainText('Left stick');
    expect(await press(0)).toBe('first');
  });
});

/** The audio modules, bundled for the page (they have no DOM and no GL). */
async function audioBundle(): Promise<string> {
  const bundle = await rolldown({ input: 'tests/browser/audio-entry.ts', logLevel: 'silent' });
  const { output } = await bundle.generate({ format: 'iife', name: 'boatAudio' });
  return output[0].code;
}

test.describe('sound', () => {
  test('offline: the motor rises with throttle, the rush with speed, a slap when the hull drops onto a wave', async ({ page }) => {
    test.setTimeout(120_000);
    await page.addScriptTag({ content: await audioBundle() });
    const r = await page.evaluate(async () => {
      type Audio = typeof import('./audio-entry.ts');
      const A = (window as unknown as { boatAudio: Audio }).boatAudio;
      const SR = 22050, FPS = 60;
      interface Segment { s: number; throttle: number; speed: number; heave?: (t: number) => number; pitch?: (t: number) => number }
      // Renders the graph fed the engine states of a ride, one a frame, like the page's loop.
      const render = async (segments: Segment[], solo: 'motor' | 'rush' | 'slap' | null) => {
        const total = segments.reduce((a, g) => a + g.s, 0);
        const ctx = new OfflineAudioContext(1, Math.round(total * SR), SR);
        const graph = A.buildBoatSound(ctx);
        graph.output.connect(ctx.destination);
        if (solo) for (const v of ['motor', 'rush', 'slap'] as const) if (v !== solo) graph[v].disconnect();
        graph.start(0);
        const engine = new A.EngineModel();
        let t = 0, slaps = 0;
        const slapTimes: number[] = [];
        for (const g of segments) {
          const end = t + g.s;
          for (; t < end - 1e-9; t += 1 / FPS) {
            const s = engine.step(g.throttle, g.speed, g.heave?.(t) ?? 0, g.pitch?.(t) ?? 0, 1 / FPS);
            if (s.slap > 0) {
              slaps++;
              slapTimes.push(t);
            }
            graph.apply(s, t);
          }
        }
        const buf = await ctx.startRendering();
        return { x: buf.getChannelData(0), slaps, slapTimes };
      };
      const rms = (x: Float32Array, from: number, to: number) => {
        let s = 0;
        const a = Math.round(from * SR), b = Math.round(to * SR);
        for (let i = a; i < b; i++) s += x[i]! * x[i]!;
        return Math.sqrt(s / (b - a));
      };
      // The fundamental by normalised autocorrelation, 20 … 400 Hz: the shortest lag whose
      // correlation is within 10 % of the best (so not a multiple of the period).
      const fundamental = (x: Float32Array, from: number, to: number) => {
        const a = Math.round(from * SR), n = Math.round((to - from) * SR);
        const lo = Math.floor(SR / 400), hi = Math.ceil(SR / 20);
        const r: number[] = [];
        for (let lag = lo; lag <= hi; lag++) {
          let xy = 0, xx = 0, yy = 0;
          for (let i = 0; i < n - hi; i++) {
            const p = x[a + i]!, q = x[a + i + lag]!;
            xy += p * q;
            xx += p * p;
            yy += q * q;
          }
          r.push(xy / Math.sqrt(xx * yy || 1));
        }
        const best = Math.max(...r);
        for (let i = 1; i < r.length - 1; i++) if (r[i]! >= 0.9 * best && r[i]! >= r[i - 1]! && r[i]! >= r[i + 1]!) return SR / (lo + i);
        return SR / (lo + r.indexOf(best));
      };

      // The motor alone: idle at rest, then full throttle at full speed.
      const motor = await render([{ s: 1.5, throttle: 0, speed: 0 }, { s: 2.5, throttle: 1, speed: 12.3 }], 'motor');
      const idleHz = fundamental(motor.x, 1.0, 1.5), fullHz = fundamental(motor.x, 3.4, 4.0);
      // The rush alone, at speeds 0, 3, 6, 9 and 12 m/s.
      const speeds = [0, 3, 6, 9, 12];
      const rush = await render(speeds.map((v) => ({ s: 1, throttle: 0.5, speed: v })), 'rush');
      const rushRms = speeds.map((_, i) => rms(rush.x, i + 0.5, i + 1));
      // The whole mix over a ride: level, a slow rise on a swell, then the bow drops 0.3 m at
      // 1.2 m/s and stops on the water at 2.05 s.
      const drop = (t: number) => (t < 1 ? 0 : t < 1.5 ? (t - 1) * 0.6 : t < 1.8 ? 0.3 : t < 2.05 ? 0.3 - (t - 1.8) * 1.2 : 0);
      const ride = await render([{ s: 3, throttle: 0.4, speed: 5, heave: drop }], null);
      const win = 0.01;
      const levels = (from: number, to: number) => {
        const out: number[] = [];
        for (let t = from; t < to; t += win) out.push(rms(ride.x, t, t + win));
        return out;
      };
      const calm = levels(1.0, 1.95).sort((p, q) => p - q);
      const slapPeak = Math.max(...levels(2.0, 2.2));
      // A gentle swell (2.5 m high, 6 s) rocks the hull without a slap.
      const swell = await render([{ s: 12, throttle: 0.4, speed: 5, heave: (t) => 0.25 * Math.sin((2 * Math.PI * t) / 6), pitch: (t) => 0.03 * Math.cos((2 * Math.PI * t) / 6) }], null);
      return { idleHz, fullHz, rushRms, slaps: ride.slaps, slapTimes: ride.slapTimes, calmMedian: calm[calm.length >> 1]!, slapPeak, swellSlaps: swell.slaps };
    });
    console.log(`sound offline: motor fundamental idle ${r.idleHz.toFixed(1)} Hz, full ${r.fullHz.toFixed(1)} Hz (×${(r.fullHz / r.idleHz).toFixed(2)}); rush RMS at 0/3/6/9/12 m/s ${r.rushRms.map((v) => v.toFixed(4)).join(' / ')}; slap at ${r.slapTimes.map((t) => t.toFixed(3)).join(', ')} s, 10 ms peak ${r.slapPeak.toFixed(4)} against a median ${r.calmMedian.toFixed(4)} before (×${(r.slapPeak / r.calmMedian).toFixed(1)}); slaps on a gentle swell ${r.swellSlaps}`);
    expect(r.idleHz).toBeGreaterThan(25);
    expect(r.idleHz).toBeLessThan(35);
    expect(r.fullHz / r.idleHz).toBeGreaterThanOrEqual(2.5);
    expect(r.rushRms[0]).toBeLessThan(1e-3);
    for (let i = 1; i < r.rushRms.length; i++) expect(r.rushRms[i]!).toBeGreaterThan(r.rushRms[i - 1]! * 1.2);
    expect(r.slaps).toBe(1);
    expect(r.slapTimes[0]!).toBeGreaterThan(2.0);
    expect(r.slapTimes[0]!).toBeLessThan(2.1);
    expect(r.slapPeak).toBeGreaterThan(3 * r.calmMedian);
    expect(r.swellSlaps).toBe(0);
  });

  test('on the page: no context before a gesture or with sound=off, default off under the manual clock; suspended when hidden; destroy() closes it', async ({ page, open }) => {
    test.setTimeout(180_000);
    await page.addInitScript(() => {
      const w = window as unknown as { audioMade: number };
      w.audioMade = 0;
      const Base = window.AudioContext;
      window.AudioContext = class extends Base {
        constructor(o?: AudioContextOptions) {
          super(o);
          w.audioMade++;
        }
      };
    });
    const made = () => page.evaluate(() => (window as unknown as { audioMade: number }).audioMade);
    await open({ clock: 'manual', quality: 'low', simSize: 64, waves: 'springs' });
    await expectReady(page);
    expect(await run(page, (wf) => [wf.options.sound, wf.sound.state])).toEqual(['off', 'off']);
    await page.locator('canvas').click();
    expect(await made()).toBe(0);

    await open({ clock: 'manual', quality: 'low', simSize: 64, waves: 'springs', sound: 'off' });
    await page.locator('canvas').click();
    await page.keyboard.press('KeyW');
    expect(await made()).toBe(0);
    expect(await run(page, (wf) => wf.sound.state)).toBe('off');

    await open({ clock: 'manual', quality: 'low', simSize: 64, waves: 'springs', sound: 'on' });
    await expectReady(page);
    await run(page, (wf) => wf.step(10));
    expect(await run(page, (wf) => [wf.sound.state, wf.sound.context === null])).toEqual(['waiting', true]);
    expect(await made()).toBe(0);
    await page.locator('canvas').click();
    await page.waitForFunction(() => window.wakefield!.sound.state === 'running');
    expect(await made()).toBe(1);
    await page.evaluate(() => {
      Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => 'hidden' });
      document.dispatchEvent(new Event('visibilitychange'));
    });
    await page.waitForFunction(() => window.wakefield!.sound.context!.state === 'suspended');
    await page.evaluate(() => {
      Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => 'visible' });
      document.dispatchEvent(new Event('visibilitychange'));
    });
    await page.waitForFunction(() => window.wakefield!.sound.state === 'running');
    // The mute button, on the page.
    await page.locator('.wf-mute').click();
    await page.waitForFunction(() => window.wakefield!.sound.context!.state === 'suspended');
    expect(new URL(page.url()).searchParams.get('sound')).toBe('off');
    await page.locator('.wf-mute').click();
    await page.waitForFunction(() => window.wakefield!.sound.state === 'running');
    noCanvasExpected('destroyed to see its audio context closed');
    await page.evaluate(() => {
      const wf = window.wakefield!;
      (window as unknown as { ctx: AudioContext }).ctx = wf.sound.context!;
      wf.destroy();
    });
    await page.waitForFunction(() => (window as unknown as { ctx: AudioContext }).ctx.state === 'closed');
    expect(await run(page, (wf) => wf.sound.state)).toBe('closed');
  });

  test('under the real-time clock the sound follows the loop: stop() and a lost context suspend it, start() and the restore resume it', async ({ page, open }) => {
    test.setTimeout(180_000);
    await open({ quality: 'low', simSize: 64, waves: 'springs', sound: 'on', hud: false });
    await expectReady(page);
    await page.locator('canvas').click();
    await page.waitForFunction(() => window.wakefield!.sound.state === 'running' && window.wakefield!.running);
    // No frames come while the loop is stopped: the engine's last note must not hold on.
    await run(page, (wf) => wf.stop());
    await page.waitForFunction(() => window.wakefield!.sound.state === 'suspended');
    await run(page, (wf) => wf.start());
    await page.waitForFunction(() => window.wakefield!.sound.state === 'running' && window.wakefield!.running);
    await loseContext(page);
    await page.waitForFunction(() => window.wakefield!.sound.state === 'suspended');
    expect(await run(page, (wf) => [wf.contextLost, wf.running])).toEqual([true, false]);
    await restoreContext(page);
    await page.waitForFunction(() => window.wakefield!.sound.state === 'running' && window.wakefield!.running);
  });
});
