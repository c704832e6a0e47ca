/**
 * Reading a model without freezing the page: the fetch and the parse run in a worker
 * (`obj-worker.ts`), and the mesh comes back as transferred buffers. Where no worker starts (no
 * Worker at all, a policy that refuses it, its file missing), the page's thread reads the model
 * itself, in slices of a few milliseconds between which the page draws and answers.
 */
import { loadObjWith, type LoadObjOptions, type LoadProgress } from './load.ts';
import { buildObjSteps } from './obj-builder.ts';
import { ObjScanner } from './obj-scanner.ts';
import { meshFromData, type MeshData } from './mesh-data.ts';
import type { ObjMesh } from './obj.ts';
import { errorFromData, type ReadRequest, type WorkerReply } from './obj-worker-messages.ts';
import { startObjWorker } from './obj-worker-start.ts';
import { rememberSheerPlane } from './sheer-plane.ts';

export interface ReadObjOptions {
  /** Told how the download and the parse go, as {@link loadObj}'s `onProgress` is. */
  onProgress?: (progress: LoadProgress) => void;
  /** Aborting it cancels the read: the worker is stopped, the promise rejects with its reason. */
  signal?: AbortSignal;
  timeoutMs?: number;
  /**
   * Starts the worker; null reads on the page's thread. Tests pass their own; by default the
   * worker file of this build.
   */
  startWorker?: (() => Worker) | null;
  /** The fetch for the page's-thread read (tests pass a fake). */
  fetch?: typeof fetch;
}

/** How long the page's-thread read works before it lets the page draw (ms). */
export const SLICE_MS = 8;

/**
 * Fetches and parses the OBJ model at `url` (absolute) off the page's thread where it can, on it
 * in slices where it cannot. Throws what {@link loadObj} throws, the same classes with the same
 * messages, from either path, or the signal's reason once aborted.
 */
export function readObj(url: string, options: ReadObjOptions = {}): Promise<ObjMesh> {
  const start = options.startWorker === undefined ? (typeof Worker === 'function' ? startObjWorker : null) : options.startWorker;
  if (start === null) return readHere(url, options);
  let worker: Worker;
  try {
    worker = start();
  } catch {
    return readHere(url, options);
  }
  return readInWorker(worker, url, options);
}

function readInWorker(worker: Worker, url: string, options: ReadObjOptions): Promise<ObjMesh> {
  const { signal, onProgress } = options;
  return new Promise<ObjMesh>((resolve, reject) => {
    let settled = false;
    // Told here from the start, and timed here: the worker's first word waits for a page
    // thread that may be busy starting up, and a notice's delay must not wait with it.
    const started = performance.now();
    let last: LoadProgress = { loadedBytes: 0, totalBytes: null, elapsedMs: 0, parsing: false, done: false };
    const tell = (p: LoadProgress) => onProgress?.({ ...p, elapsedMs: performance.now() - started });
    const end = (): boolean => {
      if (settled) return false;
      settled = true;
      worker.terminate();
      signal?.removeEventListener('abort', onAbort);
      return true;
    };
    const done = () => tell({ ...last, done: true });
    const onAbort = () => {
      if (end()) reject(signal!.reason);
    };
    if (signal?.aborted) {
      onAbort();
      return;
    }
    signal?.addEventListener('abort', onAbort, { once: true });
    worker.onmessage = (e: MessageEvent<WorkerReply>) => {
      const reply = e.data;
      if (reply.type === 'progress') {
        last = reply.progress;
        tell(last);
      } else if (end()) {
        done();
        if (reply.type === 'mesh') {
          const mesh = meshFromData(reply.mesh);
          if (reply.sheer) rememberSheerPlane(mesh, reply.sheer.groups, reply.sheer.plane);
          resolve(mesh);
        } else reject(errorFromData(reply.error));
      }
    };
    // The worker did not start (its file refused or missing) or died: read here instead.
    const failed = (e: Event) => {
      e.preventDefault();
      if (end()) readHere(url, options).then(resolve, reject);
    };
    worker.onerror = failed;
    worker.onmessageerror = failed;
    tell(last);
    const request: ReadRequest = { url, timeoutMs: options.timeoutMs };
    worker.postMessage(request);
  });
}

/** The page's-thread read: download as loadObj does, then parse in slices of {@link SLICE_MS}. */
function readHere(url: string, options: ReadObjOptions): Promise<ObjMesh> {
  const { signal } = options;
  const load: LoadObjOptions = { onProgress: options.onProgress, signal, timeoutMs: options.timeoutMs, fetch: options.fetch };
  return loadObjWith(url, load, async (text, name) => meshFromData(await parseInSlices(text, name, signal)));
}

/**
 * Parses `text` as parseObj does, pausing (a timer task, so the page can draw) whenever a slice
 * of `sliceMs` has been used; checks `signal` at each pause.
 */
export async function parseInSlices(text: string, name: string, signal?: AbortSignal, sliceMs = SLICE_MS): Promise<MeshData> {
  const steps = buildObjSteps(new ObjScanner(text, name));
  let until = performance.now() + sliceMs;
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
    if (performance.now() >= until) {
      await new Promise((resolve) => setTimeout(resolve, 0));
      signal?.throwIfAborted();
      until = performance.now() + sliceMs;
    }
  }
}
