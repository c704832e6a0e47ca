import { LoadError } from '../errors.ts';
import { decodeText } from './decode.ts';
import { parseObj, type ObjMesh } from './obj.ts';

/** How far a download has come; `onProgress` gets one at the start, per piece, and at the end. */
export interface LoadProgress {
  /** Bytes received so far. */
  loadedBytes: number;
  /** The whole size where the server said it (Content-Length, uncompressed), else null. */
  totalBytes: number | null;
  /** Milliseconds since loadObj was called. */
  elapsedMs: number;
  /** True once the download is over and the text is being read (the parse). */
  parsing: boolean;
  /** True once, last, when the load succeeded or failed (after the parse). */
  done: boolean;
}

export interface LoadObjOptions {
  /** The fetch to use (tests pass a fake); the global one by default. */
  fetch?: typeof fetch;
  /**
   * How long to wait for the server's answer, and then for each further piece of it (ms): a
   * slow download that keeps coming is not cut off. 30 000 by default; Infinity waits forever.
   */
  timeoutMs?: number;
  /** Told how the download goes; see {@link LoadProgress}. */
  onProgress?: (progress: LoadProgress) => void;
  /** Aborting it stops the download (the promise rejects with the signal's reason). */
  signal?: AbortSignal;
}

/** How long loadObj waits for an answer, or between pieces of it, by default (ms). */
export const LOAD_TIMEOUT_MS = 30_000;

/**
 * Fetches and parses an OBJ model. The file may be UTF-8 (or ASCII) or UTF-16 of either byte
 * order (see `decode.ts`).
 *
 * @param url Where the model is; its last path segment (without query or fragment) names the
 *   file in parse error messages.
 * @param options See {@link LoadObjOptions}; a function is taken as `{ fetch }`.
 * @throws {LoadError} when the request fails, the server answers other than 2xx, nothing
 *   arrives within the timeout, the answer is an HTML page (static servers often answer a
 *   missing file with their index page), or it is UTF-32 text.
 * @throws {ObjParseError} when the text is not a valid OBJ file.
 * @throws {RangeError} for a timeoutMs that is not a positive number.
 * @throws the signal's reason (an `AbortError` by default) when `options.signal` aborts.
 */
export function loadObj(url: string, options: LoadObjOptions | typeof fetch = {}): Promise<ObjMesh> {
  return loadObjWith(url, options, parseObj);
}

/**
 * {@link loadObj} with the parse left to `parse` (given the text and the file name): a worker
 * parses at once, the page's thread in slices. What `parse` returns is returned.
 */
export async function loadObjWith<T>(url: string, options: LoadObjOptions | typeof fetch, parse: (text: string, name: string) => T | Promise<T>): Promise<T> {
  const opts = typeof options === 'function' ? { fetch: options } : options;
  // Called as a plain function: window.fetch called as a method of opts throws "Illegal invocation".
  const fetchImpl = opts.fetch ?? fetch;
  const timeoutMs = opts.timeoutMs ?? LOAD_TIMEOUT_MS;
  if (!(timeoutMs > 0)) throw new RangeError(`loadObj: timeoutMs must be a positive number of milliseconds (got ${String(timeoutMs)}).`);
  const started = performance.now();
  const progress: LoadProgress = { loadedBytes: 0, totalBytes: null, elapsedMs: 0, parsing: false, done: false };
  const report = (done: boolean) => {
    if (!opts.onProgress) return;
    progress.elapsedMs = performance.now() - started;
    progress.done = done;
    opts.onProgress({ ...progress });
  };
  // The timer is armed for the answer and re-armed by every piece; when it fires the request
  // is aborted and the load fails, even with a fetch that ignores the signal.
  const controller = new AbortController();
  const signal = opts.signal;
  signal?.throwIfAborted();
  let cancel!: (e: unknown) => void;
  const cancelled = new Promise<never>((_, reject) => (cancel = reject));
  cancelled.catch(() => undefined);
  const onAbort = () => {
    cancel(signal!.reason);
    controller.abort();
  };
  signal?.addEventListener('abort', onAbort, { once: true });
  let answered = false;
  let timer: ReturnType<typeof setTimeout> | undefined;
  let expire!: (e: LoadError) => void;
  const expired = new Promise<never>((_, reject) => (expire = reject));
  const arm = () => {
    clearTimeout(timer);
    // Past 2^31 - 1 ms setTimeout fires at once; such a wait is no timeout at all.
    if (timeoutMs > 0x7fffffff) return;
    timer = setTimeout(() => {
      const s = seconds(timeoutMs);
      expire(
        new LoadError(
          url,
          answered
            ? `The model at ${url} stopped arriving: nothing came for ${s} (${formatBytes(progress.loadedBytes)} so far).`
            : `The model at ${url} did not arrive within ${s}.`,
        ),
      );
      controller.abort();
    }, timeoutMs);
  };

  const download = async (): Promise<Uint8Array> => {
    let response: Response;
    try {
      response = await fetchImpl(url, { signal: controller.signal });
    } catch (err) {
      throw new LoadError(url, `Could not fetch the model at ${url}: ${describe(err)}`);
    }
    answered = true;
    arm();
    if (!response.ok) {
      const status = `${response.status} ${response.statusText ?? ''}`.trim();
      throw new LoadError(url, `Could not fetch the model at ${url}: the server answered HTTP ${status}.`);
    }
    // Known before a byte is read: a big index page need not be downloaded to be refused.
    if (isHtmlType(response)) throw notObj(url);
    progress.totalBytes = contentLength(response);
    try {
      return await readBody(response, (n) => {
        progress.loadedBytes = n;
        arm();
        report(false);
      });
    } catch (err) {
      throw new LoadError(url, `Could not read the model at ${url}: ${describe(err)}`);
    }
  };

  try {
    let bytes: Uint8Array;
    try {
      arm();
      report(false);
      const pending = download();
      // The loser of the race must not surface as an unhandled rejection.
      pending.catch(() => undefined);
      bytes = await Promise.race([pending, expired, cancelled]);
    } finally {
      clearTimeout(timer);
    }
    // Bytes, not response.text(): that reads UTF-8 whatever the file is.
    const text = decodeText(bytes, url);
    if (looksLikeHtml(text)) throw notObj(url);
    progress.parsing = true;
    report(false);
    return await parse(text, fileName(url));
  } finally {
    signal?.removeEventListener('abort', onAbort);
    report(true);
  }
}

/** Bytes in words: `850 KB`, `12.3 MB`, `50 MB` (decimal units, as download sizes are told). */
export function formatBytes(n: number): string {
  if (n < 100_000) return `${Math.round(n / 1000)} KB`;
  return `${Number((n / 1e6).toFixed(1))} MB`;
}

/**
 * An `onProgress` for {@link loadObj} that tells `show` how the download goes, in words
 * ("Loading the boat model… 12.3 MB of 50 MB", then "Reading the boat model (50 MB)…" while it
 * is parsed), but only once it has taken longer than `afterMs` (a quick load shows nothing),
 * and clears it (`show(null)`) when the load ends.
 */
export function progressNotice(show: (message: string | null) => void, afterMs = 1000): (p: LoadProgress) => void {
  let last: LoadProgress | null = null;
  let shown: string | null = null;
  let timer: ReturnType<typeof setTimeout> | undefined;
  const tell = () => {
    if (!last) return;
    const total = last.totalBytes === null ? '' : ` of ${formatBytes(last.totalBytes)}`;
    const message = last.parsing
      ? `Reading the boat model (${formatBytes(last.loadedBytes)})…`
      : `Loading the boat model… ${formatBytes(last.loadedBytes)}${total}`;
    if (message !== shown) show((shown = message));
  };
  return (p) => {
    last = p;
    if (p.done) {
      clearTimeout(timer);
      if (shown !== null) show(null);
      shown = null;
    } else if (p.elapsedMs > afterMs) {
      tell();
    } else if (timer === undefined) {
      // A download that stalls at once still says so after afterMs.
      timer = setTimeout(tell, afterMs - p.elapsedMs);
    }
  };
}

/** The body, piece by piece where the response streams (so progress can be told), else whole. */
async function readBody(response: Response, received: (bytes: number) => void): Promise<Uint8Array> {
  const body = response.body;
  if (!body || typeof body.getReader !== 'function') {
    const whole = new Uint8Array(await response.arrayBuffer());
    received(whole.length);
    return whole;
  }
  const reader = body.getReader();
  const pieces: Uint8Array[] = [];
  let length = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    pieces.push(value);
    length += value.length;
    received(length);
  }
  if (pieces.length === 1) return pieces[0];
  const out = new Uint8Array(length);
  let o = 0;
  for (const p of pieces) {
    out.set(p, o);
    o += p.length;
  }
  return out;
}

/** Content-Length where it is the size of the bytes read: not where the body was compressed. */
function contentLength(response: Response): number | null {
  const encoding = (response.headers?.get('content-encoding') ?? 'identity').trim().toLowerCase();
  if (encoding !== '' && encoding !== 'identity') return null;
  const n = Number(response.headers?.get('content-length') ?? NaN);
  return Number.isInteger(n) && n >= 0 ? n : null;
}

function seconds(ms: number): string {
  return `${Number((ms / 1000).toPrecision(3))} s`;
}

function notObj(url: string): LoadError {
  return new LoadError(
    url,
    `The model at ${url} is not an OBJ file (got an HTML page); check the path, since servers ` +
      'often answer a missing file with a page.',
  );
}

function isHtmlType(response: Response): boolean {
  const type = response.headers?.get('content-type') ?? '';
  return type.trim().toLowerCase().startsWith('text/html');
}

function describe(err: unknown): string {
  if (err instanceof Error) return err.message || err.name;
  return String(err);
}

/** Whether the first character after blanks (and a BOM) is `<`; OBJ text never starts so. */
function looksLikeHtml(text: string): boolean {
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c <= 32 || c === 0xfeff) continue;
    return c === 60; // '<'
  }
  return false;
}

/** The last path segment of `url`, without query or fragment; the whole url if that is empty. */
function fileName(url: string): string {
  let end = url.length;
  const q = url.indexOf('?');
  if (q >= 0) end = q;
  const h = url.indexOf('#');
  if (h >= 0 && h < end) end = h;
  const path = url.slice(0, end);
  const name = path.slice(path.lastIndexOf('/') + 1);
  return name === '' ? url : name;
}
