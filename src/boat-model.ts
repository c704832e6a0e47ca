import { LoadError } from './errors.ts';
import { loadObj } from './model/load.ts';
import type { ObjMesh } from './model/obj.ts';
import { hullFromBounds, type HullShape } from './sim/hull.ts';

/** A boat the water can carry: its mesh and the footprint the sim feels. */
export interface BoatModel {
  mesh: ObjMesh;
  hull: HullShape;
}

/**
 * Fetches and reads the boat's OBJ and derives its hull footprint, checked.
 * @throws {LoadError} when the model cannot be fetched, or parses but cannot float (naming the
 *   URL, what is wrong and what a model should look like); {ObjParseError} for malformed text.
 */
export async function loadBoatModel(url: string): Promise<BoatModel> {
  const mesh = await loadObj(url);
  try {
    return { mesh, hull: hullFromBounds(mesh.groupBounds('outer_hull') ?? mesh.bounds) };
  } catch (e) {
    throw new LoadError(
      url,
      `The model at ${url} cannot float: ${(e as Error).message}. A boat model has its bow toward −z, ` +
        'its waterline at y = 0 and is 1–30 m long, with its keel at most a fifth of its length below the waterline.',
    );
  }
}
