// npm run bench: frame and sim timings, start-up, heap growth and JS size of the built page in
// headless Chromium. Software rendering by default (the test flags); WAKEFIELD_BENCH_GPU=1
// uses the GPU through EGL on a machine that has one. Prints JSON lines, then a table.
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { gzipSync } from 'node:zlib';
import { join } from 'node:path';
import { benchGap, benchRealtime } from './bench-realtime.mjs';

const gpu = process.env.WAKEFIELD_BENCH_GPU === '1';
const args = gpu
  ? ['--use-angle=gl-egl', '--use-gl=egl', '--ignore-gpu-blocklist', '--no-sandbox', '--enable-precise-memory-info']
  : ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox', '--disable-background-networking',
     '--disable-component-update', '--disable-sync', '--no-first-run', '--enable-precise-memory-info'];
// The heap is read after a forced collection, so what it shows is what stays, not garbage.
args.push('--js-flags=--expose-gc');
// With no options the bench runs its quick parts (a few minutes): the frame at 'low' and
// 'medium', the wave and wind comparisons, the sim step at 256² and 512², the heap, a 30 MB
// model's stall and the JS size. WAKEFIELD_BENCH_FULL=1 runs every part: also 'high', the 1024² sim, the real-time page
// as a user gets it (beside three.js's page where bench/three/ holds it) and the real-time gap.
const full = process.env.WAKEFIELD_BENCH_FULL === '1';
// WAKEFIELD_BENCH_ONLY=frame,realtime,gap,waves,wind,sim,heap,model,size runs only those parts.
const only = new Set((process.env.WAKEFIELD_BENCH_ONLY || (full ? 'frame,realtime,gap,waves,wind,sim,heap,model,size' : 'frame,waves,wind,sim,heap,model,size')).split(','));
// WAKEFIELD_BENCH_QUALITIES=low,medium limits the frame timings to those qualities.
const qualities = (process.env.WAKEFIELD_BENCH_QUALITIES || (full ? 'low,medium,high' : 'low,medium')).split(',');
// WAKEFIELD_BENCH_SIM_SIZES=256,512,1024: the sim step's sizes.
const simSizes = (process.env.WAKEFIELD_BENCH_SIM_SIZES || (full ? '256,512,1024' : '256,512')).split(',').map(Number);
// WAKEFIELD_BENCH_PORT picks the preview port, so benches of two checkouts can run side by side;
// the port after it serves the optional copy of three.js's example (scripts/bench-realtime.mjs).
const port = Number(process.env.WAKEFIELD_BENCH_PORT || 4179);
// WAKEFIELD_BENCH_RT_QUALITIES: the real-time part's pages ('auto' is the default page).
const rtQualities = (process.env.WAKEFIELD_BENCH_RT_QUALITIES || 'auto,low,medium,high').split(',');
// WAKEFIELD_BENCH_RT_REPS: its rounds (each page a 2 s settle and a 3 s window a round).
const rtReps = Number(process.env.WAKEFIELD_BENCH_RT_REPS || 3);
const executablePath = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
// vite's own entry, run by this node: killing it then really stops the server (npx would
// leave its child running, and Vite refuses a second preview server for the same project).
const server = spawn(process.execPath, ['node_modules/vite/bin/vite.js', 'preview', '--host', '127.0.0.1', '--port', String(port), '--strictPort'], { stdio: ['ignore', 'ignore', 'pipe'] });
let serverErr = '';
server.stderr.on('data', (d) => (serverErr += d));
// Up when it answers; Vite refuses a second preview server for the same project, so say so.
async function waitForServer() {
  for (let i = 0; i < 100; i++) {
    if (server.exitCode !== null) throw new Error(`vite preview exited (${server.exitCode}); is another preview server (npm test?) running?\n${serverErr}`);
    try {
      if ((await fetch(`http://127.0.0.1:${port}/index.html`)).ok) return;
    } catch {}
    await new Promise((r) => setTimeout(r, 200));
  }
  throw new Error(`vite preview did not answer on port ${port} within 20 s\n${serverErr}`);
}
const rows = [];
// Every row carries the machine's load (1-minute average): this machine is shared.
const emit = (r) => {
  r.load = +loadavg()[0].toFixed(2);
  rows.push(r);
  console.log(JSON.stringify(r));
};
const pct = (a, p) => [...a].sort((x, y) => x - y)[Math.min(a.length - 1, Math.floor(a.length * p))];

try {
  if (!process.env.WAKEFIELD_BENCH_ONLY && !full) {
    console.log('Quick parts only: WAKEFIELD_BENCH_FULL=1 adds \'high\', the 1024² sim, the real-time page (and three.js\'s beside it, BENCHMARKS.md) and the real-time gap; WAKEFIELD_BENCH_ONLY=realtime runs one part.');
  }
  await waitForServer();
  const browser = await chromium.launch({ executablePath, args });
  // Counts per frame by wrapping the context's methods before the page runs. The same wrapping
  // can leave one pass's draws out (window.__skipPass = 'sea' | 'sky' | 'boat' | 'sim' |
  // 'surface'): programs are told apart by a uniform only that pass's program has, so the page
  // needs no hook. The frame's time without a pass, against the whole frame, is what the pass
  // costs; it works where GPU timer queries do not (SwiftShader's figures are not usable).
  const counting = () => {
    const c = { draws: 0, triangles: 0, bufferUploads: 0, bufferBytes: 0, textureUploads: 0, textureBytes: 0 };
    window.__glCounts = c;
    window.__skipPass = '';
    const P = WebGL2RenderingContext.prototype;
    const kinds = new Map();
    let current = null;
    const passOf = (gl, prog) => {
      if (!prog) return '';
      let k = kinds.get(prog);
      if (k === undefined) {
        const has = (u) => gl.getUniformLocation(prog, u) !== null;
        k = has('uSpongeCells') ? 'sim' : has('uSkyDome') ? 'sea' : has('uSkyDisplay') ? 'sky' : has('uMaterial') ? 'boat' : has('uState') ? 'surface' : 'other';
        kinds.set(prog, k);
      }
      return k;
    };
    const wrap = (name, f) => {
      const orig = P[name];
      P[name] = function (...a) {
        if (f.call(this, a) === false) return undefined;
        return orig.apply(this, a);
      };
    };
    wrap('useProgram', (a) => { current = a[0]; });
    const draw = (gl, tris) => {
      if (window.__skipPass && passOf(gl, current) === window.__skipPass) return false;
      c.draws++;
      c.triangles += tris;
      return true;
    };
    wrap('drawArrays', function (a) { return draw(this, a[0] === 4 ? a[2] / 3 : 0); });
    wrap('drawElements', function (a) { return draw(this, a[0] === 4 ? a[1] / 3 : 0); });
    wrap('drawArraysInstanced', function (a) { return draw(this, a[0] === 4 ? (a[2] / 3) * a[3] : 0); });
    wrap('drawElementsInstanced', function (a) { return draw(this, a[0] === 4 ? (a[1] / 3) * a[4] : 0); });
    for (const n of ['bufferData', 'bufferSubData', 'texImage2D', 'texSubImage2D', 'texImage3D', 'texSubImage3D']) {
      const kind = n.startsWith('buffer') ? 'buffer' : 'texture';
      wrap(n, (a) => {
        c[`${kind}Uploads`]++;
        const data = a.find((x) => ArrayBuffer.isView(x));
        if (data) c[`${kind}Bytes`] += data.byteLength;
      });
    }
  };
  for (const quality of only.has('frame') ? qualities : []) {
    for (const [w, h] of [[1280, 720], [640, 360]]) {
      const page = await browser.newPage({ viewport: { width: w, height: h } });
      await page.addInitScript(counting);
      const t0 = Date.now();
      await page.goto(`http://127.0.0.1:${port}/index.html?clock=manual&hud=false&quality=${quality}`);
      await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading', null, { timeout: 300000 });
      const startupMs = Date.now() - t0;
      const breakdown = quality === 'low' || process.env.WAKEFIELD_BENCH_BREAKDOWN === 'all';
      const r = await page.evaluate((breakdown) => {
        const wf = window.wakefield;
        const gl = wf.canvas.getContext('webgl2');
        const px = new Uint8Array(4);
        wf.setBoat({ throttle: 1, rudder: 0.3 });
        const frame = () => {
          const t = performance.now();
          wf.step(1);
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
          return performance.now() - t;
        };
        for (let i = 0; i < 5; i++) frame();
        const c = window.__glCounts;
        const c0 = { ...c };
        const ms = [];
        const n = 25;
        for (let i = 0; i < n; i++) ms.push(frame());
        const per = (k) => (c[k] - c0[k]) / n;
        const counts = { draws: per('draws'), triangles: Math.round(per('triangles')), bufferUploads: per('bufferUploads'), bufferKB: +(per('bufferBytes') / 1024).toFixed(1), textureUploads: per('textureUploads'), textureKB: +(per('textureBytes') / 1024).toFixed(1) };
        // Where the time goes: rounds of frames with each pass left out in turn, interleaved so
        // that the machine's drift falls on all of them alike. The fifth percentile of each:
        // work that only computes is slowed, never sped up, by what else the machine runs.
        const passMs = {};
        if (breakdown) {
          const passes = ['', 'sim', 'surface', 'boat', 'sea', 'sky'];
          const runs = Object.fromEntries(passes.map((k) => [k, []]));
          for (let round = 0; round < 12; round++) {
            for (const k of passes) {
              window.__skipPass = k;
              frame();
              for (let i = 0; i < 3; i++) runs[k].push(frame());
            }
          }
          window.__skipPass = '';
          const low = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length * 0.05)];
          const all = low(runs['']);
          for (const k of passes.slice(1)) passMs[k] = +(all - low(runs[k])).toFixed(1);
          passMs.frame = +all.toFixed(1);
        }
        return { ms, width: wf.stats.width, height: wf.stats.height, counts, passMs, gpu: wf.stats.gpuPassMs };
      }, breakdown);
      const gpuPassMs = Object.fromEntries(Object.entries(r.gpu).map(([k, v]) => [k, +v.toFixed(2)]));
      emit({ kind: 'frame', quality, viewport: `${w}x${h}`, buffer: `${r.width}x${r.height}`, medianMs: +pct(r.ms, 0.5).toFixed(1), p95Ms: +pct(r.ms, 0.95).toFixed(1), drawCalls: r.counts.draws, triangles: r.counts.triangles, bufferUploads: r.counts.bufferUploads, bufferKB: r.counts.bufferKB, textureUploads: r.counts.textureUploads, textureKB: r.counts.textureKB, passMs: r.passMs, gpuPassMs, startupMs });
      await page.close();
    }
  }
  // Peers in one run: the 'low' frame at 1280×720 of several page variants (URL parameters),
  // all open, rounds of frames alternating between them, so the machine's drift falls on all
  // alike. The boat runs. @returns the median frame (ms) per variant.
  const peers = async (variants) => {
    const pages = {};
    for (const [name, params] of Object.entries(variants)) {
      const page = (pages[name] = await browser.newPage({ viewport: { width: 1280, height: 720 } }));
      await page.goto(`http://127.0.0.1:${port}/index.html?clock=manual&hud=false&quality=low&${params}`);
      await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading', null, { timeout: 300000 });
      await page.evaluate(() => {
        const wf = window.wakefield;
        wf.setBoat({ throttle: 1, rudder: 0.3 });
        wf.step(60);
      });
    }
    const ms = Object.fromEntries(Object.keys(variants).map((k) => [k, []]));
    // 12 rounds of 5 frames a page: with 6 the ratio of two pages moved by ±0.05 run to run.
    for (let round = 0; round < 12; round++) {
      for (const name of Object.keys(variants)) {
        const r = await pages[name].evaluate(() => {
          const wf = window.wakefield;
          const gl = wf.canvas.getContext('webgl2');
          const px = new Uint8Array(4);
          const out = [];
          for (let i = 0; i < 6; i++) {
            const t = performance.now();
            wf.step(1);
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
            out.push(performance.now() - t);
          }
          return out.slice(1);
        });
        ms[name].push(...r);
      }
    }
    for (const p of Object.values(pages)) await p.close();
    return Object.fromEntries(Object.entries(ms).map(([k, v]) => [k, pct(v, 0.5)]));
  };
  // The two wave modes (the cost bound: dispersive at most 1.3× springs), on a glassy
  // sea: the bound is the wave solver's, not the wind sea's.
  if (only.has('waves')) {
    const m = await peers({ springs: 'wind=0&waves=springs', dispersive: 'wind=0&waves=dispersive' });
    emit({ kind: 'waves', viewport: '1280x720', quality: 'low', springsMs: +m.springs.toFixed(1), dispersiveMs: +m.dispersive.toFixed(1), ratio: +(m.dispersive / m.springs).toFixed(2) });
  }
  // A glassy sea, the default wind and a gale (the cost bound: wind 5 at most 1.25×
  // wind 0): the wind sea's fields are made each step and uploaded each frame.
  if (only.has('wind')) {
    const m = await peers({ w0: 'wind=0', w5: 'wind=5', w15: 'wind=15' });
    emit({ kind: 'wind', viewport: '1280x720', quality: 'low', wind0Ms: +m.w0.toFixed(1), wind5Ms: +m.w5.toFixed(1), wind15Ms: +m.w15.toFixed(1), ratio5: +(m.w5 / m.w0).toFixed(2), ratio15: +(m.w15 / m.w0).toFixed(2) });
  }

  for (const [size, waves] of only.has('sim') ? simSizes.flatMap((n) => [[n, 'springs'], [n, 'dispersive']]) : []) {
    const page = await browser.newPage({ viewport: { width: 64, height: 64 } });
    await page.goto(`http://127.0.0.1:${port}/index.html?clock=manual&hud=false&quality=low&simSize=${size}&waves=${waves}`);
    await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading', null, { timeout: 300000 });
    const ms = await page.evaluate(() => {
      const wf = window.wakefield;
      const gl = wf.canvas.getContext('webgl2');
      const px = new Uint8Array(4);
      wf.setBoat({ throttle: 1 });
      const run = (n) => {
        const t = performance.now();
        wf.step(n);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
        return performance.now() - t;
      };
      run(5);
      const one = Math.min(run(1), run(1), run(1));
      const many = Math.min(run(21), run(21));
      return (many - one) / 20;
    });
    emit({ kind: 'sim', size, waves, msPerStep: +ms.toFixed(2), cellUpdatesPerS: Math.round((size * size) / (ms / 1000)) });
    await page.close();
  }
  if (only.has('heap')) {
    const page = await browser.newPage({ viewport: { width: 640, height: 360 } });
    await page.goto(`http://127.0.0.1:${port}/index.html?clock=manual&hud=false&quality=low`);
    await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading', null, { timeout: 300000 });
    const heap = await page.evaluate(() => {
      const wf = window.wakefield;
      wf.setBoat({ throttle: 1, rudder: 0.4 });
      wf.step(60);
      const used = () => {
        window.gc?.();
        return performance.memory?.usedJSHeapSize ?? NaN;
      };
      // Past the first snapshot (step 300), so its one-time arrays are not counted as growth.
      wf.step(300);
      const a = used();
      for (let i = 0; i < 1000; i++) wf.step(1);
      return { before: a, after: used() };
    });
    emit({ kind: 'heap', frames: 1000, growthKB: +((heap.after - heap.before) / 1024).toFixed(1) });
    await page.close();
  }
  // A big model read while the page runs its own loop: the longest gap between animation frames
  // from navigation until ready, the default model against a 30 MB grid (the aim: at most
  // 100 ms more), in alternating rounds. Both pages start the same way; only the model differs.
  if (only.has('model')) {
    const grid = gridObj(30e6);
    const gaps = { default: [], grid: [] };
    for (let round = 0; round < 3; round++) {
      for (const which of ['default', 'grid']) {
        const page = await browser.newPage({ viewport: { width: 640, height: 360 } });
        await page.route('**/bench-models/grid.obj', (route) => route.fulfill({ body: grid, contentType: 'text/plain' }));
        await page.addInitScript(() => {
          const g = (window.__gaps = { maxMs: 0, over: false });
          let last = performance.now();
          const tick = () => {
            const now = performance.now();
            g.maxMs = Math.max(g.maxMs, now - last);
            last = now;
            const state = document.documentElement.dataset.state;
            if (state === 'ready' || state === 'error') g.over = true;
            else requestAnimationFrame(tick);
          };
          requestAnimationFrame(tick);
        });
        await page.goto(`http://127.0.0.1:${port}/index.html?quality=low&hud=false${which === 'grid' ? '&model=bench-models/grid.obj' : ''}`);
        await page.waitForFunction(() => window.__gaps.over, null, { timeout: 300000 });
        gaps[which].push(await page.evaluate(() => window.__gaps.maxMs));
        await page.close();
      }
    }
    // The reader itself, in the built library on a page: one-face groups against the same
    // faces in one group, best of five interleaved parses after a warm-up (the aim: at most 3×).
    const page = await browser.newPage();
    await page.goto(`http://127.0.0.1:${port}/index.html?clock=manual&hud=false&quality=low&waves=springs`);
    for (const groups of [30000, 100000, 300000]) {
      const ms = await page.evaluate(async (n) => {
        const lib = await import(new URL('wakefield.js', document.baseURI).href);
        const text = (one) => {
          const out = ['v 0 0 0', 'v 1 0 0', 'v 0 1 0'];
          for (let i = 0; i < n; i++) {
            if (!one || i === 0) out.push(`g part${i}`);
            out.push('f 1 2 3');
          }
          return out.join('\n');
        };
        const texts = [text(false), text(true)];
        const best = [Infinity, Infinity];
        for (const t of texts) lib.parseObj(t);
        for (let r = 0; r < 5; r++) {
          texts.forEach((t, i) => {
            const t0 = performance.now();
            lib.parseObj(t);
            best[i] = Math.min(best[i], performance.now() - t0);
          });
        }
        return best;
      }, groups);
      emit({ kind: 'objGroups', groups, manyMs: +ms[0].toFixed(0), oneMs: +ms[1].toFixed(0), ratio: +(ms[0] / ms[1]).toFixed(2) });
    }
    await page.close();
    const median = (a) => +pct(a, 0.5).toFixed(0);
    emit({ kind: 'model', bytesMB: +(grid.length / 1e6).toFixed(1), defaultGapMs: median(gaps.default), gridGapMs: median(gaps.grid), moreMs: median(gaps.grid) - median(gaps.default), rounds: 3 });
  }
  await browser.close();
  // The page as a user gets it: its own rAF loop, in browsers of their own (one with
  // the frame-rate cap lifted, one with the browser's 60 Hz), then where its frame's time goes.
  if (only.has('realtime')) await benchRealtime({ chromium, executablePath, args, port, emit, qualities: rtQualities, threePort: port + 1, reps: rtReps });
  if (only.has('gap')) await benchGap({ chromium, executablePath, args, port, emit });
  if (only.has('size')) {
  // The page's JS: the scripts and module preloads index.html names; and the library.
  const html = readFileSync('dist/index.html', 'utf8');
  const files = [...html.matchAll(/(?:src|href)="\.\/(assets\/[^"]+\.js)"/g)].map((m) => join('dist', m[1]));
  const size = (fs) => fs.reduce((a, f) => { const b = readFileSync(f); return [a[0] + b.length, a[1] + gzipSync(b).length]; }, [0, 0]);
  const [raw, gz] = size(files);
  const [lraw, lgz] = size(['dist/wakefield.js']);
  emit({ kind: 'size', jsKB: +(raw / 1024).toFixed(1), jsGzipKB: +(gz / 1024).toFixed(1), libKB: +(lraw / 1024).toFixed(1), libGzipKB: +(lgz / 1024).toFixed(1) });
  }
  console.log('\n| what | figure |\n|---|---|');
  for (const r of rows) {
    if (r.kind === 'frame') {
      const list = (o) => Object.entries(o).map(([k, v]) => `${k} ${v}`).join(', ');
      const passes = Object.keys(r.passMs).length ? `; passes (left out, ms) ${list(r.passMs)}` : '';
      const timers = Object.keys(r.gpuPassMs).length ? `; GPU timers (ms) ${list(r.gpuPassMs)}` : '';
      console.log(`| frame ${r.quality} ${r.viewport} (buffer ${r.buffer}) | median ${r.medianMs} ms, p95 ${r.p95Ms} ms; ${r.drawCalls} draws, ${r.triangles} triangles, buffer uploads ${r.bufferUploads} (${r.bufferKB} KB), texture uploads ${r.textureUploads} (${r.textureKB} KB)${passes}${timers}; start-up ${r.startupMs} ms |`);
    }
    if (r.kind === 'sim') console.log(`| sim step ${r.size}², ${r.waves} | ${r.msPerStep} ms (${(r.cellUpdatesPerS / 1e6).toFixed(1)} M cells/s) |`);
    if (r.kind === 'wind') console.log(`| frame ${r.quality} ${r.viewport}, wind 0 / 5 / 15 (alternating) | ${r.wind0Ms} / ${r.wind5Ms} / ${r.wind15Ms} ms: wind 5 ×${r.ratio5}, wind 15 ×${r.ratio15} |`);
    if (r.kind === 'waves') console.log(`| frame ${r.quality} ${r.viewport}, springs vs dispersive (alternating) | ${r.springsMs} ms vs ${r.dispersiveMs} ms: ×${r.ratio} |`);
    if (r.kind === 'realtime' && r.note) console.log(`| real-time, ${r.page} | ${r.note} |`);
    else if (r.kind === 'realtime') {
      const wf = r.page === 'wakefield' ? `; ${r.stepsPerFrame} steps a frame (at most ${r.maxSteps}), render scale ${r.renderScale}, time scale ${r.timeScale}, slowed ${Math.round(r.slowedShare * 100)} % of frames` : '';
      console.log(`| real-time ${r.page}${r.page === 'wakefield' ? ` ${r.quality}${r.quality === 'auto' ? ` (→ ${r.resolved})` : ''}` : ''} ${r.viewport}, ${r.cap} | median ${r.medianMs} ms, p95 ${r.p95Ms} ms, ${r.fps} fps${wf}; load ${r.load} |`);
    }
    if (r.kind === 'gap') console.log(`| real-time gap, default page ${r.viewport} (buffer ${r.buffer}) | loop ${r.loopMs} ms (mean ${r.loopMeanMs}) at ${r.stepsPerFrame} steps; step ${r.stepMs} + render ${r.renderMs} + present ${r.presentMs} → predicted ${r.predictedMs}, gap ${r.gapMs}; 1 step + render in rAF ${r.rafStepMs} ms, of it copy ${r.copyMs}, timer queries ${r.timersMs}, HUD ${r.hudMs}, all three ${r.allThreeMs}; load ${r.load} |`);
    if (r.kind === 'objGroups') console.log(`| parseObj, ${r.groups} one-face groups against one group | ${r.manyMs} ms against ${r.oneMs} ms: ×${r.ratio} (aim ≤ 3) |`);
    if (r.kind === 'model') console.log(`| longest frame gap to ready, default model / ${r.bytesMB} MB grid (median of ${r.rounds}) | ${r.defaultGapMs} / ${r.gridGapMs} ms: ${r.moreMs >= 0 ? '+' : ''}${r.moreMs} ms (aim ≤ +100) |`);
    if (r.kind === 'heap') console.log(`| JS heap growth over ${r.frames} frames | ${r.growthKB} KB |`);
    if (r.kind === 'size') console.log(`| JS | page ${r.jsKB} KB raw, ${r.jsGzipKB} KB gzipped; library ${r.libKB} KB, ${r.libGzipKB} KB gzipped |`);
  }
} finally {
  server.kill();
}

/** A boat-sized grid of quads (8 × 3 m, a shallow dish) with v, vt and vn, of at least `bytes` characters. */
function gridObj(bytes) {
  const nx = Math.max(2, Math.round(Math.sqrt(bytes / 160) * 0.6));
  const nz = Math.max(2, Math.ceil(bytes / 160 / nx));
  const lines = [];
  for (let j = 0; j <= nz; j++) {
    for (let i = 0; i <= nx; i++) {
      const u = i / nx, w = j / nz;
      lines.push(`v ${((u - 0.5) * 3).toFixed(6)} ${(-0.4 + 1.6 * (u - 0.5) ** 2).toFixed(6)} ${((w - 0.5) * 8).toFixed(6)}`, `vt ${u.toFixed(6)} ${w.toFixed(6)}`, `vn ${(-0.5 * (u - 0.5)).toFixed(6)} 0.970000 0.000000`);
    }
  }
  for (let j = 0; j < nz; j++) {
    for (let i = 0; i < nx; i++) {
      const c = [j * (nx + 1) + i + 1, j * (nx + 1) + i + 2, (j + 1) * (nx + 1) + i + 2, (j + 1) * (nx + 1) + i + 1];
      lines.push(`f ${c.map((k) => `${k}/${k}/${k}`).join(' ')}`);
    }
  }
  return lines.join('\n') + '\n';
}
