/**
 * A Wavefront OBJ reader producing indexed, interleaved triangles ready for
 * `gl.drawElements(gl.TRIANGLES, …)`: the scanner (`obj-scanner.ts`) reads the statements, the
 * builder (`obj-builder.ts`) keeps what they say, and `mesh-builder.ts` makes the vertices and triangles.
 *
 * Time is linear in the length of the text whatever the text holds, and every problem is an
 * {@link ObjParseError} naming file, line and what was wrong.
 */
import { ObjScanner } from './obj-scanner.ts';
import { buildObj } from './obj-builder.ts';
import { meshFromData } from './mesh-data.ts';

export { ObjParseError } from './obj-scanner.ts';

/** An axis-aligned box: the smallest and largest x, y and z. */
export interface ObjBounds {
  min: [number, number, number];
  max: [number, number, number];
}

/**
 * A run of triangles of one group under one material. `first` and `count` are in indices, for
 * `gl.drawElements(gl.TRIANGLES, count, type, first * mesh.indices.BYTES_PER_ELEMENT)`.
 */
export interface ObjGroup {
  /** The group's name, from the last `g` or `o` before its faces ('default' before any). */
  name: string;
  first: number;
  count: number;
  /**
   * The material (`usemtl`) its faces were given; absent where no `usemtl` named one. A group
   * whose faces use several materials has one range per material, all with the group's name.
   */
  material?: string;
}

/** A parsed OBJ model. */
export interface ObjMesh {
  /** The name given to {@link parseObj} (the file name when loaded with `loadObj`). */
  name: string;
  /**
   * The distinct vertices, interleaved, 8 floats each: position x y z, unit normal x y z,
   * texture u v (stride 32 bytes: position at byte 0, normal at 12, uv at 24). Face corners of
   * the same group and material with the same position, uv and normal indices share one; corners
   * of other groups share it too where their normal is the same.
   */
  vertices: Float32Array;
  /** `vertices.length / 8`. */
  vertexCount: number;
  /**
   * Three per triangle, into {@link vertices}; 16-bit when there are at most 65 536 vertices.
   * A polygon of n corners gives n − 2 triangles wound as it is: its fan where that tiles it,
   * as for every convex one (`f 1 2 3 4` gives (1 2 3) (1 3 4)), else its ears, so no triangle
   * reaches outside it (docs/models.md, "Polygons").
   */
  indices: Uint16Array | Uint32Array;
  /**
   * Non-empty ranges; together they cover [0, indices.length) in order. Ranges come in order of
   * their group name's first appearance, a group's materials in order of first use; one name
   * may have several ranges (one per material), one group and material never two.
   */
  groups: ObjGroup[];
  /** The box around every drawn position (positions no face uses are left out). */
  bounds: ObjBounds;
  /** The box around the positions drawn by all ranges of the named group, or null if none. */
  groupBounds(name: string): ObjBounds | null;
}

/**
 * Parses OBJ text into indexed triangles.
 *
 * Groups: `g` and `o` name the faces after them (the last of them wins; `g a b`, which puts
 * faces in several groups at once, names them after the first, `a`; `o` takes the rest of its
 * line, spaces included); faces before any go to 'default'. A name seen again adds to its
 * earlier group. `usemtl` does not name a group: it sets the material of the faces after it,
 * across later `g` and `o`, until the next `usemtl`.
 *
 * Normals: face corners without a `vn` get the area-weighted average of the normals of the faces
 * of the same group and material sharing that position. Statements other than
 * `v vt vn f g o usemtl` are skipped.
 *
 * @param text The file's contents (any of LF, CRLF or CR line endings; a leading BOM is ignored).
 * @param name The file name, used in error messages and as {@link ObjMesh.name}.
 * @throws {ObjParseError} for any malformed statement, or when the text has no faces; never
 *   anything else.
 */
export function parseObj(text: string, name = 'model.obj'): ObjMesh {
  return meshFromData(buildObj(new ObjScanner(text, name)));
}
