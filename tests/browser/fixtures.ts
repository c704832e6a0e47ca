import { test as base, expect, type Page } from '@playwright/test';

/**
 * Every browser test imports `test` and `expect` from here, and fails on any console error, page
 * error or GL error (one it causes on purpose it declares with `problemExpected()`). `open()`
 * loads index.html with options as URL parameters and waits for `ready` (or for the error panel).
 *
 * The check runs in an automatic fixture's teardown, not in a `test.afterEach` of this file: a
 * hook registered by an imported module attaches to the first spec file that imports it in a
 * worker, so the other files would go unchecked.
 *
 * The GL check reads `gl.getError()` on every canvas of the page, in the document and in every
 * open shadow root (each `<wake-field>`'s canvas lives in one), that holds a WebGL2 context. Which
 * canvases hold one is recorded as the contexts are made (see `recordContexts`): asking a canvas
 * for a context would make one where there was none. A test passes the check only if the page
 * ends with at least one live WebGL2 canvas, unless it says why not with `noCanvasExpected()`
 * (a test that never navigates its page needs no canvas and need not say so).
 */
type Fixtures = {
  problems: string[];
  open: (params?: Record<string, string | number | boolean>, path?: string) => Promise<void>;
  glCheck: void;
};

/** What one canvas said when checked. */
export interface CanvasReport {
  /** Where it is, for example `wake-field#csp › canvas` or `canvas#wakefield`. */
  canvas: string;
  /** `lost`: its context is lost (or released by destroy()), so it has no errors to read. */
  state: 'live' | 'lost';
  /** The errors gl.getError() gave, by name, until it gave NO_ERROR; reading clears them. */
  errors: string[];
}

/** The annotation that `noCanvasExpected()` adds; a test may also give it in its details. */
const NO_CANVAS = 'no-canvas';

/**
 * Declares that the test ends, on purpose, with no live Wakefield canvas on its page (an error
 * panel only, every element removed or destroyed, the page closed); `why` says which.
 */
export function noCanvasExpected(why: string): void {
  base.info().annotations.push({ type: NO_CANVAS, description: why });
}

/** Problems each running test said to expect, by test id (see `problemExpected`). */
const expectedProblems = new Map<string, RegExp[]>();

/**
 * Declares that the test causes, on purpose, a console or page error matching `pattern` (a model
 * it asks for that is not there, say). Matching errors do not fail the test; the pattern matching
 * none does, so a stale declaration shows.
 */
export function problemExpected(pattern: RegExp): void {
  const id = base.info().testId;
  expectedProblems.set(id, [...(expectedProblems.get(id) ?? []), pattern]);
}

/** The page-side key of the canvas → context registry (a symbol: no enumerable global). */
const REGISTRY = 'wakefield.test.contexts';

/**
 * Runs in every document before its own scripts: notes each canvas that getContext('webgl2') gave
 * a context, with that context, so the check neither creates contexts nor calls a getContext
 * that a test has wrapped. Tests that wrap getContext themselves wrap this one.
 */
function recordContexts(key: string): void {
  if (Symbol.for(key) in window) return;
  const contexts = new WeakMap<HTMLCanvasElement, WebGL2RenderingContext>();
  Object.defineProperty(window, Symbol.for(key), { value: contexts });
  const get = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
    const ctx = (get as (...a: unknown[]) => unknown).call(this, type, ...rest);
    if (type === 'webgl2' && ctx instanceof WebGL2RenderingContext) contexts.set(this, ctx);
    return ctx;
  } as typeof HTMLCanvasElement.prototype.getContext;
}

/**
 * Reads the GL errors of every canvas on the page that holds a WebGL2 context, in the document and
 * in open shadow roots at any depth. Throws when the page cannot be read (closed, navigating).
 */
export async function readCanvases(page: Page): Promise<CanvasReport[]> {
  return page.evaluate((key) => {
    const contexts = (window as unknown as Record<symbol, WeakMap<HTMLCanvasElement, WebGL2RenderingContext> | undefined>)[Symbol.for(key)];
    if (!contexts) {
      // A page never navigated (about:blank) has no canvas and ran no init script.
      const any = (root: Document | ShadowRoot): boolean =>
        Array.from(root.querySelectorAll('*')).some((el) => el instanceof HTMLCanvasElement || (!!el.shadowRoot && any(el.shadowRoot)));
      if (!any(document)) return [];
      throw new Error('the page has canvases but no context registry: it was not opened through the fixture');
    }
    const names: Record<number, string> = {
      0x500: 'INVALID_ENUM',
      0x501: 'INVALID_VALUE',
      0x502: 'INVALID_OPERATION',
      0x505: 'OUT_OF_MEMORY',
      0x506: 'INVALID_FRAMEBUFFER_OPERATION',
      0x9242: 'CONTEXT_LOST_WEBGL',
    };
    const label = (el: Element): string => {
      const root = el.getRootNode() as Document | ShadowRoot;
      let tag = el.localName;
      if (el.id) tag += `#${el.id}`;
      else {
        const same = Array.from(root.querySelectorAll(el.localName));
        if (same.length > 1) tag += `[${same.indexOf(el)}]`;
      }
      return root instanceof ShadowRoot ? `${label(root.host)} › ${tag}` : tag;
    };
    const out: { canvas: string; state: 'live' | 'lost'; errors: string[] }[] = [];
    const walk = (root: Document | ShadowRoot): void => {
      for (const el of Array.from(root.querySelectorAll('*'))) {
        const gl = el instanceof HTMLCanvasElement ? contexts.get(el) : undefined;
        if (gl) {
          const errors: string[] = [];
          // A context lost on purpose reports CONTEXT_LOST_WEBGL once, which is no fault.
          if (!gl.isContextLost()) {
            for (let e = gl.getError(), n = 0; e !== gl.NO_ERROR && n < 8; e = gl.getError(), n++) {
              errors.push(`${names[e] ?? 'error'} (0x${e.toString(16)})`);
            }
          }
          out.push({ canvas: label(el), state: gl.isContextLost() ? 'lost' : 'live', errors });
        }
        if (el.shadowRoot) walk(el.shadowRoot);
      }
    };
    walk(document);
    return out;
  }, REGISTRY);
}

/**
 * The GL check: what is wrong with the page's canvases, one line each; empty when all is well.
 * Reading clears the errors it reports. `canvas` says what the page should hold: `'live'` (the
 * default) at least one live WebGL2 canvas; `'none'` none (so a stale declaration shows); `'any'`
 * either (for a test that has already failed, which may have stopped anywhere).
 */
export async function checkGl(page: Page, { canvas = 'live' }: { canvas?: 'live' | 'none' | 'any' } = {}): Promise<string[]> {
  if (page.isClosed()) {
    return canvas === 'live' ? ['the page was closed before the GL check (a test that closes it says noCanvasExpected(why))'] : [];
  }
  let canvases: CanvasReport[];
  try {
    canvases = await readCanvases(page);
  } catch (e) {
    const message = (e as Error).message.split('\n')[0].replace(/^page\.evaluate: (Error: )?/, '');
    return [`the GL check could not read the page: ${message}`];
  }
  const problems = canvases.flatMap((c) => c.errors.map((e) => `${c.canvas}: gl.getError() gave ${e}`));
  const live = canvases.filter((c) => c.state === 'live').map((c) => c.canvas);
  const lost = canvases.filter((c) => c.state === 'lost').map((c) => c.canvas);
  if (canvas === 'live' && !live.length) {
    const seen = lost.length ? ` (only lost ones: ${lost.join(', ')})` : '';
    problems.push(`no live WebGL2 canvas on the page${seen}: a test that ends without one on purpose says noCanvasExpected(why)`);
  }
  if (canvas === 'none' && live.length) {
    problems.push(`the test said noCanvasExpected(), but the page has a live WebGL2 canvas: ${live.join(', ')}`);
  }
  return problems;
}

declare global {
  /**
   * In the page: runs `f` and says what became of it, 'accepted' or '<error name>: <message>',
   * so a test can check a refused call's exact words.
   */
  function wfAttempt(f: () => void): string;
}

/** Puts wfAttempt on the page before its scripts run (page functions cannot import). */
function defineAttempt(): void {
  (globalThis as { wfAttempt?: (f: () => void) => string }).wfAttempt = (f) => {
    try {
      f();
      return 'accepted';
    } catch (e) {
      return `${(e as Error).name}: ${(e as Error).message}`;
    }
  };
}

export const test = base.extend<Fixtures>({
  problems: async ({ page }, use) => {
    const problems: string[] = [];
    page.on('console', (m) => {
      // A failed load names no URL in its text; the message's location has it.
      const url = m.text().startsWith('Failed to load resource') ? ` (${m.location().url})` : '';
      if (m.type() === 'error') problems.push(`console.error: ${m.text()}${url}`);
    });
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    page.on('crash', () => problems.push('the page crashed'));
    await use(problems);
  },
  open: async ({ page, problems }, use) => {
    void problems;
    await use(async (params = {}, path = 'index.html') => {
      // The page's default is a wind sea (wind 5); the tests of the wake, the boat and the page
      // run on glassy water unless they ask for wind, so their pictures show what they test
      // (tests/browser/wind-sea.spec.ts is the wind sea's).
      if (path === 'index.html' && !('wind' in params)) params = { ...params, wind: 0 };
      const q = new URLSearchParams(Object.entries(params).map(([k, v]) => [k, String(v)]));
      await page.goto(`${path}${q.size ? `?${q}` : ''}`);
      await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading', null, { timeout: 60_000 });
    });
  },
  glCheck: [
    async ({ page, problems }, use, testInfo) => {
      await page.addInitScript(recordContexts, REGISTRY);
      await page.addInitScript(defineAttempt);
      await use();
      const declared = testInfo.annotations.some((a) => a.type === NO_CANVAS);
      // A test whose body failed (or skipped) may have stopped anywhere: its GL errors still count.
      const failed = testInfo.status !== 'passed';
      // A test that never navigated its page (one that reads files, say) has nothing to draw.
      const idle = !page.isClosed() && page.url() === 'about:blank';
      const gl = await checkGl(page, { canvas: failed || (idle && !declared) ? 'any' : declared ? 'none' : 'live' });
      const expected = expectedProblems.get(testInfo.testId) ?? [];
      expectedProblems.delete(testInfo.testId);
      const unexpected = problems.filter((p) => !expected.some((re) => re.test(p)));
      const unmet = failed ? [] : expected.filter((re) => !problems.some((p) => re.test(p))).map((re) => `${re}`);
      // Soft, so that a test failing more than one of them hears of each.
      expect.soft(unexpected, 'console or page errors').toEqual([]);
      expect.soft(unmet, 'problemExpected() patterns that matched no console or page error').toEqual([]);
      expect.soft(gl, 'the GL check after the test').toEqual([]);
    },
    { auto: true },
  ],
});

/**
 * Points the page's camera, draws after `steps` more steps (0: the same instant drawn again)
 * and compares the canvas with the baseline `name`.
 */
export async function expectView(page: Page, name: string, camera: Record<string, unknown>, steps = 0): Promise<void> {
  await page.evaluate(([c, n]) => {
    const wf = window.wakefield!;
    wf.setCamera(c as never);
    wf.step(n);
  }, [camera, steps] as const);
  await expect(page.locator('canvas')).toHaveScreenshot(name);
}

/**
 * Loses the WebGL context of the page's first canvas (WEBGL_lose_context) and waits for the
 * event; the extension is kept for `restoreContext`, since a lost context hands out none.
 */
export async function loseContext(page: Page): Promise<void> {
  await page.evaluate(async () => {
    const canvas = document.querySelector('canvas')!;
    const lost = new Promise((res) => canvas.addEventListener('webglcontextlost', res, { once: true }));
    const ext = canvas.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
    (window as unknown as { loseExt: WEBGL_lose_context }).loseExt = ext;
    ext.loseContext();
    await lost;
  });
}

/** Gives back the context `loseContext` took and waits for the restore event. */
export async function restoreContext(page: Page): Promise<void> {
  await page.evaluate(async () => {
    const canvas = document.querySelector('canvas')!;
    const restored = new Promise((res) => canvas.addEventListener('webglcontextrestored', res, { once: true }));
    (window as unknown as { loseExt: WEBGL_lose_context }).loseExt.restoreContext();
    await restored;
  });
}

/** Calms the page's water at this instant (writeWater of a calm copy): the wake taken out, the boat, camera and wind sea as they are. */
export async function calmWater(page: Page): Promise<void> {
  await page.evaluate(() => {
    const wf = window.wakefield!;
    const w = wf.readWater();
    w.height.fill(0);
    w.velocity.fill(0);
    w.spray.fill(0);
    wf.writeWater(w);
  });
}

export async function expectReady(page: Page): Promise<void> {
  const state = await page.evaluate(() => document.documentElement.dataset.state);
  if (state !== 'ready') {
    const text = await page.locator('.wf-error').textContent().catch(() => null);
    throw new Error(`page state is ${state}: ${text ?? '(no error panel)'}`);
  }
}

export { expect };

/** What readWater() and boat give, brought into the test; arrays as Float32Array. */
export interface WaterRead {
  field: { size: number; cellSizeM: number; originX: number; originZ: number; height: Float32Array; velocity: Float32Array; spray: Float32Array };
  boat: { x: number; z: number; headingRad: number; speedMps: number; throttle: number; rudder: number; heaveM: number; pitchRad: number; rollRad: number };
}

/** readWater() and boat from window.wakefield; the arrays cross as base64 (a 512² array as JSON numbers is ~5 MB). */
export async function readWater(page: Page): Promise<WaterRead> {
  const r = await page.evaluate(() => {
    const wf = window.wakefield!;
    const w = wf.readWater();
    const b64 = (a: Float32Array): string => {
      const bytes = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
      let s = '';
      for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
      return btoa(s);
    };
    return { size: w.size, cellSizeM: w.cellSizeM, originX: w.originX, originZ: w.originZ, height: b64(w.height), velocity: b64(w.velocity), spray: b64(w.spray), boat: wf.boat };
  });
  const f32 = (s: string): Float32Array => {
    const bytes = Buffer.from(s, 'base64');
    const out = new Float32Array(bytes.length / 4);
    new Uint8Array(out.buffer).set(bytes);
    return out;
  };
  return { field: { size: r.size, cellSizeM: r.cellSizeM, originX: r.originX, originZ: r.originZ, height: f32(r.height), velocity: f32(r.velocity), spray: f32(r.spray) }, boat: r.boat };
}

/** A drawing buffer's pixels as RGBA bytes, its width and height. */
export interface DrawnPixels { w: number; h: number; data: number[] }

/**
 * The page's canvas's drawing buffer at its own size: drawn again (step(0) runs no step) and read
 * in the same task. A screenshot would be the canvas scaled to its CSS size, which blends
 * neighbouring codes (the debug views' position encoding).
 */
export async function drawnPixels(page: Page): Promise<DrawnPixels> {
  return page.evaluate(async () => {
    window.wakefield!.step(0);
    const url = document.querySelector('canvas')!.toDataURL('image/png');
    const img = new Image();
    img.src = url;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d')!;
    g.drawImage(img, 0, 0);
    return { w: img.width, h: img.height, data: Array.from(g.getImageData(0, 0, img.width, img.height).data) };
  });
}
