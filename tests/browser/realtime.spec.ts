import type { Page } from '@playwright/test';
import { test, expect } from './fixtures.ts';
import { MIN_SCALE } from '../../src/governor.ts';

/**
 * The real-time loop's policy (src/governor.ts) on the real page, under a virtual clock: the
 * page runs with Playwright's fake timers (page.clock), and the test moves time on by one
 * frame's length at a time, so every frame lasts what a modelled machine says it does, whatever
 * this machine is doing meanwhile. These check the policy, not speed: the speed goals live in
 * the bench (BENCHMARKS.md). The governor's rules are unit-tested (tests/unit/governor.spec.ts);
 * these tie the page's loop to them.
 */

/**
 * A machine whose frame costs `fixedMs` plus `pixelMs` at the quality's own render scale,
 * scaling with the pixels drawn (the render scale squared over the quality's).
 */
interface Machine {
  fixedMs: number;
  pixelMs: number;
}

/** A frame's length on `machine` at render scale `scale`, in the fake clock's whole milliseconds. */
const frameMsOn = (machine: Machine, scale: number, fullScale: number): number => Math.round(machine.fixedMs + machine.pixelMs * (scale / fullScale) ** 2);

interface Window_ {
  frames: number;
  fps: number;
  maxSteps: number;
  stepsPerFrame: number;
  renderScale: number;
  timeScale: number;
  slowed: boolean;
  minRenderScale: number;
  minTimeScale: number;
}

/**
 * Runs the page for `ms` of virtual time on `machine`: each frame, the clock moves on by the
 * frame's modelled length, which fires the page's one pending requestAnimationFrame.
 */
async function drive(page: Page, machine: Machine, ms: number, fullScale: number): Promise<Window_> {
  let t = 0, frames = 0, steps = 0, maxSteps = 0, minRenderScale = Infinity, minTimeScale = Infinity;
  let s = await page.evaluate(() => window.wakefield!.stats);
  const start = s.frames;
  while (t < ms) {
    const frameMs = frameMsOn(machine, s.renderScale, fullScale);
    await page.clock.fastForward(frameMs);
    t += frameMs;
    s = await page.evaluate(() => window.wakefield!.stats);
    frames = s.frames - start;
    steps += s.stepsLastFrame;
    maxSteps = Math.max(maxSteps, s.stepsLastFrame);
    minRenderScale = Math.min(minRenderScale, s.renderScale);
    minTimeScale = Math.min(minTimeScale, s.timeScale);
  }
  return { frames, fps: (frames * 1000) / t, maxSteps, stepsPerFrame: steps / Math.max(1, frames), renderScale: s.renderScale, timeScale: s.timeScale, slowed: s.slowed, minRenderScale, minTimeScale };
}

/** Virtual ms until the page is back at `fullScale` and real time, at most `ms`; Infinity if never. */
async function backWithin(page: Page, machine: Machine, ms: number, fullScale: number): Promise<number> {
  let t = 0;
  while (t <= ms) {
    const s = await page.evaluate(() => window.wakefield!.stats);
    if (s.renderScale === fullScale && s.timeScale === 1) return t;
    const frameMs = frameMsOn(machine, s.renderScale, fullScale);
    await page.clock.fastForward(frameMs);
    t += frameMs;
  }
  return Infinity;
}

/**
 * Stops the page's clock (it ran with real time until now) a little ahead of the page's now
 * (a busy machine may take that long to answer); time then moves only when told.
 */
async function pause(page: Page): Promise<void> {
  for (let margin = 1000; ; margin *= 4) {
    const now = await page.evaluate(() => Date.now());
    try {
      await page.clock.pauseAt(now + margin);
      return;
    } catch (e) {
      // Real time ran past the mark before the call arrived: aim further ahead.
      if (!/past/.test(String(e)) || margin > 60_000) throw e;
    }
  }
}

test.describe('real-time loop policy', () => {
  // Every virtual frame is a round trip to the page: a loaded machine answers slowly.
  test.setTimeout(300_000);
  test.beforeEach(async ({ page }) => {
    // Fake timers from the first script on: they run with real time until the test pauses them.
    await page.clock.install();
  });

  test('fixed steps: one step a 60 Hz frame, and step(n) runs exactly n', async ({ page, open }) => {
    await open({ quality: 'low', hud: false });
    await pause(page);
    // The pause's jump is one long frame, which slows time for a moment: 2 s at 60 Hz first.
    await drive(page, { fixedMs: 1000 / 60, pixelMs: 0 }, 2000, 0.5);
    const a = await page.evaluate(() => window.wakefield!.stats);
    expect(a.timeScale).toBe(1);
    // Whole milliseconds (the fake clock's unit), 16 or 17 at a time: a second in 60 frames.
    for (let i = 0; i < 60; i++) await page.clock.fastForward(Math.round(((i + 1) * 1000) / 60) - Math.round((i * 1000) / 60));
    const b = await page.evaluate(() => {
      const wf = window.wakefield!;
      const running = wf.stats;
      wf.stop();
      const before = wf.stats.simSteps;
      wf.step(7);
      return { ...running, delta: wf.stats.simSteps - before };
    });
    console.log(`one virtual second at 60 Hz: ${b.frames - a.frames} frames, ${b.simSteps - a.simSteps} steps`);
    expect(b.frames - a.frames).toBe(60);
    expect(Math.abs(b.simSteps - a.simSteps - 60)).toBeLessThanOrEqual(1);
    expect(b.delta).toBe(7);
  });

  test('a machine whose frames cost what their pixels do: the page gives up sharpness, holds 30 fps at real time, and is sharp again within 10 s once free', async ({ page, open }) => {
    await page.setViewportSize({ width: 480, height: 270 });
    await open({ hud: false, quality: 'low', waves: 'springs' });
    await page.evaluate(() => window.wakefield!.setBoat({ throttle: 1, rudder: 0.3 }));
    await pause(page);
    const full = 0.5; // 'low''s own render scale
    const free: Machine = { fixedMs: 14, pixelMs: 6 };
    const busy: Machine = { fixedMs: 12, pixelMs: 100 };
    const before = await drive(page, free, 3000, full);
    const loaded = await drive(page, busy, 8000, full);
    const settled = await drive(page, busy, 2000, full);
    const back = await backWithin(page, free, 10_000, full);
    console.log(`free ${JSON.stringify(before)}; busy ${JSON.stringify(loaded)}; settled ${JSON.stringify(settled)}; back in ${back} virtual ms`);
    expect(before.renderScale).toBe(full);
    expect(before.timeScale).toBe(1);
    expect(loaded.maxSteps, 'most steps in a frame').toBeLessThanOrEqual(3);
    // Pixels are what cost here, so sharpness goes and the simulation keeps its speed.
    expect(settled.renderScale).toBeLessThan(full);
    expect(settled.fps).toBeGreaterThanOrEqual(28);
    expect(settled.timeScale).toBe(1);
    expect(settled.slowed).toBe(false);
    expect(back, 'virtual ms until sharp again').toBeLessThan(10_000);
  });

  test('a machine too slow at any size: at most three steps a frame, time slowed below 20 fps and said so, back to real time once free', async ({ page, open }) => {
    await page.setViewportSize({ width: 480, height: 270 });
    await open({ hud: false, quality: 'low', waves: 'springs' });
    await page.evaluate(() => window.wakefield!.setBoat({ throttle: 1 }));
    await pause(page);
    const full = 0.5;
    // 120 ms a frame whatever its size (a software renderer whose steps and vertices cost the same at any scale).
    const slow: Machine = { fixedMs: 120, pixelMs: 0 };
    const free: Machine = { fixedMs: 14, pixelMs: 6 };
    const loaded = await drive(page, slow, 6000, full);
    const back = await backWithin(page, free, 10_000, full);
    console.log(`slow ${JSON.stringify(loaded)}; back in ${back} virtual ms`);
    expect(loaded.maxSteps, 'most steps in a frame').toBeLessThanOrEqual(3);
    expect(loaded.stepsPerFrame).toBeLessThanOrEqual(3);
    expect(loaded.slowed).toBe(true);
    expect(loaded.timeScale).toBeLessThan(1);
    // A blurrier picture buys nothing on this machine, so the governor does not keep it at its floor.
    expect(loaded.renderScale).toBeGreaterThan(full * MIN_SCALE);
    expect(back, 'virtual ms until real time at full sharpness').toBeLessThan(10_000);
  });
});

test("'auto' chooses its sim before ready: the drive never rebuilds the sim", async ({ page, open }) => {
  // A new sim's first step compiles its shaders, about 3 s in software rendering; 'auto' used
  // to halve the sim 3 s into the drive, and the picture froze (src/app.ts, chooseSimSize).
  // What matters is that nothing is rebuilt once the drive starts: the size at ready is the one
  // after 8 s of driving, and no shader program is linked meanwhile, however fast this machine is.
  await page.addInitScript(() => {
    const link = WebGL2RenderingContext.prototype.linkProgram;
    (window as unknown as { links: number }).links = 0;
    WebGL2RenderingContext.prototype.linkProgram = function (this: WebGL2RenderingContext, p: WebGLProgram) {
      (window as unknown as { links: number }).links++;
      return link.call(this, p);
    };
  });
  await page.setViewportSize({ width: 640, height: 360 });
  await open({ hud: false });
  const r = await page.evaluate(async () => {
    const wf = window.wakefield!;
    const links = () => (window as unknown as { links: number }).links;
    const size = wf.options.simSize;
    const linked = links();
    wf.setBoat({ throttle: 1, rudder: 0.3 });
    await new Promise((res) => setTimeout(res, 8000));
    return { sizeAtReady: size, sizeAfter: wf.options.simSize, linkedAtReady: linked, linkedAfter: links(), frames: wf.stats.frames };
  });
  console.log(`'auto' at ready: sim ${r.sizeAtReady}², after 8 s ${r.sizeAfter}²; programs linked ${r.linkedAtReady} by ready, ${r.linkedAfter} after; ${r.frames} frames`);
  expect(r.sizeAfter).toBe(r.sizeAtReady);
  expect(r.linkedAtReady).toBeGreaterThan(0);
  expect(r.linkedAfter).toBe(r.linkedAtReady);
  expect(r.frames).toBeGreaterThan(1);
});

test("the real-time page's read-backs log no performance warnings, and the water copy still arrives", async ({ page, open }) => {
  // The hull's probe and the context-loss copy read back through pixel-pack buffers. Chromium
  // logs "READ-usage buffer was written, then fenced, but written again before being read back"
  // whenever such a buffer is written again while it holds an unused shadow copy, which here
  // was every step (src/gl/readback.ts; docs/performance.md, "Read-backs").
  const warnings: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'warning' && /READ-usage|read back|readback/i.test(m.text())) warnings.push(m.text());
  });
  await page.setViewportSize({ width: 480, height: 270 });
  await open({ hud: false, quality: 'low', simSize: 128 });
  await page.evaluate(() => window.wakefield!.setBoat({ throttle: 1, rudder: 0.3 }));
  // Four copies' worth of steps (one every 30), then time for the last one to come back.
  await page.waitForFunction(() => window.wakefield!.stats.simSteps >= 120, null, { timeout: 60_000 });
  await page.waitForTimeout(500);
  const r = await page.evaluate(async () => {
    const wf = window.wakefield!;
    const steps = wf.stats.simSteps;
    wf.stop();
    // The copy a lost context falls back on: readWater() under a lost context gives it.
    const ext = wf.canvas.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
    const lost = new Promise((res) => wf.canvas.addEventListener('webglcontextlost', res, { once: true }));
    ext.loseContext();
    await lost;
    const w = wf.readWater();
    let peak = 0;
    for (const h of w.height) peak = Math.max(peak, Math.abs(h));
    (window as unknown as { loseExt: WEBGL_lose_context }).loseExt = ext;
    return { steps, peak, finite: Number.isFinite(wf.boat.heaveM) };
  });
  await page.evaluate(async () => {
    const canvas = window.wakefield!.canvas;
    const restored = new Promise((res) => canvas.addEventListener('webglcontextrestored', res, { once: true }));
    (window as unknown as { loseExt: WEBGL_lose_context }).loseExt.restoreContext();
    await restored;
  });
  console.log(`steps ${r.steps}; the copy's highest wave ${r.peak.toFixed(3)} m; warnings ${warnings.length}`);
  // After a few seconds at full throttle the copy holds the wake (the first one is made 30 steps in).
  expect(r.peak, "the copy's highest wave (m)").toBeGreaterThan(0.01);
  expect(r.finite).toBe(true);
  expect(warnings).toEqual([]);
});
