/**
 * Set by the bundler (`define` in vite.config.ts and vite.lib.config.ts): true in
 * `dist/wakefield.js`, false in the page and the dev server.
 */
declare const __WAKEFIELD_LIBRARY__: boolean;
