import { defineConfig } from 'vite';
import { resolve } from 'node:path';
import { glslStrip } from './scripts/glsl-strip.ts';

// The page is built as a static site with relative asset URLs (base './'), so dist/ works from
// any static host and from a sub-path.
export default defineConfig({
  base: './',
  plugins: [glslStrip()],
  define: { __WAKEFIELD_LIBRARY__: 'false' },
  // A missing file is a 404, not index.html: the page and the examples are separate pages.
  appType: 'mpa',
  build: {
    outDir: 'dist',
    target: 'es2022',
    sourcemap: true,
    rollupOptions: {
      input: {
        main: resolve(import.meta.dirname, 'index.html'),
        embed: resolve(import.meta.dirname, 'examples/embed.html'),
        csp: resolve(import.meta.dirname, 'examples/csp.html'),
      },
    },
  },
  preview: { host: '127.0.0.1', port: 4173, strictPort: true },
});
