// npm run bench's real-time parts: the page as a user gets it, its own
// requestAnimationFrame loop, each frame finished by a 1-pixel read-back; and where the time
// of that frame goes. scripts/bench.mjs calls these with its browser arguments and its emit().
import { createServer } from 'node:http';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { extname, join, normalize, resolve } from 'node:path';

/**
 * three.js's GPGPU water example is not part of this repository and the bench fetches nothing:
 * put a checkout of the three.js repository (or its build/ and examples/ folders) here, git
 * ignored, and the bench serves it and measures the example beside Wakefield (BENCHMARKS.md).
 */
export const THREE_DIR = process.env.WAKEFIELD_BENCH_THREE || 'bench/three';
const THREE_PAGE = 'examples/webgl_gpgpu_water.html';
/** Browser flags that let requestAnimationFrame run as fast as the page can go. */
export const UNCAPPED = ['--disable-frame-rate-limit', '--disable-gpu-vsync'];

const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json', '.css': 'text/css', '.png': 'image/png', '.jpg': 'image/jpeg', '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json', '.bin': 'application/octet-stream', '.hdr': 'application/octet-stream' };

/** A static server for THREE_DIR (loopback only), or null when the copy is not there. */
export function serveThree(port) {
  const root = resolve(THREE_DIR);
  if (!existsSync(join(root, THREE_PAGE))) return null;
  const server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(/^([/\\])+/, '');
    const file = join(root, path);
    if (!file.startsWith(root) || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] || 'application/octet-stream' }).end(readFileSync(file));
  });
  server.listen(port, '127.0.0.1');
  return { server, url: `http://127.0.0.1:${port}/${THREE_PAGE}` };
}

/**
 * Installed before any page script: each requestAnimationFrame callback is followed by a
 * 1-pixel read-back of the page's WebGL canvas (so the frame's GPU work is finished inside
 * it), and the time and Wakefield's stats are recorded while `__rt.on`. While `__rt.held` the
 * callbacks wait (three.js's loop has no stop(); Wakefield's is stopped through its API).
 */
function realtimeHook() {
  const raf = window.requestAnimationFrame.bind(window);
  const px = new Uint8Array(4);
  const rt = (window.__rt = { on: false, held: false, waiting: [], frames: [], raf });
  let gl = null;
  const glOf = () => {
    if (gl) return gl;
    const canvas = window.wakefield?.canvas ?? document.querySelector('canvas');
    // Asked only after a page callback has run: by then the page made its own context.
    gl = canvas ? canvas.getContext('webgl2') : null;
    return gl;
  };
  const run = (cb, t) => {
    cb(t);
    if (!rt.on) return;
    glOf()?.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const wf = window.wakefield;
    if (wf) {
      const s = wf.stats;
      rt.frames.push([performance.now(), s.stepsLastFrame, s.renderScale, s.timeScale, s.slowed ? 1 : 0]);
    } else rt.frames.push([performance.now(), 0, 1, 1, 0]);
  };
  window.requestAnimationFrame = (cb) =>
    raf((t) => {
      if (rt.held) rt.waiting.push(cb);
      else run(cb, t);
    });
  rt.release = () => {
    rt.held = false;
    const w = rt.waiting.splice(0);
    for (const cb of w) raf((t) => run(cb, t));
  };
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
// A window with fewer than two frames (a frame of seconds on a loaded machine) has no interval: left out.
const median = (a) => { const s = a.filter(Number.isFinite).sort((x, y) => x - y); return s.length ? s[Math.floor(s.length / 2)] : NaN; };
const mean = (a) => a.reduce((x, y) => x + y, 0) / Math.max(1, a.length);
const p95 = (a) => { const s = a.filter(Number.isFinite).sort((x, y) => x - y); return s.length ? s[Math.min(s.length - 1, Math.floor(s.length * 0.95))] : NaN; };

async function openPage(browser, url, [w, h], wakefield) {
  const page = await browser.newPage({ viewport: { width: w, height: h } });
  await page.addInitScript(realtimeHook);
  await page.goto(url, { timeout: 300000 });
  if (wakefield) {
    await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading', null, { timeout: 300000 });
    const state = await page.evaluate(() => document.documentElement.dataset.state);
    if (state !== 'ready') throw new Error(`${url}: ${state}`);
    // The drive every figure is made on: full throttle in a gentle turn.
    await page.evaluate(() => window.wakefield.setBoat({ throttle: 1, rudder: 0.3 }));
  } else {
    await page.waitForFunction(() => document.querySelector('canvas') !== null, null, { timeout: 120000 });
    await sleep(1000);
  }
  await pause(page, wakefield);
  return page;
}

async function pause(page, wakefield) {
  await page.evaluate((wf) => (wf ? window.wakefield.stop() : (window.__rt.held = true)), wakefield);
}

/** Runs the page's own loop for settleMs, then records measureMs of its frames; pauses it again. */
async function window_(page, wakefield, settleMs, measureMs) {
  await page.evaluate((wf) => (wf ? window.wakefield.start() : window.__rt.release()), wakefield);
  await sleep(settleMs);
  await page.evaluate(() => { window.__rt.frames.length = 0; window.__rt.on = true; });
  await sleep(measureMs);
  const frames = await page.evaluate(() => { window.__rt.on = false; return window.__rt.frames.splice(0); });
  await pause(page, wakefield);
  return frames;
}

function summarise(frames) {
  const dt = frames.slice(1).map((f, i) => f[0] - frames[i][0]);
  const span = frames.length > 1 ? frames[frames.length - 1][0] - frames[0][0] : NaN;
  const steps = frames.slice(1).map((f) => f[1]);
  const last = frames[frames.length - 1] ?? [0, 0, NaN, NaN, 0];
  return {
    dt,
    fps: ((frames.length - 1) * 1000) / span,
    stepsPerFrame: steps.reduce((a, b) => a + b, 0) / Math.max(1, steps.length),
    maxSteps: Math.max(0, ...steps),
    renderScale: last[2],
    timeScale: last[3],
    slowedShare: frames.filter((f) => f[4]).length / Math.max(1, frames.length),
  };
}

/**
 * The real-time frame: for each cap (uncapped, then the browser's own 60 Hz) and viewport, the
 * pages of one group (Wakefield at each quality, three.js where its copy is here) take turns,
 * a window each, `reps` rounds, so the machine's drift falls on all of them alike.
 */
export async function benchRealtime({ chromium, executablePath, args, port, emit, qualities, threePort, reps = 3, settleMs = 2000, measureMs = 3000 }) {
  const three = serveThree(threePort);
  if (!three) emit({ kind: 'realtime', page: 'three', note: `not present (put a three.js checkout at ${THREE_DIR}: see BENCHMARKS.md)` });
  try {
    for (const cap of ['uncapped', '60Hz']) {
      const browser = await chromium.launch({ executablePath, args: cap === 'uncapped' ? [...args, ...UNCAPPED] : args });
      try {
        for (const vp of [[1280, 720], [640, 360]]) {
          const pages = [];
          if (three) pages.push({ name: 'three', quality: '-', page: await openPage(browser, three.url, vp, false), wf: false });
          for (const q of qualities) {
            const query = q === 'auto' ? '' : `?quality=${q}`;
            pages.push({ name: 'wakefield', quality: q, page: await openPage(browser, `http://127.0.0.1:${port}/index.html${query}`, vp, true), wf: true });
          }
          const got = pages.map(() => []);
          for (let r = 0; r < reps; r++) {
            for (const [i, p] of pages.entries()) got[i].push(summarise(await window_(p.page, p.wf, settleMs, measureMs)));
          }
          for (const [i, p] of pages.entries()) {
            const runs = got[i];
            const row = { kind: 'realtime', page: p.name, quality: p.quality, viewport: `${vp[0]}x${vp[1]}`, cap, medianMs: +median(runs.map((x) => median(x.dt))).toFixed(1), p95Ms: +median(runs.map((x) => p95(x.dt))).toFixed(1), fps: +median(runs.map((x) => x.fps)).toFixed(1), reps };
            if (p.wf) {
              const resolved = await p.page.evaluate(() => window.wakefield.options.quality);
              Object.assign(row, {
                resolved,
                stepsPerFrame: +median(runs.map((x) => x.stepsPerFrame)).toFixed(2),
                maxSteps: Math.max(...runs.map((x) => x.maxSteps)),
                renderScale: +median(runs.map((x) => x.renderScale)).toFixed(3),
                timeScale: +median(runs.map((x) => x.timeScale)).toFixed(2),
                slowedShare: +median(runs.map((x) => x.slowedShare)).toFixed(2),
              });
            }
            emit(row);
          }
          for (const p of pages) await p.page.close();
        }
      } finally {
        await browser.close();
      }
    }
  } finally {
    three?.server.close();
  }
}

/**
 * Where the real-time frame's time goes, on the default page (uncapped), at the render scale
 * its governor settled at (then held): one step's cost and one render's, in a tight loop and
 * driven by requestAnimationFrame (the difference is presenting the canvas), and each thing on
 * the frame path taken away in turn (the context-loss copy's read-back, the GPU timer queries,
 * the HUD), in alternating rounds.
 */
export async function benchGap({ chromium, executablePath, args, port, emit, rounds = 6 }) {
  const browser = await chromium.launch({ executablePath, args: [...args, ...UNCAPPED] });
  try {
    for (const vp of [[1280, 720], [640, 360]]) {
      const page = await openPage(browser, `http://127.0.0.1:${port}/index.html`, vp, true);
      // Let the governor settle on this machine's load, then hold what it chose.
      await window_(page, true, 4000, 100);
      const r = await page.evaluate(async (rounds) => {
        const wf = window.wakefield;
        const rt = window.__rt;
        const gl = wf.canvas.getContext('webgl2');
        const px = new Uint8Array(4);
        // Private parts, reached here only to take things away and hold the governor.
        const gov = wf.loop.governor;
        gov.frame = () => false;
        const timer = wf.gpu.timer;
        const ext = timer.ext;
        const dom = wf.dom;
        const hud = dom.hud;
        const P = WebGL2RenderingContext.prototype;
        const readPixels = P.readPixels;
        let noCopy = false;
        P.readPixels = function (...a) {
          // The copy is the one read-back of more than a pixel on the frame path.
          if (noCopy && a[2] * a[3] > 1) return;
          return readPixels.apply(this, a);
        };
        const set = (cfg) => {
          noCopy = cfg.includes('copy');
          timer.ext = cfg.includes('timers') ? null : ext;
          dom.hud = cfg.includes('hud') ? null : hud;
        };
        const tight = (n, steps) => {
          const out = [];
          for (let i = 0; i < n; i++) {
            const t = performance.now();
            wf.step(steps);
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
            out.push(performance.now() - t);
          }
          return out;
        };
        const raf = (ms, steps) => new Promise((done) => {
          const out = [];
          let last = -1;
          const t0 = performance.now();
          const tick = () => {
            wf.step(steps);
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
            const now = performance.now();
            if (last >= 0) out.push(now - last);
            last = now;
            if (now - t0 < ms) rt.raf(tick);
            else done(out);
          };
          rt.raf(tick);
        });
        const loop = async (ms) => {
          wf.start();
          await new Promise((r) => setTimeout(r, 300));
          rt.frames.length = 0;
          rt.on = true;
          await new Promise((r) => setTimeout(r, ms));
          rt.on = false;
          wf.stop();
          return rt.frames.splice(0);
        };
        const runs = { render: [], step: [], rafRender: [], rafStep: [], rafStepNoCopy: [], rafStepNoTimers: [], rafStepNoHud: [], rafStepNone: [], loop: [], loopSteps: [] };
        for (let round = 0; round < rounds; round++) {
          set('');
          tight(2, 0);
          runs.render.push(...tight(8, 0));
          runs.step.push(...tight(8, 1));
          runs.rafRender.push(...await raf(600, 0));
          for (const [k, cfg] of [['rafStep', ''], ['rafStepNoCopy', 'copy'], ['rafStepNoTimers', 'timers'], ['rafStepNoHud', 'hud'], ['rafStepNone', 'copy,timers,hud']]) {
            set(cfg);
            runs[k].push(...await raf(900, 1));
          }
          set('');
          const f = await loop(1200);
          for (let i = 1; i < f.length; i++) {
            runs.loop.push(f[i][0] - f[i - 1][0]);
            runs.loopSteps.push(f[i][1]);
          }
        }
        P.readPixels = readPixels;
        const s = wf.stats;
        return { runs, renderScale: s.renderScale, timeScale: gov.timeScale, width: s.width, height: s.height, timers: ext !== null };
      }, rounds);
      const m = (k) => +median(r.runs[k]).toFixed(1);
      // What happens once in many frames (the copy: every 30 steps) shows in the mean, not the median.
      const a = (k) => +mean(r.runs[k]).toFixed(1);
      const stepsPerFrame = r.runs.loopSteps.reduce((a, b) => a + b, 0) / Math.max(1, r.runs.loopSteps.length);
      const render = m('render'), step = +(m('step') - m('render')).toFixed(1), present = +(m('rafRender') - m('render')).toFixed(1);
      const predicted = +(stepsPerFrame * step + render + present).toFixed(1);
      emit({
        kind: 'gap', viewport: `${vp[0]}x${vp[1]}`, buffer: `${r.width}x${r.height}`, renderScale: +r.renderScale.toFixed(3), timeScale: +r.timeScale.toFixed(2), timerQueries: r.timers,
        loopMs: m('loop'), loopMeanMs: a('loop'), stepsPerFrame: +stepsPerFrame.toFixed(2), renderMs: render, stepMs: step, presentMs: present, predictedMs: predicted, gapMs: +(m('loop') - predicted).toFixed(1),
        rafStepMs: a('rafStep'), copyMs: +(a('rafStep') - a('rafStepNoCopy')).toFixed(1), timersMs: +(a('rafStep') - a('rafStepNoTimers')).toFixed(1), hudMs: +(a('rafStep') - a('rafStepNoHud')).toFixed(1), allThreeMs: +(a('rafStep') - a('rafStepNone')).toFixed(1),
      });
      await page.close();
    }
  } finally {
    await browser.close();
  }
}
