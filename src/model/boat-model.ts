import { LoadError } from '../errors.ts';
import type { LoadProgress } from './load.ts';
import { readObj } from './read-model.ts';
import type { ObjBounds, ObjMesh } from './obj.ts';
import { moveSheerPlane, shiftInPlan } from './sheer-plane.ts';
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
 * deeper than the keel does not deepen the wake; the mesh is centred on that hull in plan
 * ({@link centredOnHull}). The fetch and the parse run in a worker where one starts
 * (read-model.ts), so the page keeps drawing. `onProgress` hears how the download and the
 * parse go; aborting `signal` cancels the read (the promise rejects with its reason).
 * @throws {LoadError} when the model cannot be fetched, or parses but cannot float (naming the
 *   URL, what is wrong and what a model should look like); {ObjParseError} for malformed text.
 */
export async function loadBoatModel(url: string, onProgress?: (p: LoadProgress) => void, signal?: AbortSignal): Promise<BoatModel> {
  const read = await readObj(url, { onProgress, signal });
  const asRead = findParts(read);
  const mesh = centredOnHull(read, asRead.hullBounds);
  const parts = mesh === read ? asRead : findParts(mesh);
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

/**
 * The mesh moved in plan so its hull's box is centred on the origin, where the water feels the
 * hull and the boat floats: a model whose origin is at its transom, its bow or anywhere else
 * is drawn where its wake is. Only x and z move: y = 0 is the waterline. `mesh` itself is
 * returned when it is centred already (to a tenth of a millimetre); otherwise its vertices are
 * moved in place (the mesh was read for this boat alone) and its boxes with them.
 */
export function centredOnHull(mesh: ObjMesh, hull: ObjBounds): ObjMesh {
  const dx = -0.5 * (hull.min[0] + hull.max[0]);
  const dz = -0.5 * (hull.min[2] + hull.max[2]);
  if (!Number.isFinite(dx) || !Number.isFinite(dz) || (Math.abs(dx) < 1e-4 && Math.abs(dz) < 1e-4)) return mesh;
  shiftInPlan(mesh.vertices, dx, dz);
  const move = (b: ObjBounds): ObjBounds => ({ min: [b.min[0] + dx, b.min[1], b.min[2] + dz], max: [b.max[0] + dx, b.max[1], b.max[2] + dz] });
  const moved: ObjMesh = {
    ...mesh,
    bounds: move(mesh.bounds),
    groupBounds: (name) => {
      const b = mesh.groupBounds(name);
      return b && move(b);
    },
  };
  moveSheerPlane(mesh, moved, dx, dz);
  return moved;
}
