import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, renameSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, relative, resolve, sep } from 'node:path';
import { gzipSync } from 'node:zlib';
import type { AddressInfo } from 'node:net';
import { test, expect } from './fixtures.ts';

/**
 * The npm package, as a user gets it: `npm pack` of the built checkout, unpacked into a scratch
 * folder, served by a static server of its own, imported by a page with nothing else on it, and
 * installed into a TypeScript + bundler project. It tests dist/ as `npm run build` left it
 * (`npm test` builds first).
 */

type El = HTMLElement & { wakefield: import('../../src/index.ts').Wakefield | null };

const root = resolve(import.meta.dirname, '../..');
const BUILT = ['dist/wakefield.js', 'dist/wakefield.js.map', 'dist/wakefield-obj-worker.js', 'dist/types/index.d.ts', 'dist/models/boat.obj'];
/**
 * The library's gzipped budget, in bytes: the water and its far field, the wind sea and the
 * buoyancy, the OBJ reader's page side with its fallback, the synthesised sound, the spray and
 * the foam's lace (64.3 KB built). The worker is a file of its own, not counted here.
 */
const GZIP_BUDGET = 68 * 1024;

let scratch = '';
let tarball = '';
let packed: string[] = [];

function walk(dir: string): string[] {
  return readdirSync(dir).flatMap((n) => {
    const p = join(dir, n);
    return statSync(p).isDirectory() ? walk(p) : [p];
  });
}

/** Unpacks the tarball into `into` (npm's tarballs hold one folder, package/); returns it. */
function unpack(into: string): string {
  mkdirSync(into, { recursive: true });
  execFileSync('tar', ['-xzf', tarball, '-C', into]);
  return join(into, 'package');
}

test.beforeAll(() => {
  const missing = BUILT.filter((f) => !existsSync(join(root, f)));
  if (missing.length) throw new Error(`dist/ is not built (missing ${missing.join(', ')}): run \`npm run build\` first (\`npm test\` does).`);
  scratch = mkdtempSync(join(tmpdir(), 'wakefield-pack-'));
  // --ignore-scripts: prepack would build again, rewriting dist/ under the preview server the
  // other tests use; this packs the build that is there.
  const out = execFileSync('npm', ['pack', '--ignore-scripts', '--json', '--pack-destination', scratch], { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  const [info] = JSON.parse(out) as { filename: string; files: { path: string }[] }[];
  tarball = join(scratch, info.filename);
  packed = info.files.map((f) => f.path).sort();
});

test.afterAll(() => {
  if (scratch) rmSync(scratch, { recursive: true, force: true });
});

test.describe('the npm package', () => {
  test('ships the library, its source map and types, the default model, README and LICENSE: nothing else', () => {
    const types = walk(join(root, 'dist/types')).map((p) => relative(root, p).split(sep).join('/'));
    const expected = ['LICENSE', 'README.md', 'package.json', 'dist/wakefield.js', 'dist/wakefield.js.map', 'dist/wakefield-obj-worker.js', 'dist/wakefield-obj-worker.js.map', 'dist/models/boat.obj', ...types].sort();
    expect(packed).toEqual(expected);
    expect(types.every((t) => t.endsWith('.d.ts'))).toBe(true);
    for (const p of packed) expect(p, 'the page build, sources and tests stay out').not.toMatch(/^(src|tests|shaders|examples|scripts|public|docs)\/|^dist\/(index\.html|assets|examples)/);

    const dir = unpack(join(scratch, 'manifest'));
    const pkg = JSON.parse(readFileSync(join(dir, 'package.json'), 'utf8'));
    expect(pkg.private, 'a private package cannot be published').toBeUndefined();
    expect(pkg.license).toBe('MIT');
    const license = readFileSync(join(dir, 'LICENSE'), 'utf8');
    expect(license).toContain('MIT License');
    expect(license).toContain('Copyright (c) 2026 Wakefield contributors');
    // Importing the file defines <wake-field>: a bundler must keep `import 'wakefield'`. (Its
    // source, src/index.ts, is named too, for this project's own page build; it does not ship.)
    expect(pkg.sideEffects).toEqual(['./dist/wakefield.js', './src/index.ts']);
    const js = readFileSync(join(dir, 'dist/wakefield.js'));
    expect(js.toString('utf8').trimEnd().endsWith('//# sourceMappingURL=wakefield.js.map')).toBe(true);
    expect(gzipSync(js).length, 'dist/wakefield.js gzipped, bytes').toBeLessThanOrEqual(GZIP_BUDGET);
  });

  test('unpacked and served as it is, its entry defines <wake-field>, which loads its model from beside wakefield.js and draws', async ({ page }, testInfo) => {
    const dir = unpack(join(scratch, 'served'));
    // Listeners go on before the module runs (a classic script runs as it is parsed), so the
    // `load` cannot come first.
    writeFileSync(
      join(dir, 'index.html'),
      `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>wakefield, from its package</title></head>
<body style="margin:0">
<wake-field quality="low" clock="manual" style="width:320px;height:240px"></wake-field>
<script>
  window.seen = { loads: 0, errors: [] };
  const el = document.querySelector('wake-field');
  el.addEventListener('load', () => window.seen.loads++);
  el.addEventListener('error', (e) => window.seen.errors.push(String(e.detail && e.detail.message)));
</script>
<script type="module">import './dist/wakefield.js';</script>
</body></html>
`,
    );
    const requests: string[] = [];
    const server = await serve(dir, requests);
    try {
      const port = (server.address() as AddressInfo).port;
      await page.goto(`http://127.0.0.1:${port}/index.html`);
      type Seen = { loads: number; errors: string[] };
      await page.waitForFunction(() => {
        const s = (window as unknown as { seen: Seen }).seen;
        return s.loads > 0 || s.errors.length > 0;
      }, null, { timeout: 45_000 });
      const r = await page.evaluate(() => {
        const seen = (window as unknown as { seen: Seen }).seen;
        const el = document.querySelector('wake-field') as El;
        const wf = el.wakefield;
        if (!wf) return { seen, instance: false, defined: !!customElements.get('wake-field') };
        // One frame, copied in the same task (the drawing buffer is not preserved).
        wf.step(1);
        const src = el.shadowRoot!.querySelector('canvas')!;
        const c = document.createElement('canvas');
        c.width = src.width;
        c.height = src.height;
        const ctx = c.getContext('2d')!;
        ctx.drawImage(src, 0, 0);
        const px = ctx.getImageData(0, 0, c.width, c.height).data;
        let dark = 0;
        const sum = [0, 0, 0];
        const colours = new Set<number>();
        for (let i = 0; i < px.length; i += 4) {
          if (Math.max(px[i], px[i + 1], px[i + 2]) < 16) dark++;
          for (let k = 0; k < 3; k++) sum[k] += px[i + k];
          colours.add(((px[i] >> 4) << 8) | ((px[i + 1] >> 4) << 4) | (px[i + 2] >> 4));
        }
        const n = px.length / 4;
        return {
          seen,
          instance: true,
          defined: !!customElements.get('wake-field'),
          frames: wf.stats.frames,
          quality: wf.options.quality,
          size: [c.width, c.height],
          darkShare: dark / n,
          mean: sum.map((s) => s / n),
          colours: colours.size,
        };
      });
      await page.locator('wake-field').screenshot({ path: testInfo.outputPath('package-page.png') });
      expect(r.seen.errors).toEqual([]);
      expect(r.seen.loads).toBe(1);
      expect(r.defined).toBe(true);
      expect(r.instance).toBe(true);
      expect(r.quality).toBe('low');
      expect(r.frames).toBeGreaterThan(1);
      // Sky, sea and boat: not black, not one flat colour.
      expect(r.darkShare!).toBeLessThan(0.02);
      expect(r.colours!).toBeGreaterThan(20);
      expect(r.mean![2]).toBeGreaterThan(60);
      // The default model came from the package layout, beside dist/wakefield.js (not beside
      // the page, /models/boat.obj), and nothing was missing.
      const models = requests.filter((q) => q.includes('.obj'));
      expect(models.length).toBeGreaterThan(0);
      expect(new Set(models)).toEqual(new Set(['200 /dist/models/boat.obj']));
      expect(requests.filter((q) => !q.startsWith('200 '))).toEqual([]);
      expect(requests).toContain('200 /dist/wakefield.js');
      // The model was read in the worker beside it.
      expect(requests).toContain('200 /dist/wakefield-obj-worker.js');
    } finally {
      await new Promise((res) => server.close(res));
    }
  });

  test('installed in a project, TypeScript finds its types and a bundler keeps the element and finds the model', async () => {
    test.setTimeout(60_000);
    const project = join(scratch, 'project');
    const modules = join(project, 'node_modules');
    const dir = unpack(modules);
    renameSync(dir, join(modules, 'wakefield'));
    writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
    writeFileSync(
      join(project, 'main.ts'),
      `import { createWakefield, WakeFieldElement, OptionError, type WakefieldOptions, type BoatState } from 'wakefield';
import boatUrl from 'wakefield/models/boat.obj?url';
const options: WakefieldOptions = { clock: 'manual', quality: 'low', seed: 7, model: boatUrl };
const wf = createWakefield(document.createElement('canvas'), options);
const boat: BoatState = wf.boat;
wf.setBoat({ throttle: boat.throttle });
const el = document.querySelector('wake-field');
if (el instanceof WakeFieldElement) el.wakefield?.step(1);
export const isOptionError = (e: unknown): e is OptionError => e instanceof OptionError;
// @ts-expect-error: not an option (the types are real, not any)
export const bad: WakefieldOptions = { nonsense: 1 };
`,
    );
    writeFileSync(join(project, 'url.d.ts'), `declare module '*?url' { const url: string; export default url; }\n`);
    // NodeNext is the strictest resolution (exports, .js specifiers in the .d.ts files); no
    // ambient types (no vite/client, no node), and the package's own .d.ts files are checked.
    writeFileSync(
      join(project, 'tsconfig.json'),
      JSON.stringify({
        compilerOptions: { target: 'ES2022', module: 'NodeNext', moduleResolution: 'NodeNext', lib: ['ES2022', 'DOM'], strict: true, noEmit: true, skipLibCheck: false, types: [] },
        files: ['main.ts', 'url.d.ts'],
      }),
    );
    const tsc = join(root, 'node_modules/typescript/bin/tsc');
    try {
      execFileSync(process.execPath, [tsc, '-p', project], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
    } catch (e) {
      throw new Error(`tsc failed in a project using the package:\n${(e as { stdout?: string }).stdout ?? e}`);
    }

    // A bare `import 'wakefield'` (the README's) must survive the bundler's tree-shaking.
    writeFileSync(join(project, 'index.html'), `<wake-field></wake-field><script type="module" src="./side.js"></script><script type="module" src="./model.js"></script>\n`);
    writeFileSync(join(project, 'side.js'), `import 'wakefield';\n`);
    writeFileSync(join(project, 'model.js'), `import boatUrl from 'wakefield/models/boat.obj?url';\ndocument.querySelector('wake-field').setAttribute('model', boatUrl);\n`);
    const { build } = await import('vite');
    await build({ root: project, configFile: false, logLevel: 'silent', build: { outDir: 'out', emptyOutDir: true } });
    const built = walk(join(project, 'out')).map((p) => relative(join(project, 'out'), p).split(sep).join('/'));
    const js = built.filter((p) => p.endsWith('.js')).map((p) => readFileSync(join(project, 'out', p), 'utf8')).join('\n');
    expect(js).toContain('customElements.define');
    expect(js).toContain('wake-field');
    expect(built.some((p) => /^assets\/boat-[\w-]+\.obj$/.test(p)), `the model among ${built.join(', ')}`).toBe(true);
  });
});

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.map': 'application/json',
  '.json': 'application/json',
  '.obj': 'text/plain; charset=utf-8',
};

/** A static server for `dir` on a free port of 127.0.0.1; logs "status path" per request. */
function serve(dir: string, log: string[]): Promise<Server> {
  const server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://localhost').pathname);
    const file = resolve(dir, `.${path}`);
    let status = 200;
    if (!file.startsWith(dir + sep)) status = 403;
    else if (!existsSync(file) || !statSync(file).isFile()) status = 404;
    log.push(`${status} ${path}`);
    if (status !== 200) {
      res.writeHead(status).end();
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-store' });
    res.end(readFileSync(file));
  });
  return new Promise((res, rej) => {
    server.once('error', rej);
    server.listen(0, '127.0.0.1', () => res(server));
  });
}
