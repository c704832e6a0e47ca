import { spawn, type ChildProcess } from 'node:child_process';
import { loadavg } from 'node:os';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures.ts';

/**
 * The real-time loop's policy on a busy machine (issue 16; src/governor.ts): two processes spin
 * on this machine's two cores (CDP's CPU throttling would slow only the page's JavaScript, not
 * the software GPU). These check the policy, not speed: the speed goals live in the bench
 * (BENCHMARKS.md), since other work on the machine moves every figure.
 */

/** Two processes that spin until killed. */
function spinners(): ChildProcess[] {
  return [0, 1].map(() => spawn(process.execPath, ['-e', 'for(;;){}'], { stdio: 'ignore' }));
}

interface Window_ {
  fps: number;
  frames: number;
  maxSteps: number;
  stepsPerFrame: number;
  renderScale: number;
  timeScale: number;
  slowed: boolean;
  /** The lowest render and time scale any frame of the window had. */
  minRenderScale: number;
  minTimeScale: number;
}

/** `ms` of the page's own frames: frame rate, most steps in a frame, the policy's state at the end. */
async function watch(page: Page, ms: number): Promise<Window_> {
  return page.evaluate(async (ms) => {
    const wf = window.wakefield!;
    let frames = 0;
    let steps = 0;
    let maxSteps = 0;
    let last = wf.stats.frames;
    let minRenderScale = Infinity;
    let minTimeScale = Infinity;
    const t0 = performance.now();
    await new Promise<void>((done) => {
      const tick = () => {
        const s = wf.stats;
        if (s.frames !== last) {
          last = s.frames;
          frames++;
          steps += s.stepsLastFrame;
          maxSteps = Math.max(maxSteps, s.stepsLastFrame);
          minRenderScale = Math.min(minRenderScale, s.renderScale);
          minTimeScale = Math.min(minTimeScale, s.timeScale);
        }
        if (performance.now() - t0 < ms) requestAnimationFrame(tick);
        else done();
      };
      requestAnimationFrame(tick);
    });
    const s = wf.stats;
    return { fps: (frames * 1000) / (performance.now() - t0), frames, maxSteps, stepsPerFrame: steps / Math.max(1, frames), renderScale: s.renderScale, timeScale: s.timeScale, slowed: s.slowed, minRenderScale, minTimeScale };
  }, ms);
}

/** Polls every 250 ms until `ok` or `ms` pass; returns how long it took (Infinity: never). */
async function within(page: Page, ms: number, ok: (s: { renderScale: number; timeScale: number }) => boolean): Promise<number> {
  const t0 = Date.now();
  while (Date.now() - t0 < ms) {
    const s = await page.evaluate(() => window.wakefield!.stats);
    if (ok(s)) return Date.now() - t0;
    await page.waitForTimeout(250);
  }
  return Infinity;
}

test.describe('real-time loop under load', () => {
  test.describe.configure({ mode: 'serial' });
  // Spinners on both cores: nothing else of this file may run beside it.
  test.setTimeout(120_000);

  test("'auto' chooses its sim before ready: the drive never freezes for a new sim's shaders", async ({ page, open }) => {
    // A new sim's first step compiles its shaders, about 3 s in software rendering; 'auto' used
    // to halve the sim 3 s into the drive, and the picture froze (src/app.ts, chooseSimSize).
    await page.setViewportSize({ width: 1280, height: 720 });
    await open({ hud: false });
    const r = await page.evaluate(async () => {
      const wf = window.wakefield!;
      const size = wf.options.simSize;
      wf.setBoat({ throttle: 1, rudder: 0.3 });
      let last = performance.now();
      let longest = 0;
      let frames = 0;
      const t0 = last;
      await new Promise<void>((done) => {
        const tick = () => {
          const now = performance.now();
          longest = Math.max(longest, now - last);
          last = now;
          frames++;
          if (now - t0 < 8000) requestAnimationFrame(tick);
          else done();
        };
        requestAnimationFrame(tick);
      });
      return { sizeAtReady: size, sizeAfter: wf.options.simSize, longest, frames };
    });
    console.log(`'auto' at ready: sim ${r.sizeAtReady}², after 8 s ${r.sizeAfter}²; longest frame ${r.longest.toFixed(0)} ms of ${r.frames}`);
    // The size chosen at ready is the one the drive keeps (on this machine 128², the floor).
    expect(r.sizeAfter).toBe(r.sizeAtReady);
    expect(r.longest, 'the longest frame of the first 8 s (ms)').toBeLessThan(1000);
  });

  test('the default page at 1280×720 holds 15 fps on a busy machine, at most three steps a frame, says so, and comes back', async ({ page, open }) => {
    await page.setViewportSize({ width: 1280, height: 720 });
    await open({ hud: false });
    await page.evaluate(() => window.wakefield!.setBoat({ throttle: 1, rudder: 0.3 }));
    // Settled on the machine as it is (its own load included), past the seconds in which 'auto'
    // may still halve the sim (src/app.ts): a machine that turns busy mid-drive. What it holds
    // then is the worst any frame of two seconds had, since the policy moves about its target.
    await page.waitForFunction(() => !window.wakefield!.options.autoSim, null, { timeout: 30_000 });
    await page.waitForTimeout(6000);
    const before = await watch(page, 2000);
    const load = spinners();
    let busy: Window_;
    try {
      await page.waitForTimeout(5000);
      busy = await watch(page, 4000);
    } finally {
      for (const p of load) p.kill();
    }
    const back = await within(page, 10_000, (s) => s.renderScale >= before.minRenderScale * 0.99 && s.timeScale >= before.minTimeScale * 0.99);
    const after = await watch(page, 1000);
    console.log(`load ${loadavg()[0].toFixed(2)}; before ${JSON.stringify(before)}; busy ${JSON.stringify(busy)}; back in ${back} ms; after ${JSON.stringify(after)}`);
    expect(busy.fps, 'fps while busy').toBeGreaterThanOrEqual(15);
    expect(busy.maxSteps, 'most steps in a frame').toBeLessThanOrEqual(3);
    // The policy at work, and stats says so: a lower render scale, and below 20 fps time slowed
    // (src/governor.ts: between 20 and 30 fps the simulation keeps its speed).
    expect(busy.renderScale).toBeLessThan(0.5);
    if (busy.fps < 20) {
      expect(busy.slowed).toBe(true);
      expect(busy.timeScale).toBeLessThan(1);
    }
    expect(back, 'ms until back where it was before the load').toBeLessThan(10_000);
  });

  test('a page that holds full quality when the machine is free gives it up under load and is back within 10 s', async ({ page, open }) => {
    // Small, with the springs' cheap step: on this machine it runs at full quality when idle.
    await page.setViewportSize({ width: 480, height: 270 });
    await open({ hud: false, quality: 'low', waves: 'springs' });
    await page.evaluate(() => window.wakefield!.setBoat({ throttle: 1, rudder: 0.3 }));
    const full = (s: { renderScale: number; timeScale: number }) => s.renderScale === 0.5 && s.timeScale === 1;
    expect(await within(page, 15_000, full), 'full quality on the free machine').toBeLessThan(15_000);
    const load = spinners();
    let busy: Window_;
    try {
      await page.waitForTimeout(4000);
      busy = await watch(page, 2000);
    } finally {
      for (const p of load) p.kill();
    }
    const back = await within(page, 10_000, full);
    console.log(`load ${loadavg()[0].toFixed(2)}; busy ${JSON.stringify(busy)}; back in ${back} ms`);
    // Within the loaded window, not only at its end: the governor tries one step sharper every
    // 2 s and may end a window on that try (seen once: scale 0.31 within it, full at its end).
    expect(busy.minRenderScale < 0.5 || busy.minTimeScale < 1, 'something given up under load').toBe(true);
    expect(busy.maxSteps).toBeLessThanOrEqual(3);
    expect(back, 'ms until full quality again').toBeLessThan(10_000);
  });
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
