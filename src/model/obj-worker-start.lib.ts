/**
 * Starts the OBJ worker, for the library: `wakefield-obj-worker.js`, built on its own
 * (`vite.worker.config.ts`), lies beside `wakefield.js`, and is found relative to it, as the
 * default model is. The URL is made apart from `new Worker` so that no bundler takes the file
 * for one of its own: where a bundle leaves the file behind, the worker fails to start and
 * the model is read on the page's thread instead (docs/models.md).
 */
const WORKER_FILE = './wakefield-obj-worker.js';

export function startObjWorker(): Worker {
  const url = new URL(WORKER_FILE, import.meta.url);
  return new Worker(url, { type: 'module', name: 'wakefield-obj' });
}
