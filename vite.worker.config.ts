import { defineConfig } from 'vite';
import { resolve } from 'node:path';

// The library's OBJ worker: dist/wakefield-obj-worker.js, one self-contained ES module (the
// parser is in it, as it is in wakefield.js), which wakefield.js starts from beside itself.
// A file of its own, not a blob: or data: URL, so a strict Content Security Policy
// (script-src 'self') allows it. Minified as the library is.
export default defineConfig({
  publicDir: false,
  define: { __WAKEFIELD_LIBRARY__: 'true' },
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    target: 'es2022',
    sourcemap: true,
    lib: {
      entry: resolve(import.meta.dirname, 'src/model/obj-worker.ts'),
      formats: ['es'],
      fileName: () => 'wakefield-obj-worker.js',
    },
    rolldownOptions: {
      output: { minify: { compress: true, mangle: true, codegen: { removeWhitespace: true } } },
    },
  },
});
