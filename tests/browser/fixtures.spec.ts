// The fixture's own checks: that the GL check sees canvases in shadow roots, says which one
// erred, creates no context, and fails a page that has no Wakefield canvas unless told.
import { test, expect, checkGl, noCanvasExpected, readCanvases } from './fixtures.ts';

type El = HTMLElement & { wakefield: import('../../src/index.ts').Wakefield | null };

test.describe('the GL check', () => {
  test("finds an error made inside a <wake-field>'s shadow canvas, and names that canvas", async ({ page }) => {
    await page.goto('examples/embed.html');
    await page.waitForFunction(() => ['left', 'right'].every((id) => ((document.getElementById(id) as El | null)?.wakefield?.stats.frames ?? 0) > 0), null, { timeout: 60_000 });
    expect(await checkGl(page)).toEqual([]);
    await page.evaluate(() => {
      const gl = (document.getElementById('right') as El).shadowRoot!.querySelector('canvas')!.getContext('webgl2')!;
      gl.bindTexture(0x1234, null); // no such target: INVALID_ENUM
      gl.viewport(0, 0, -1, -1); // a negative size: INVALID_VALUE
    });
    expect(await checkGl(page)).toEqual([
      'wake-field#right › canvas: gl.getError() gave INVALID_ENUM (0x500)',
      'wake-field#right › canvas: gl.getError() gave INVALID_VALUE (0x501)',
    ]);
    // Reading cleared them, so the fixture's own check after the test passes.
    expect(await checkGl(page)).toEqual([]);
  });

  test('checks every WebGL2 canvas in the document and in shadow roots, lost ones aside, and makes no context', async ({ page }) => {
    await page.goto('examples/csp.html');
    await page.waitForFunction(() => ((document.getElementById('csp') as El | null)?.wakefield?.stats.frames ?? 0) > 0, null, { timeout: 60_000 });
    await page.evaluate(() => {
      const bare = document.createElement('canvas'); // no context, and it must keep none
      bare.id = 'bare';
      const flat = document.createElement('canvas'); // a 2-D one: not Wakefield's
      flat.id = 'flat';
      flat.getContext('2d');
      const gone = document.createElement('canvas');
      gone.id = 'gone';
      gone.getContext('webgl2')!.getExtension('WEBGL_lose_context')!.loseContext();
      // A shadow root within a shadow root.
      const outer = document.createElement('div');
      outer.id = 'outer';
      const inner = document.createElement('section');
      inner.id = 'inner';
      outer.attachShadow({ mode: 'open' }).append(inner);
      const deep = document.createElement('canvas');
      deep.getContext('webgl2');
      inner.attachShadow({ mode: 'open' }).append(deep);
      document.body.append(bare, flat, gone, outer);
    });
    expect(await readCanvases(page)).toEqual([
      { canvas: 'wake-field#csp › canvas', state: 'live', errors: [] },
      { canvas: 'canvas#gone', state: 'lost', errors: [] },
      { canvas: 'div#outer › section#inner › canvas', state: 'live', errors: [] },
    ]);
    // The check asked no canvas for a context: the bare one can still take a 2-D one.
    expect(await page.evaluate(() => (document.getElementById('bare') as HTMLCanvasElement).getContext('2d') !== null)).toBe(true);
  });

  test("index.html's canvas is found, and a page without any fails the check unless the test says so", async ({ page, open }) => {
    await open({ clock: 'manual', quality: 'low', hud: false });
    expect(await readCanvases(page)).toEqual([{ canvas: 'canvas#wakefield', state: 'live', errors: [] }]);
    expect(await checkGl(page, { canvas: 'none' })).toEqual([
      'the test said noCanvasExpected(), but the page has a live WebGL2 canvas: canvas#wakefield',
    ]);
    await page.evaluate(() => window.wakefield!.destroy());
    expect(await checkGl(page)).toEqual([
      'no live WebGL2 canvas on the page (only lost ones: canvas#wakefield): a test that ends without one on purpose says noCanvasExpected(why)',
    ]);
    await page.route('**/no-boat.html', (r) => r.fulfill({ contentType: 'text/html', body: '<!doctype html><p>No boat here.</p>' }));
    await page.goto('no-boat.html');
    expect(await checkGl(page)).toEqual([
      'no live WebGL2 canvas on the page: a test that ends without one on purpose says noCanvasExpected(why)',
    ]);
    expect(await checkGl(page, { canvas: 'none' })).toEqual([]);
    noCanvasExpected('this test ends on a page without a canvas');
  });

  test('a page that cannot be read fails the check; one the test closed passes only when said', async ({ page, context }) => {
    const other = await context.newPage(); // not the fixture's: no registry in it
    await other.goto('examples/csp.html');
    expect(await checkGl(other)).toEqual(['the GL check could not read the page: the page has canvases but no context registry: it was not opened through the fixture']);
    await other.close();
    expect(await checkGl(other)).toEqual(['the page was closed before the GL check (a test that closes it says noCanvasExpected(why))']);
    expect(await checkGl(other, { canvas: 'none' })).toEqual([]);
    await page.close();
    noCanvasExpected('this test closes its page');
  });
});
