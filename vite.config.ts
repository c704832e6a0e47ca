import { defineConfig } from 'vite';
import { resolve } from 'node:path';

// The page is built as a static site with relative asset URLs (base './'), so dist/ works from
// any static host and from a sub-path.
export default defineConfig({
  base: './',
  build: {
    outDir: 'dist',
    target: 'es2022',
    sourcemap: true,
    rollupOptions: {
      input: {
        main: resolve(import.meta.dirname, 'index.html'),
      },
    },
  },
  preview: { host: '127.0.0.1', port: 4173, strictPort: true },
});
