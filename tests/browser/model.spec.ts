import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { test, expect, expectReady } from './fixtures.ts';
import { blenderStyle, moved, noParts } from '../boat-variants.ts';
import { gridObj } from '../obj-scale.ts';
import { createView, updateView } from '../../src/world/camera.ts';
import { projectPoint } from '../project-point.ts';

// Models other than the shipped boat, made from it here: the boat as Blender exports it (each
// part an `o` with Blender's suffixes, then a usemtl), and the boat with no part names at all.

const BOAT = readFileSync('public/models/boat.obj', 'utf8');

// 'medium' for the boat's detail; a 256² sim (128 m) is all these scenes reach, at a quarter of
// the 512² sim's cost a step.
const OPTIONS = { clock: 'manual', quality: 'medium', simSize: 256, hud: false, controls: false } as const;

async function openModel(page: Page, open: (p: Record<string, string | number | boolean>) => Promise<void>, name: string, text: string): Promise<void> {
  await page.route(`**/test-models/${name}`, (route) => route.fulfill({ body: text, contentType: 'text/plain' }));
  await open({ ...OPTIONS, model: `test-models/${name}` });
  await expectReady(page);
}

/** Pixels of two PNGs (same size) that differ by more than 8 in some channel, decoded in the page. */
async function differingPixels(page: Page, a: Buffer, b: Buffer): Promise<{ differing: number; total: number }> {
  return page.evaluate(
    async ([a64, b64]) => {
      const decode = async (s: string) => {
        const bytes = Uint8Array.from(atob(s), (c) => c.charCodeAt(0));
        const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
        const c = new OffscreenCanvas(bitmap.width, bitmap.height);
        const ctx = c.getContext('2d')!;
        ctx.drawImage(bitmap, 0, 0);
        return ctx.getImageData(0, 0, bitmap.width, bitmap.height);
      };
      const [x, y] = await Promise.all([decode(a64), decode(b64)]);
      if (x.width !== y.width || x.height !== y.height) return { differing: -1, total: 0 };
      let differing = 0;
      for (let i = 0; i < x.data.length; i += 4) {
        for (let k = 0; k < 3; k++) {
          if (Math.abs(x.data[i + k] - y.data[i + k]) > 8) {
            differing++;
            break;
          }
        }
      }
      return { differing, total: x.width * x.height };
    },
    [a.toString('base64'), b.toString('base64')] as const,
  );
}

test.describe('loading a model', () => {
  test('a download taking over a second shows how far it has come, and the notice goes when it ends', async ({ page, open }) => {
    let release!: () => void;
    const held = new Promise<void>((r) => (release = r));
    await page.route('**/test-models/slow-boat.obj', async (route) => {
      await held;
      await route.fulfill({ body: BOAT, contentType: 'text/plain' });
    });
    const opened = open({ clock: 'manual', quality: 'low', hud: false, controls: false, model: 'test-models/slow-boat.obj' });
    const notice = page.locator('.wf-notice');
    await expect(notice).toHaveText(/^Loading the boat model… 0 KB/, { timeout: 10_000 });
    release();
    await opened;
    await expectReady(page);
    await expect(notice).toHaveCount(0);
  });
});

test.describe('models from elsewhere', () => {
  test('a Blender-style export (o Motor.001, usemtl Metal …) looks like the boat: the motor turns, the clip plane is unseen, the hull painted', async ({ page, open }) => {
    await openModel(page, open, 'boat-blender.obj', blenderStyle(BOAT));
    // Every part was found: no notice of missing ones.
    await expect(page.locator('.wf-notice')).toHaveCount(0);
    const shot = async (rudder: number) => {
      await page.evaluate((rudder) => {
        const wf = window.wakefield!;
        wf.setBoat({ rudder });
        // The camera of boat.spec.ts's rudder test, so its baseline is the original's picture.
        wf.setCamera({ mode: 'chase', yawRad: 0.25, pitchRad: -0.8, distanceM: 6 });
        wf.step(1);
      }, rudder);
      return page.locator('canvas').screenshot({ animations: 'disabled' });
    };
    const hardOver = await shot(1);
    const original = readFileSync('tests/browser/baselines/boat.spec.ts/boat-rudder-hard-over.png');
    const same = await differingPixels(page, hardOver, original);
    console.log(`against the original's rudder-hard-over picture: ${same.differing} of ${same.total} pixels differ`);
    expect(same.differing).toBeGreaterThanOrEqual(0);
    expect(same.differing / same.total).toBeLessThanOrEqual(0.002);
    // And the rudder does move something: centred, the picture is another one.
    const centred = await shot(0);
    const moved = await differingPixels(page, hardOver, centred);
    expect(moved.differing).toBeGreaterThan(300);
  });

  test('a model whose origin is not at its hull\u2019s centre (0.7 m to port and 2.3 m forward of it) is centred on its hull: the picture is the original\u2019s', async ({ page, open }) => {
    // As an exporter leaves a model whose origin sits at its bow, off to one side: the hull's
    // box spans x −0.2–1.6 m and z 0–4.6 m. The water feels the hull at the boat's position, so
    // drawn as written the boat would sit 2.3 m aft of (and 0.7 m beside) its own footprint.
    await openModel(page, open, 'boat-moved.obj', moved(BOAT, 0.7, 2.3));
    await expect(page.locator('.wf-notice')).toHaveCount(0);
    await page.evaluate(() => {
      const wf = window.wakefield!;
      wf.setBoat({ rudder: 1 });
      // The camera of boat.spec.ts's rudder test, so its baseline is the original's picture.
      wf.setCamera({ mode: 'chase', yawRad: 0.25, pitchRad: -0.8, distanceM: 6 });
      wf.step(1);
    });
    const shot = await page.locator('canvas').screenshot({ animations: 'disabled' });
    const original = readFileSync('tests/browser/baselines/boat.spec.ts/boat-rudder-hard-over.png');
    const same = await differingPixels(page, shot, original);
    console.log(`against the original's rudder-hard-over picture: ${same.differing} of ${same.total} pixels differ`);
    expect(same.differing).toBeGreaterThanOrEqual(0);
    expect(same.differing / same.total).toBeLessThanOrEqual(0.002);
    // Without a clip plane of its own, its stand-in (made from the hull's sheer where the file
    // put the hull) moves with it: from above, the sea stays out of the hull as it does for the
    // same model at the origin (boat.spec.ts's clip plane test: still water stands above the
    // floor, so a plane left behind would let the sea into half the boat).
    const fromAbove = async (name: string, text: string) => {
      await openModel(page, open, name, text);
      await page.addStyleTag({ content: '.wf-notice { display: none !important; }' });
      await page.evaluate(() => {
        window.wakefield!.setCamera({ mode: 'chase', yawRad: 0, pitchRad: -1.45, distanceM: 9 });
        window.wakefield!.step(1);
      });
      return page.locator('canvas').screenshot({ animations: 'disabled' });
    };
    const atOrigin = await fromAbove('no-parts.obj', noParts(BOAT));
    const aside = await fromAbove('no-parts-moved.obj', moved(noParts(BOAT), 0.7, 2.3));
    const plane = await differingPixels(page, aside, atOrigin);
    console.log(`no parts, moved against at the origin: ${plane.differing} of ${plane.total} pixels differ`);
    expect(plane.differing).toBeGreaterThanOrEqual(0);
    expect(plane.differing / plane.total).toBeLessThanOrEqual(0.002);
  });

  test('a model with no parts is drawn as one rigid hull, a notice names the parts, and a clip plane made from its sheer keeps the sea out', async ({ page, open }) => {
    await openModel(page, open, 'no-parts.obj', noParts(BOAT));
    await expect(page.locator('.wf-notice')).toHaveCount(1, { timeout: 5000 });
    const notice = (await page.locator('.wf-notice').textContent()) ?? '';
    for (const part of ['outer_hull', 'inner_hull', 'trim', 'motor', 'tiller', 'propeller', 'clip_plane']) expect(notice).toContain(part);
    expect(notice).toContain('no-parts.obj');
    expect(notice).toContain('one rigid hull');
    // Seen from straight above, calm, then with waves running through, as boat.spec.ts's clip
    // plane test does: the water under the hull then stands above its floor (y = −0.12 m), so
    // without a clip plane it would fill the boat.
    const r = await page.evaluate(() => {
      const wf = window.wakefield!;
      const gl = wf.canvas.getContext('webgl2')!;
      // A block's average colour, at a fraction of the width: 0.5 is the floor forward of
      // midships, between the thwarts; 0.15 is open water abeam.
      const block = (fx: number) => {
        const W = gl.drawingBufferWidth;
        const H = gl.drawingBufferHeight;
        const bw = Math.round(W * 0.06);
        const bh = Math.round(H * 0.08);
        const px = new Uint8Array(bw * bh * 4);
        gl.readPixels(Math.round(W * fx - bw / 2), Math.round(H * 0.58 - bh / 2), bw, bh, gl.RGBA, gl.UNSIGNED_BYTE, px);
        return [0, 1, 2].map((c) => px.filter((_, k) => k % 4 === c).reduce((a, v) => a + v, 0) / (bw * bh));
      };
      const floor = () => block(0.5);
      const view = () => {
        wf.setCamera({ mode: 'chase', yawRad: 0, pitchRad: -1.45, distanceM: 9 });
        wf.step(1);
      };
      view();
      const calm = floor();
      const sea = block(0.15);
      wf.setBoat({ throttle: 1 });
      wf.step(200);
      wf.setBoat({ throttle: 0, speedMps: 0, x: wf.boat.x, z: wf.boat.z });
      wf.step(20);
      view();
      const w = wf.readWater();
      const b = wf.boat;
      let under = -1;
      const i0 = Math.round((b.x - w.originX) / w.cellSizeM);
      const j0 = Math.round((b.z - w.originZ) / w.cellSizeM);
      for (let dj = -3; dj <= 3; dj++) for (let di = -1; di <= 1; di++) under = Math.max(under, w.height[(j0 + dj) * w.size + i0 + di]);
      return { under, calm, sea, waves: floor() };
    });
    console.log(`floor calm ${r.calm.map(Math.round)}, with waves ${r.waves.map(Math.round)}; open sea ${r.sea.map(Math.round)}; water under the hull ${r.under.toFixed(3)} m`);
    expect(r.under).toBeGreaterThan(-0.12);
    // The still sea stands above the floor too: without the plane the floor is sea-coloured
    // even on calm water. The model's plain grey is far brighter than the sea.
    const sum = (c: number[]) => c[0] + c[1] + c[2];
    expect(sum(r.calm) - sum(r.sea), `floor ${r.calm.map(Math.round)} against the sea ${r.sea.map(Math.round)}`).toBeGreaterThan(100);
    // The floor looks as it did on calm water: no sea (dark blue) or foam (white) shows in it.
    for (let c = 0; c < 3; c++) expect(Math.abs(r.waves[c] - r.calm[c]), `floor colour ${r.waves.map(Math.round)} against ${r.calm.map(Math.round)}`).toBeLessThan(10);
    // The notice fades on a real-time timer, so whether it still shows is left out of the picture.
    await page.addStyleTag({ content: '.wf-notice { display: none !important; }' });
    await expect(page.locator('canvas')).toHaveScreenshot('no-parts-from-above.png');
  });
});

/**
 * Records, from navigation until the page is ready (or failed), the longest gap between
 * requestAnimationFrame callbacks, and how many there were: how long the page's thread was held.
 */
async function watchFrames(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as { frameGaps: { maxMs: number; frames: number; over: boolean; long: string[] } };
    const gaps: { maxMs: number; frames: number; over: boolean; long: string[] } = { maxMs: 0, frames: 0, over: false, long: [] };
    w.frameGaps = gaps;
    let last = performance.now();
    const tick = () => {
      const now = performance.now();
      if (now - last > 100) gaps.long.push(`${last.toFixed(0)}+${(now - last).toFixed(0)}`);
      gaps.maxMs = Math.max(gaps.maxMs, now - last);
      gaps.frames++;
      last = now;
      const state = document.documentElement.dataset.state;
      if (state === 'ready' || state === 'error') gaps.over = true;
      else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
}

async function frameGaps(page: Page): Promise<{ maxMs: number; frames: number; long: string[] }> {
  await page.waitForFunction(() => (window as unknown as { frameGaps: { over: boolean } }).frameGaps.over);
  return page.evaluate(() => (window as unknown as { frameGaps: { maxMs: number; frames: number; long: string[] } }).frameGaps);
}

const LOW = { clock: 'manual', quality: 'low', hud: false, controls: false } as const;

/**
 * A flat-topped pontoon 5 m by 2 m whose outline is a U open at the stern (x, z in m; the bow
 * to −z), with a small clip plane inside it. `deck` says how its deck and bottom are written:
 * each as one concave face of eight corners (from the bow's port corner, where a fan would reach
 * across the notch), as the six triangles that tile it, or as that face's fan. Every corner has
 * its face's normal, so the three differ in their triangles alone.
 */
function uPontoon(deck: 'face' | 'tiles' | 'fan'): string {
  const outline: [number, number][] = [[-1, -2.5], [1, -2.5], [1, 2.5], [0.4, 2.5], [0.4, 0], [-0.4, 0], [-0.4, 2.5], [-1, 2.5]];
  const n = outline.length;
  const lines = ['o outer_hull'];
  for (const [x, z] of outline) lines.push(`v ${x} 0.3 ${z}`);
  for (const [x, z] of outline) lines.push(`v ${x} -0.3 ${z}`);
  lines.push('vn 0 1 0', 'vn 0 -1 0');
  // Seen from above (+y) the outline turns clockwise, so the deck takes its corners reversed.
  const polygons: number[][] =
    deck === 'face'
      ? [[0, 1, 2, 3, 4, 5, 6, 7]]
      : deck === 'tiles'
        ? [[0, 1, 4], [0, 4, 5], [1, 2, 4], [2, 3, 4], [0, 5, 7], [5, 6, 7]]
        : [1, 2, 3, 4, 5, 6].map((i) => [0, i, i + 1]);
  for (const poly of polygons) {
    lines.push('f ' + [...poly].reverse().map((i) => `${i + 1}//1`).join(' '));
    lines.push('f ' + poly.map((i) => `${n + i + 1}//2`).join(' '));
  }
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const [x0, z0] = outline[i]!;
    const [x1, z1] = outline[j]!;
    const l = Math.hypot(x1 - x0, z1 - z0);
    lines.push(`vn ${(z0 - z1) / l} 0 ${(x1 - x0) / l}`);
    lines.push(`f ${i + 1}//${3 + i} ${j + 1}//${3 + i} ${n + j + 1}//${3 + i} ${n + i + 1}//${3 + i}`);
  }
  lines.push('o clip_plane', 'v -0.9 0.2 -2', 'v -0.5 0.2 -2', 'v -0.5 0.2 -1', 'v -0.9 0.2 -1', 'f -1 -2 -3 -4');
  return lines.join('\n') + '\n';
}

test.describe('a model with concave faces', () => {
  test('a U-shaped deck written as one concave face is drawn as its outline, the sea in its notch: the picture of its six tiles, not of its fan', async ({ page, open }) => {
    const shot = async (deck: 'face' | 'tiles' | 'fan') => {
      await openModel(page, open, `u-pontoon-${deck}.obj`, uPontoon(deck));
      // The notice (the model lacks the other parts) fades on a real-time timer: out of the picture.
      await page.addStyleTag({ content: '.wf-notice { display: none !important; }' });
      return page.evaluate(() => {
        const wf = window.wakefield!;
        wf.setCamera({ mode: 'chase', yawRad: 0, pitchRad: -1.45, distanceM: 8 });
        wf.step(1);
        const gl = wf.canvas.getContext('webgl2')!;
        const [w, h] = [gl.drawingBufferWidth, gl.drawingBufferHeight];
        const px = new Uint8Array(4 * w * h);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
        return { w, h, px: Array.from(px), boat: wf.boat };
      });
    };
    const tiles = await shot('tiles');
    const fan = await shot('fan');
    const face = await shot('face');
    await expect(page.locator('canvas')).toHaveScreenshot('u-pontoon-from-above.png');
    const { w, h } = face;
    const differing = (a: number[], b: number[]) => {
      let d = 0;
      for (let i = 0; i < a.length; i += 4) if ([0, 1, 2].some((k) => Math.abs(a[i + k]! - b[i + k]!) > 8)) d++;
      return d;
    };
    // A point of the water in the notch that the fan covers (the fan's triangle from the bow's
    // port corner to the notch's starboard side spans x 0.15–0.64 m there), in the boat's frame
    // (x starboard, z aft at heading 0), projected with the page's camera code.
    const view = createView();
    updateView(view, { mode: 'chase', yawRad: 0, pitchRad: -1.45, distanceM: 8 }, face.boat.x, face.boat.z, face.boat.headingRad, w / h);
    const at = (px: number[], x: number, y: number, z: number) => {
      const c = projectPoint(view.viewProj, [face.boat.x + x, y, face.boat.z + z]);
      const i = Math.round(((c[0] + 1) / 2) * w) + w * Math.round(((c[1] + 1) / 2) * h);
      return px.slice(4 * i, 4 * i + 3).join(',');
    };
    const againstTiles = differing(face.px, tiles.px);
    const againstFan = differing(face.px, fan.px);
    console.log(
      `${w}×${h}: the concave face's picture differs from its tiles' in ${againstTiles} pixels, from its fan's in ${againstFan}; ` +
        `in the notch ${at(face.px, 0.25, 0, 1.6)} (the fan's ${at(fan.px, 0.25, 0, 1.6)}), on the deck ${at(face.px, -0.7, 0.3, 1.6)}`,
    );
    // The water in the notch is not the deck, where the fan drew deck.
    expect(at(face.px, 0.25, 0, 1.6)).not.toBe(at(face.px, -0.7, 0.3, 1.6));
    expect(at(fan.px, 0.25, 0.3, 1.6)).not.toBe(at(face.px, 0.25, 0, 1.6));
    expect(againstTiles / (w * h)).toBeLessThanOrEqual(0.002);
    // The fan covers much of the notch (0.8 m by 2.5 m, about a tenth of the deck's outline).
    expect(againstFan).toBeGreaterThan(200);
  });
});

test.describe('reading a model off the page\u2019s thread', () => {
  test('a 30 MB model is read off the page\u2019s thread: the page keeps answering while it reads', async ({ page, open }) => {
    // The stall itself (the longest gap between animation frames, navigation to ready, against
    // the default model's) is a speed figure: it moves with the machine's load, so it is logged
    // here, not bounded (the aim is 100 ms more than the default model; docs/models.md).
    test.setTimeout(300_000);
    const big = gridObj(30e6);
    expect(big.length).toBeGreaterThanOrEqual(30e6);
    await page.route('**/test-models/grid.obj', (route) => route.fulfill({ body: big, contentType: 'text/plain' }));
    let workerAsked = 0;
    page.on('request', (r) => {
      if (/obj-worker/.test(r.url())) workerAsked++;
    });
    await watchFrames(page);
    await open({ ...LOW });
    await expectReady(page);
    const d = await frameGaps(page);
    await open({ ...LOW, model: 'test-models/grid.obj' });
    await expectReady(page);
    const g = await frameGaps(page);
    console.log(`longest frame gap to ready: default model ${d.maxMs.toFixed(0)} ms (${d.frames} frames), 30 MB grid ${g.maxMs.toFixed(0)} ms (${g.frames} frames); long gaps: ${g.long.join(' ')}`);
    const mesh = await page.evaluate(() => window.wakefield!.stats.frames);
    expect(mesh).toBeGreaterThan(0);
    expect(workerAsked, 'the worker script was asked for').toBeGreaterThan(0);
    // Reading 30 MB takes seconds; the page's frames went on meanwhile.
    expect(g.frames).toBeGreaterThan(d.frames);
  });

  test('where the worker cannot start, the page reads the model itself, in slices, and draws meanwhile', async ({ page, open }) => {
    test.setTimeout(300_000);
    let workerAsked = 0;
    await page.route('**/obj-worker-*.js', (route) => {
      workerAsked++;
      return route.fulfill({ status: 404, body: 'no worker here' });
    });
    const text = gridObj(8e6, true);
    await page.route('**/test-models/grid-parts.obj', (route) => route.fulfill({ body: text, contentType: 'text/plain' }));
    await watchFrames(page);
    const started = Date.now();
    await open({ ...LOW, model: 'test-models/grid-parts.obj' });
    await expectReady(page);
    const tookMs = Date.now() - started;
    const gaps = await frameGaps(page);
    expect(workerAsked).toBeGreaterThan(0);
    console.log(`page's-thread read of 8 MB: ${tookMs} ms to ready, ${gaps.frames} frames, longest gap ${gaps.maxMs.toFixed(0)} ms`);
    // Many frames were drawn while it read: the read paused again and again.
    expect(gaps.frames).toBeGreaterThan(10);
  });

  test('under the strict Content Security Policy the model is read in a worker, and nothing is refused', async ({ page }) => {
    const workers: string[] = [];
    page.on('worker', (w) => workers.push(w.url()));
    await page.addInitScript(() => {
      const w = window as unknown as { violations: string[] };
      w.violations = [];
      document.addEventListener('securitypolicyviolation', (e) => w.violations.push(`${e.violatedDirective} ${e.blockedURI}`));
    });
    await page.goto('examples/csp.html');
    await page.waitForFunction(() => (document.getElementById('csp') as unknown as { wakefield?: { ready: Promise<void> } }).wakefield !== undefined);
    await page.evaluate(() => (document.getElementById('csp') as unknown as { wakefield: { ready: Promise<void> } }).wakefield.ready);
    expect(workers.some((u) => /obj-worker-.*\.js$/.test(u)), workers.join(', ')).toBe(true);
    expect(await page.evaluate(() => (window as unknown as { violations: string[] }).violations)).toEqual([]);
  });
});
