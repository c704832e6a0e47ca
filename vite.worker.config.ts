import { defineConfig } from 'vite';
import { libraryFile } from './vite.lib.config.ts';

// The library's OBJ worker: dist/wakefield-obj-worker.js, one self-contained ES module (the
// parser is in it, as it is in wakefield.js), which wakefield.js starts from beside itself.
// A file of its own, not a blob: or data: URL, so a strict Content Security Policy
// (script-src 'self') allows it. Minified as the library is.
export default defineConfig({
  publicDir: false,
  define: { __WAKEFIELD_LIBRARY__: 'true' },
  build: libraryFile('src/model/obj-worker.ts', 'wakefield-obj-worker.js'),
});
