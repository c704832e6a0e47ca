import { LoadError } from '../errors.ts';
import type { LoadProgress } from './load.ts';
import { readObj } from './read-model.ts';
import type { ObjMesh } from './obj.ts';
import { findParts, missingPartsNotice } from './parts.ts';
import { hullFromBounds, type HullShape } from '../sim/hull.ts';

/** A boat the water can carry: its mesh and the footprint the sim feels. */
export interface BoatModel {
  mesh: ObjMesh;
  hull: HullShape;
  /** A sentence naming the parts the model lacks (drawn as one rigid hull), or null. */
  lacking: string | null;
}

/**
 * Where the model is. A model given is relative to the page, as any URL on it is. The default
 * one ships beside the library (dist/models/ next to dist/wakefield.js), so there it is found
 * relative to the library's own file wherever a site serves it; the page keeps it beside
 * index.html.
 */
export function modelUrl(model: string, given: boolean, doc: Document): string {
  const base = __WAKEFIELD_LIBRARY__ && !given ? import.meta.url : doc.baseURI;
  return new URL(model, base).href;
}

/**
 * Fetches and reads the boat's OBJ and derives its hull footprint, checked, from its hull part
 * (model/parts.ts: the outer hull, else the inner, else the largest group), so a motor reaching
 * deeper than the keel does not deepen the wake. The fetch and the parse run in a worker where
 * one starts (read-model.ts), so the page keeps drawing. `onProgress` hears how the download
 * and the parse go; aborting `signal` cancels the read (the promise rejects with its reason).
 * @throws {LoadError} when the model cannot be fetched, or parses but cannot float (naming the
 *   URL, what is wrong and what a model should look like); {ObjParseError} for malformed text.
 */
export async function loadBoatModel(url: string, onProgress?: (p: LoadProgress) => void, signal?: AbortSignal): Promise<BoatModel> {
  const mesh = await readObj(url, { onProgress, signal });
  const parts = findParts(mesh);
  try {
    return { mesh, hull: hullFromBounds(parts.hullBounds), lacking: missingPartsNotice(mesh.name, parts) };
  } catch (e) {
    throw new LoadError(
      url,
      `The model at ${url} cannot float: ${(e as Error).message}. A boat model has its bow toward −z, ` +
        'its waterline at y = 0 and is 1–30 m long, with its keel at most a fifth of its length below the waterline.',
    );
  }
}
