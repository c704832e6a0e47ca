import { defineConfig } from 'vite';
import { resolve } from 'node:path';
import { glslStrip } from './scripts/glsl-strip.ts';

// The library: dist/wakefield.js, one ES module (shaders inlined as text), next to the page's
// files: its default model, models/boat.obj, is found relative to the library's own file
// (import.meta.url), so dist/models/ must travel with it. Types come from tsc (tsconfig.lib.json).
export default defineConfig({
  publicDir: false,
  plugins: [glslStrip()],
  define: { __WAKEFIELD_LIBRARY__: 'true' },
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    target: 'es2022',
    sourcemap: true,
    lib: {
      entry: resolve(import.meta.dirname, 'src/index.ts'),
      formats: ['es'],
      fileName: () => 'wakefield.js',
    },
  },
});
