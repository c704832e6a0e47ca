/**
 * Starts the OBJ worker, for the page and the dev server: Vite sees this `new Worker(new URL(…))`
 * and bundles `obj-worker.ts` as a file of its own beside the page's script (a same-origin
 * script, which a strict Content Security Policy allows where it refuses blob: and data:). The
 * library build swaps this module for `obj-worker-start.lib.ts`.
 */
export function startObjWorker(): Worker {
  return new Worker(new URL('./obj-worker.ts', import.meta.url), { type: 'module', name: 'wakefield-obj' });
}
