/**
 * A parsed mesh as plain data: typed arrays and two lists of strings, nothing with behaviour.
 * It is what the mesh builder makes, what a worker posts back (its arrays transferred, not
 * copied), and what {@link meshFromData} turns into the {@link ObjMesh} the rest of Wakefield
 * reads, on either side of the post.
 */
import type { ObjBounds, ObjGroup, ObjMesh } from './obj.ts';

export interface MeshData {
  name: string;
  vertices: Float32Array;
  vertexCount: number;
  indices: Uint16Array | Uint32Array;
  /** The group names, by number (in order of first appearance). */
  names: string[];
  /** The materials, by number. */
  materials: string[];
  /** Per output range: name number, material number (-1 for none), first index, index count. */
  groups: Int32Array;
  /** Per name: min x y z, max x y z of its drawn positions; NaN for a name never drawn. */
  nameBoxes: Float32Array;
  /** Min x y z, max x y z of every drawn position. */
  bounds: Float64Array;
}

/** The buffers of `data` a post can hand over instead of copying. */
export function meshTransfers(data: MeshData): ArrayBuffer[] {
  const out: ArrayBuffer[] = [];
  for (const a of [data.vertices, data.indices, data.groups, data.nameBoxes, data.bounds]) {
    const b = a.buffer as ArrayBuffer;
    if (!out.includes(b)) out.push(b);
  }
  return out;
}

/**
 * The mesh `data` describes. Group objects are made here, once; the name → number map behind
 * `groupBounds` only when it is first asked.
 */
export function meshFromData(data: MeshData): ObjMesh {
  const { names, materials, groups: g, nameBoxes, bounds: b } = data;
  const groups: ObjGroup[] = new Array(g.length / 4);
  for (let i = 0, k = 0; k < g.length; i++, k += 4) {
    const name = names[g[k]];
    const material = g[k + 1];
    groups[i] = material < 0 ? { name, first: g[k + 2], count: g[k + 3] } : { name, first: g[k + 2], count: g[k + 3], material: materials[material] };
  }
  let ids: Map<string, number> | null = null;
  return {
    name: data.name,
    vertices: data.vertices,
    vertexCount: data.vertexCount,
    indices: data.indices,
    groups,
    bounds: { min: [b[0], b[1], b[2]], max: [b[3], b[4], b[5]] },
    groupBounds(name: string): ObjBounds | null {
      if (ids === null) {
        ids = new Map();
        for (let i = 0; i < names.length; i++) ids.set(names[i], i);
      }
      const id = ids.get(name);
      if (id === undefined) return null;
      const o = 6 * id;
      const box = nameBoxes;
      if (!(box[o] <= box[o + 3])) return null;
      return { min: [box[o], box[o + 1], box[o + 2]], max: [box[o + 3], box[o + 4], box[o + 5]] };
    },
  };
}
