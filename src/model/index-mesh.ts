/**
 * Shares the vertices that triangles have in common: `vertices` (8 floats each, three per
 * triangle, as ObjMesh has them) becomes the distinct vertices and an index per original
 * vertex, in order, so a range [first, first + count) of the original vertices is the same
 * range of the indices. Drawn indexed, each shared vertex is shaded once instead of once per
 * triangle (up to six times on a smooth surface); in software rendering vertex work is most
 * of what a small, detailed object costs.
 */
export interface IndexedVertices {
  /** Distinct vertices, 8 floats each, in order of first use. */
  vertices: Float32Array;
  /** One per original vertex; 16-bit when the distinct vertices fit. */
  indices: Uint16Array | Uint32Array;
}

export function indexVertices(vertices: Float32Array): IndexedVertices {
  const n = vertices.length / 8;
  const bits = new Uint32Array(vertices.buffer, vertices.byteOffset, vertices.length);
  const seen = new Map<string, number>();
  const map = new Uint32Array(n);
  const out = new Float32Array(vertices.length);
  let distinct = 0;
  for (let v = 0; v < n; v++) {
    const o = v * 8;
    // Exact bit patterns: only vertices the parser made identical are merged.
    let key = '';
    for (let k = 0; k < 8; k++) key += bits[o + k].toString(36) + ',';
    let index = seen.get(key);
    if (index === undefined) {
      index = distinct++;
      seen.set(key, index);
      out.set(vertices.subarray(o, o + 8), index * 8);
    }
    map[v] = index;
  }
  return {
    vertices: out.slice(0, distinct * 8),
    indices: distinct <= 0x10000 ? Uint16Array.from(map) : map,
  };
}
