import { test, expect } from '@playwright/test';
import { LoadError } from '../../src/errors.ts';
import { ObjParseError, parseObj } from '../../src/model/obj.ts';
import { readObj, parseInSlices } from '../../src/model/read-model.ts';
import { errorFromData, errorToData } from '../../src/model/obj-worker-messages.ts';
import { meshFromData } from '../../src/model/mesh-data.ts';
import { gridObj } from '../obj-scale.ts';

// Reading a model away from the page's thread: the worker's errors cross as data and arrive as
// the same classes with the same messages; where no worker starts the page's thread reads in
// slices that pause; an aborted signal cancels either.

const OBJ = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n';
const fetchOf = (text: string, seen: string[] = []): typeof fetch => (async (url: string | URL | Request) => {
  seen.push(String(url));
  return new Response(text);
}) as typeof fetch;

test.describe('reading off the page\u2019s thread', () => {
  test('errors cross a post as the same classes with the same messages', () => {
    const parse = (() => {
      try {
        parseObj('v 0 0 0\nf 1 2 3\n', 'hull.obj');
      } catch (e) {
        return e;
      }
    })() as ObjParseError;
    const again = errorFromData(structuredClone(errorToData(parse)));
    expect(again).toBeInstanceOf(ObjParseError);
    expect(again.message).toBe(parse.message);
    expect([(again as ObjParseError).file, (again as ObjParseError).line, (again as ObjParseError).reason]).toEqual([parse.file, parse.line, parse.reason]);
    const load = new LoadError('http://x/boat.obj', 'Could not fetch the model at http://x/boat.obj: gone.');
    const loadAgain = errorFromData(structuredClone(errorToData(load)));
    expect(loadAgain).toBeInstanceOf(LoadError);
    expect([loadAgain.message, (loadAgain as LoadError).url, loadAgain.name]).toEqual([load.message, load.url, 'LoadError']);
    const range = errorFromData(errorToData(new RangeError('loadObj: timeoutMs must be …')));
    expect(range).toBeInstanceOf(RangeError);
  });

  test('a mesh made again from its posted data is the mesh parseObj gives', () => {
    const text = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\ng a\nusemtl m\nf 1 2 3\ng b\nf 1 2 4\ng a\nusemtl n\nf 2 3 4\n';
    const direct = parseObj(text, 'x.obj');
    const steps = parseInSlices(text, 'x.obj');
    return steps.then((data) => {
      const mesh = meshFromData(structuredClone(data));
      expect(mesh.groups).toEqual(direct.groups);
      expect(Array.from(mesh.vertices)).toEqual(Array.from(direct.vertices));
      expect(Array.from(mesh.indices)).toEqual(Array.from(direct.indices));
      expect(mesh.bounds).toEqual(direct.bounds);
      for (const name of ['a', 'b', 'c']) expect(mesh.groupBounds(name)).toEqual(direct.groupBounds(name));
    });
  });

  test('without a worker the page\u2019s thread reads a big model in slices, letting timers run between them', async () => {
    const text = gridObj(6e6);
    let ticks = 0;
    const timer = setInterval(() => ticks++, 1);
    const started = performance.now();
    const mesh = await readObj('http://host/grid.obj', { startWorker: null, fetch: fetchOf(text) });
    const took = performance.now() - started;
    clearInterval(timer);
    expect(mesh.name).toBe('grid.obj');
    expect(mesh.indices.length).toBe(parseObj(text).indices.length);
    console.log(`6 MB on the page's thread: ${took.toFixed(0)} ms, ${ticks} timer ticks between slices`);
    expect(ticks).toBeGreaterThan(5);
  });

  test('a worker that fails to start, or dies, leaves the read to the page\u2019s thread; one that cannot be made too', async () => {
    class Failing extends EventTarget {
      onmessage: ((e: MessageEvent) => void) | null = null;
      onerror: ((e: Event) => void) | null = null;
      onmessageerror: ((e: Event) => void) | null = null;
      terminated = false;
      postMessage(): void {
        setTimeout(() => this.onerror?.(new Event('error', { cancelable: true })), 5);
      }
      terminate(): void {
        this.terminated = true;
      }
    }
    let made: Failing | null = null;
    const seen: string[] = [];
    const mesh = await readObj('http://host/a/boat.obj', { startWorker: () => (made = new Failing()) as unknown as Worker, fetch: fetchOf(OBJ, seen) });
    expect(mesh.indices.length).toBe(3);
    expect(made!.terminated).toBe(true);
    expect(seen).toEqual(['http://host/a/boat.obj']);
    const refused = await readObj('http://host/b.obj', {
      startWorker: () => {
        throw new DOMException('refused by the policy', 'SecurityError');
      },
      fetch: fetchOf(OBJ),
    });
    expect(refused.name).toBe('b.obj');
    // A parse error from the page's thread is the same ObjParseError.
    const err = await readObj('http://host/bad.obj', { startWorker: null, fetch: fetchOf('v 0 0 0\nf 1 2 3\n') }).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(ObjParseError);
    expect((err as Error).message).toBe('bad.obj:2: face index 2 is out of range (the file has 1 vertex so far)');
  });

  test('an aborted signal cancels the read: the worker is stopped, and the page\u2019s-thread read stops at its next pause', async () => {
    class Silent {
      onmessage: unknown = null;
      onerror: unknown = null;
      onmessageerror: unknown = null;
      terminated = false;
      postMessage(): void {}
      terminate(): void {
        this.terminated = true;
      }
    }
    const worker = new Silent();
    const controller = new AbortController();
    const pending = readObj('http://host/boat.obj', { startWorker: () => worker as unknown as Worker, signal: controller.signal });
    controller.abort();
    const err = await pending.catch((e: unknown) => e);
    expect((err as Error).name).toBe('AbortError');
    expect(worker.terminated).toBe(true);

    const here = new AbortController();
    const progress: boolean[] = [];
    const reading = readObj('http://host/grid.obj', {
      startWorker: null,
      fetch: fetchOf(gridObj(6e6)),
      signal: here.signal,
      onProgress: (p) => {
        progress.push(p.done);
        if (p.parsing && !p.done) setTimeout(() => here.abort(), 0);
      },
    });
    const stopped = await reading.catch((e: unknown) => e);
    expect((stopped as Error).name).toBe('AbortError');
    expect(progress[progress.length - 1]).toBe(true);
  });
});
