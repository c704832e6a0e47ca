import { defineConfig } from 'vite';
import { resolve } from 'node:path';
import { glslStrip } from './scripts/glsl-strip.ts';

// The library: dist/wakefield.js, one ES module (shaders inlined as text), next to the page's
// files so its default model (models/boat.obj, relative to the embedding document) can be
// served from the same place. Types come from tsc (tsconfig.lib.json).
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
