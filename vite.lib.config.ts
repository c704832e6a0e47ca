import { defineConfig } from 'vite';
import { resolve } from 'node:path';
import { glslStrip } from './scripts/glsl-strip.ts';

// The library: dist/wakefield.js, one ES module (shaders inlined as text), next to the page's
// files: its default model, models/boat.obj, is found relative to the library's own file
// (import.meta.url), so dist/models/ must travel with it. Types come from tsc (tsconfig.lib.json).
//
// Minified, whitespace included, with a source map (sources inlined) beside it. Vite's ES-library
// default mangles names but keeps the whitespace, which is neither readable nor small. Minified,
// it is small for pages that load the file as it is; a bundler's output is the same size either way, since
// the /* @__PURE__ */ annotations survive and importing the file defines <wake-field>, which
// reaches all of it. Class names do not survive mangling (they did not before either), so an
// error's `name` must be a fixed string, not `new.target.name`.
//
// The OBJ worker is not in this file: it is dist/wakefield-obj-worker.js (vite.worker.config.ts),
// started from beside wakefield.js; the alias swaps in the module that starts it so (the page's
// build lets Vite bundle the worker instead). docs/models.md says why.
/** One self-contained, minified ES module in dist/ from `entry`, the library's way. */
export function libraryFile(entry: string, fileName: string) {
  return {
    outDir: 'dist',
    emptyOutDir: false,
    target: 'es2022',
    sourcemap: true,
    lib: { entry: resolve(import.meta.dirname, entry), formats: ['es' as const], fileName: () => fileName },
    rolldownOptions: {
      output: { minify: { compress: true, mangle: true, codegen: { removeWhitespace: true } } },
    },
  };
}

export default defineConfig({
  publicDir: false,
  plugins: [glslStrip()],
  define: { __WAKEFIELD_LIBRARY__: 'true' },
  resolve: {
    alias: [{ find: /^\.\/obj-worker-start\.ts$/, replacement: resolve(import.meta.dirname, 'src/model/obj-worker-start.lib.ts') }],
  },
  build: libraryFile('src/index.ts', 'wakefield.js'),
});
