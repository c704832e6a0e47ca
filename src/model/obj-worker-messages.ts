/**
 * What the page and the OBJ worker (`obj-worker.ts`) say to each other, and how an error
 * crosses: a post copies only data, so an error is sent as its parts and made again, the same
 * class with the same message, on the page's side.
 */
import { LoadError } from '../errors.ts';
import { ObjParseError } from './obj-scanner.ts';
import type { LoadProgress } from './load.ts';
import type { MeshData } from './mesh-data.ts';
import type { SheerPlane } from './sheer-plane.ts';

/** Page → worker: read the model at `url` (absolute). */
export interface ReadRequest {
  url: string;
  timeoutMs?: number;
}

/** An error as data. */
export type ErrorData =
  | { kind: 'obj'; file: string; line: number; reason: string }
  | { kind: 'load'; url: string; message: string }
  | { kind: 'other'; name: string; message: string };

/** Worker → page. */
export type WorkerReply =
  | { type: 'progress'; progress: LoadProgress }
  | { type: 'mesh'; mesh: MeshData; sheer?: { groups: number[]; plane: SheerPlane | null } }
  | { type: 'error'; error: ErrorData };

export function errorToData(e: unknown): ErrorData {
  if (e instanceof ObjParseError) return { kind: 'obj', file: e.file, line: e.line, reason: e.reason };
  if (e instanceof LoadError) return { kind: 'load', url: e.url, message: e.message };
  if (e instanceof Error) return { kind: 'other', name: e.name, message: e.message };
  return { kind: 'other', name: 'Error', message: String(e) };
}

export function errorFromData(d: ErrorData): Error {
  if (d.kind === 'obj') return new ObjParseError(d.file, d.line, d.reason);
  if (d.kind === 'load') return new LoadError(d.url, d.message);
  const Kind = d.name === 'RangeError' ? RangeError : d.name === 'TypeError' ? TypeError : Error;
  const e = new Kind(d.message);
  if (e.name !== d.name) e.name = d.name;
  return e;
}
