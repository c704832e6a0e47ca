/**
 * The OBJ reader's second half: it keeps what the statements say (positions, texture
 * coordinates, normals, faces, which group and material each face is in) and builds the indexed
 * mesh from it. The scanner (`obj-scanner.ts`) supplies the statements and words the errors.
 */
import type { ObjMesh } from './obj.ts';
import { writeMesh, type RangeInfo } from './obj-writer.ts';
import {
  INDEX_NORMAL,
  INDEX_POSITION,
  INDEX_UV,
  KW_F,
  KW_G,
  KW_O,
  KW_USEMTL,
  KW_V,
  KW_VN,
  KW_VT,
  ObjParseError,
  plural,
  type ObjScanner,
} from './obj-scanner.ts';

/** A growable typed array; typed storage keeps 100k-line files cheap. */
export class Growable<T extends Float32Array | Int32Array> {
  data: T;
  length = 0;
  constructor(data: T) {
    this.data = data;
  }
  reserve(extra: number): void {
    const need = this.length + extra;
    if (need <= this.data.length) return;
    let cap = this.data.length * 2;
    while (cap < need) cap *= 2;
    const next = new (this.data.constructor as new (n: number) => T)(cap);
    next.set(this.data);
    this.data = next;
  }
}

const AXES: Record<string, string[]> = { v: ['x', 'y', 'z'], vt: ['u', 'v'], vn: ['x', 'y', 'z'] };
const WHAT: Record<string, string> = { v: 'a vertex (v)', vt: 'a texture coordinate (vt)', vn: 'a normal (vn)' };

/** Reads the statements `scanner` yields and returns the mesh; throws ObjParseError. */
export function buildObj(scanner: ObjScanner): ObjMesh {
  return new ObjBuilder(scanner).read();
}

class ObjBuilder {
  private readonly sc: ObjScanner;
  private readonly positions = new Growable(new Float32Array(3 * 256));
  private readonly uvs = new Growable(new Float32Array(2 * 256));
  /** Normalised; a zero-length `vn` is stored as 0,0,0 and replaced by the face normal. */
  private readonly normals = new Growable(new Float32Array(3 * 256));
  /** Per face vertex: position, uv and normal index (0-based; -1 when absent). */
  private readonly corners = new Growable(new Int32Array(3 * 1024));
  /** Per face: first corner, corner count, range id. */
  private readonly faces = new Growable(new Int32Array(3 * 256));

  // A range is the faces of one group name under one material: the unit of output.
  private readonly rangeIds = new Map<string, number>();
  private readonly rangeName: string[] = [];
  private readonly rangeMaterial: (string | null)[] = [];
  /** Per range: whether some face vertex lacks a normal, so the range needs smoothing. */
  private readonly rangeSmooth: boolean[] = [];
  /** Group names in order of first appearance: output ranges go in this order. */
  private readonly nameOrder = new Map<string, number>();
  private name = 'default';
  private material: string | null = null;
  /** The range faces go to now; -1 until a face needs it after a g, o or usemtl. */
  private range = -1;

  constructor(scanner: ObjScanner) {
    this.sc = scanner;
  }

  read(): ObjMesh {
    const sc = this.sc;
    while (sc.next()) {
      switch (sc.keyword()) {
        case KW_V:
          this.coords('v', 3, 3, this.positions);
          break;
        case KW_VT:
          this.coords('vt', 1, 2, this.uvs);
          break;
        case KW_VN:
          this.coords('vn', 3, 3, this.normals);
          break;
        case KW_F:
          this.face();
          break;
        case KW_G:
          // `g a b` puts the faces in several groups at once (in Maya-style files the object
          // and the groups enclosing it); the first name, the innermost, names them here.
          this.setName(sc.count > 1 ? sc.word(1) : 'default');
          break;
        case KW_O:
          // An object has one name, so any spaces belong to it.
          this.setName(sc.count > 1 ? sc.rest(1) : 'default');
          break;
        case KW_USEMTL:
          // Not a name: exporters write one usemtl per material change inside an object, so
          // naming groups by it merged Blender's motor, tiller and propeller into one 'Metal'.
          // The material is a state that holds across later g and o until the next usemtl.
          this.material = sc.count > 1 ? sc.rest(1) : null;
          this.range = -1;
          break;
      }
    }
    if (this.faces.length === 0) {
      throw new ObjParseError(sc.file, sc.lastLine, 'the file has no faces (f statements), so there is nothing to draw');
    }
    const ranges: RangeInfo[] = this.rangeName.map((name, i) => ({ name, material: this.rangeMaterial[i], smooth: this.rangeSmooth[i] }));
    return writeMesh(sc.file, this.positions, this.uvs, this.normals, this.corners, this.faces, ranges, this.sortedRanges());
  }

  private setName(name: string): void {
    this.name = name;
    if (!this.nameOrder.has(name)) this.nameOrder.set(name, this.nameOrder.size);
    this.range = -1;
  }

  private currentRange(): number {
    if (this.range >= 0) return this.range;
    if (!this.nameOrder.has(this.name)) this.nameOrder.set(this.name, this.nameOrder.size);
    // '\n' never occurs in a name or material (both are tokens of one statement).
    const key = this.material === null ? this.name : `${this.name}\n${this.material}`;
    let id = this.rangeIds.get(key);
    if (id === undefined) {
      id = this.rangeName.length;
      this.rangeIds.set(key, id);
      this.rangeName.push(this.name);
      this.rangeMaterial.push(this.material);
      this.rangeSmooth.push(false);
    }
    this.range = id;
    return id;
  }

  /** Range ids in output order: by group name's first appearance, then by first face. */
  private sortedRanges(): number[] {
    const ids = this.rangeName.map((_, i) => i);
    const ord = this.rangeName.map((n) => this.nameOrder.get(n)!);
    return ids.sort((a, b) => ord[a] - ord[b] || a - b);
  }

  /** Reads a v, vt or vn statement: `min` to `keep` numbers are stored, the rest ignored. */
  private coords(kw: string, min: number, keep: number, out: Growable<Float32Array>): void {
    const sc = this.sc;
    const given = sc.count - 1;
    if (given < min) {
      const axes = AXES[kw].slice(0, min).join(' ');
      sc.fail(`${WHAT[kw]} needs ${plural(min, 'coordinate', 'coordinates')} (${axes}), but this one has ${given}`);
    }
    out.reserve(keep);
    const d = out.data;
    for (let j = 0; j < keep; j++) {
      d[out.length + j] = j < given ? sc.number(j + 1, `the ${AXES[kw][j]} coordinate of ${WHAT[kw]}`) : 0;
    }
    out.length += keep;
    if (kw === 'vn') {
      const o = out.length - 3;
      const l = Math.sqrt(d[o] * d[o] + d[o + 1] * d[o + 1] + d[o + 2] * d[o + 2]);
      if (l > 0 && Number.isFinite(l)) {
        d[o] /= l;
        d[o + 1] /= l;
        d[o + 2] /= l;
      } else {
        d[o] = d[o + 1] = d[o + 2] = 0;
      }
    }
  }

  private face(): void {
    const sc = this.sc;
    const n = sc.count - 1;
    if (n < 3) sc.fail(`a face needs at least 3 vertices, but this one has ${n}`);
    const range = this.currentRange();
    const first = this.corners.length / 3;
    this.corners.reserve(3 * n);
    const s = sc.tokStart;
    for (let j = 1; j <= n; j++) {
      sc.corner(j);
      const v = sc.resolveIndex(INDEX_POSITION, sc.rawV, this.positions.length / 3, s[j], sc.vEnd);
      const vt = sc.tEnd < 0 ? -1 : sc.resolveIndex(INDEX_UV, sc.rawT, this.uvs.length / 2, sc.tStart, sc.tEnd);
      const vn = sc.nStart < 0 ? -1 : sc.resolveIndex(INDEX_NORMAL, sc.rawN, this.normals.length / 3, sc.nStart, sc.tokEnd[j]);
      if (vn < 0) this.rangeSmooth[range] = true;
      const c = this.corners.data;
      const o = this.corners.length;
      c[o] = v;
      c[o + 1] = vt;
      c[o + 2] = vn;
      this.corners.length += 3;
    }
    this.faces.reserve(3);
    const f = this.faces.data;
    f[this.faces.length] = first;
    f[this.faces.length + 1] = n;
    f[this.faces.length + 2] = range;
    this.faces.length += 3;
  }
}

