/**
 * The OBJ reader's second half: it keeps what the statements say (positions, texture
 * coordinates, normals, faces, which group and material each face is in) and hands them to
 * `mesh-builder.ts`, which builds the indexed mesh. The scanner (`obj-scanner.ts`) supplies the
 * statements and words the errors.
 */
import type { MeshData } from './mesh-data.ts';
import { NameTable } from './name-table.ts';
import { CH_HASH } from './obj-chars.ts';
import { buildMeshSteps, type RangeTable } from './mesh-builder.ts';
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

/** Statements read between chances to pause (see {@link buildObjSteps}). */
export const STATEMENTS_PER_STEP = 16384;

/** Reads the statements `scanner` yields and returns the mesh; throws ObjParseError. */
export function buildObj(scanner: ObjScanner): MeshData {
  const steps = buildObjSteps(scanner);
  for (;;) {
    const r = steps.next();
    if (r.done) return r.value;
  }
}

/**
 * {@link buildObj} in steps: the generator yields every {@link STATEMENTS_PER_STEP} statements
 * while reading, then as the mesh builder does, and returns the mesh; a reader on the page's
 * thread pauses at the yields, so a big file never holds the thread for long.
 */
export function buildObjSteps(scanner: ObjScanner): Generator<void, MeshData, void> {
  return new ObjBuilder(scanner).read();
}

class ObjBuilder {
  private readonly sc: ObjScanner;
  private readonly positions = new Growable(new Float32Array(3 * 256));
  private readonly uvs = new Growable(new Float32Array(2 * 256));
  /** Normalised; a zero-length or non-finite `vn` is stored as 0,0,0 and replaced by the face normal. */
  private readonly normals = new Growable(new Float32Array(3 * 256));
  /** Per face vertex: position, uv and normal index (0-based; -1 when absent). */
  private readonly corners = new Growable(new Int32Array(3 * 1024));
  /** Per face: first corner, corner count, range id. */
  private readonly faces = new Growable(new Int32Array(3 * 256));

  // A range is the faces of one group name under one material: the unit of output. Names and
  // materials are numbered once each, when first seen (a name's number is its order of first
  // appearance, which orders the output), straight from the text; a range is found from the two
  // numbers, never through a string key or a search, so a `g` line costs one probe however many
  // groups the file has.
  private readonly names = new NameTable();
  private readonly materials = new NameTable();
  /** Per name: its first range (-1 before any face), the one its faces go to most often. */
  private readonly firstRangeOf = new Growable(new Int32Array(256));
  /** Per name that has faces under several materials: material number + 1 → range. */
  private readonly moreRanges = new Map<number, Map<number, number>>();
  /** Per range: name number, material number (-1 for none), and 1 when some face vertex lacks a normal (so it needs smoothing). */
  private readonly ranges = new Growable(new Int32Array(3 * 256));
  /**
   * Positions and texture coordinates with a value that is no finite 32-bit float (not a
   * number, NaN, an infinity, too large), by index: the line and what is wrong. Only a face that
   * uses one is refused (a file may hold such a value where nothing is drawn from it).
   */
  private readonly badPositions = new Map<number, { line: number; reason: string }>();
  private readonly badUvs = new Map<number, { line: number; reason: string }>();
  /** The current name's number; -1 for 'default' before it is numbered (at its first face). */
  private nameId = -1;
  private materialId = -1;
  /** The range faces go to now; -1 until a face needs it after a g, o or usemtl. */
  private range = -1;

  constructor(scanner: ObjScanner) {
    this.sc = scanner;
  }

  *read(): Generator<void, MeshData, void> {
    const sc = this.sc;
    let budget = STATEMENTS_PER_STEP;
    while (sc.next()) {
      if (--budget === 0) {
        budget = STATEMENTS_PER_STEP;
        yield;
      }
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
          if (sc.count > 1) this.setName(sc.s, sc.tokStart[1], sc.tokEnd[1]);
          else this.setName('default', 0, 7);
          break;
        case KW_O:
          // An object has one name, so any spaces belong to it.
          if (sc.count === 2) this.setName(sc.s, sc.tokStart[1], sc.tokEnd[1]);
          else if (sc.count > 2) this.setName(sc.rest(1), 0, -1);
          else this.setName('default', 0, 7);
          break;
        case KW_USEMTL:
          // Not a name: exporters write one usemtl per material change inside an object, so
          // naming groups by it merged Blender's motor, tiller and propeller into one 'Metal'.
          // The material is a state that holds across later g and o until the next usemtl.
          if (sc.count === 2) this.materialId = this.materials.idOf(sc.s, sc.tokStart[1], sc.tokEnd[1]);
          else if (sc.count > 2) {
            const m = sc.rest(1);
            this.materialId = this.materials.idOf(m, 0, m.length);
          } else this.materialId = -1;
          this.range = -1;
          break;
      }
    }
    if (this.faces.length === 0) {
      throw new ObjParseError(sc.file, sc.lastLine, 'the file has no faces (f statements), so there is nothing to draw');
    }
    const ranges: RangeTable = { names: this.names, materials: this.materials.names, ranges: this.ranges.data, count: this.ranges.length / 3 };
    return yield* buildMeshSteps(sc.file, this.positions, this.uvs, this.normals, this.corners, this.faces, ranges, this.sortedRanges());
  }

  /** Faces now go to the group named s[a, b) (the whole of s when b is -1). */
  private setName(s: string, a: number, b: number): void {
    const before = this.names.names.length;
    this.nameId = this.names.idOf(s, a, b < 0 ? s.length : b);
    if (this.nameId === before) {
      this.firstRangeOf.reserve(1);
      this.firstRangeOf.data[this.firstRangeOf.length++] = -1;
    }
    this.range = -1;
  }

  private currentRange(): number {
    if (this.range >= 0) return this.range;
    if (this.nameId < 0) this.setName('default', 0, 7);
    const name = this.nameId;
    const material = this.materialId;
    const first = this.firstRangeOf.data[name];
    let id: number;
    if (first < 0) {
      id = this.firstRangeOf.data[name] = this.newRange(name, material);
    } else if (this.ranges.data[3 * first + 1] === material) {
      id = first;
    } else {
      let more = this.moreRanges.get(name);
      if (more === undefined) this.moreRanges.set(name, (more = new Map()));
      const found = more.get(material + 1);
      if (found === undefined) more.set(material + 1, (id = this.newRange(name, material)));
      else id = found;
    }
    this.range = id;
    return id;
  }

  private newRange(name: number, material: number): number {
    const r = this.ranges;
    r.reserve(3);
    r.data[r.length] = name;
    r.data[r.length + 1] = material;
    r.data[r.length + 2] = 0;
    r.length += 3;
    return r.length / 3 - 1;
  }

  /**
   * Range ids in output order: by group name's first appearance, then by first face. A counting
   * sort on the name's number, which is that order: linear, where a comparison sort is not.
   */
  private sortedRanges(): Int32Array {
    const r = this.ranges.data;
    const count = this.ranges.length / 3;
    const nameCount = this.names.names.length;
    const start = new Int32Array(nameCount + 1);
    for (let k = 0; k < count; k++) start[r[3 * k] + 1]++;
    for (let k = 0; k < nameCount; k++) start[k + 1] += start[k];
    const order = new Int32Array(count);
    for (let k = 0; k < count; k++) order[start[r[3 * k]]++] = k;
    return order;
  }

  /** Reads a v, vt or vn statement: `min` to `keep` numbers are stored, the rest ignored. */
  private coords(kw: string, min: number, keep: number, out: Growable<Float32Array>): void {
    const sc = this.sc;
    const given = sc.count - 1;
    const index = out.length / keep;
    let bad = '';
    if (given < min) {
      const axes = AXES[kw].slice(0, min).join(' ');
      // A '#' right after a number ("1.#QNAN", "-1.#IND", "1.#INF": how some Windows programs
      // wrote a value that is no number) starts a comment there and cuts the statement short.
      const cut = given > 0 && sc.s.charCodeAt(sc.tokEnd[given]) === CH_HASH;
      const why = `${WHAT[kw]} needs ${plural(min, 'coordinate', 'coordinates')} (${axes}), but this one has ${given}`;
      if (!cut) sc.fail(why);
      // Such a value is no number: like one, it matters only where a face uses it.
      bad = `${why}; the "#" right after "${sc.word(given)}" starts a comment (a number written like 1.#QNAN or 1.#INF is not one)`;
    }
    out.reserve(keep);
    const d = out.data;
    const o = out.length;
    if (bad !== '') d.fill(Number.NaN, o, o + keep);
    else {
      for (let j = 0; j < keep; j++) {
        d[o + j] = j < given ? sc.value(j + 1, `the ${AXES[kw][j]} coordinate of ${WHAT[kw]}`) : 0;
        if (bad === '' && j < given) bad = sc.badValue;
      }
    }
    // Enough numbers, but the last one cut short by a spelled-out NaN ("0 1 1.#QNAN"): it is no
    // number either, though its "1." reads as one.
    if (bad === '' && given > 0 && given <= keep && windowsNaN(sc.s, sc.tokEnd[given])) {
      bad = `the ${AXES[kw][given - 1]} coordinate of ${WHAT[kw]} is "${sc.word(given)}" followed by "#", which starts a comment (a number written like 1.#QNAN or 1.#INF is not one)`;
      d[o + given - 1] = Number.NaN;
    }
    if (bad !== '' && kw !== 'vn') (kw === 'v' ? this.badPositions : this.badUvs).set(index, { line: sc.line, reason: bad });
    out.length += keep;
    // A normal that is not finite, like one of no length, gives no direction: the corners that
    // use it take their face's (mesh-builder.ts), as old exporters' NaN normals of degenerate
    // faces want.
    if (kw === 'vn') {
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

  /** Fails if this face corner uses a position or texture coordinate that holds no finite value. */
  private refuseBad(v: number, vt: number): void {
    const bad = this.badPositions.get(v) ?? (vt >= 0 ? this.badUvs.get(vt) : undefined);
    if (bad !== undefined) this.sc.failAt(bad.line, `${bad.reason}, and the face on line ${this.sc.line} uses it`);
  }

  private face(): void {
    const sc = this.sc;
    const n = sc.count - 1;
    if (n < 3) sc.fail(`a face needs at least 3 vertices, but this one has ${n}`);
    const range = this.currentRange();
    const first = this.corners.length / 3;
    this.corners.reserve(3 * n);
    const s = sc.tokStart;
    const firstFace = this.faces.length === 0;
    for (let j = 1; j <= n; j++) {
      sc.corner(j);
      const v = sc.resolveIndex(INDEX_POSITION, sc.rawV, this.positions.length / 3, s[j], sc.vEnd, firstFace);
      const vt = sc.tEnd < 0 ? -1 : sc.resolveIndex(INDEX_UV, sc.rawT, this.uvs.length / 2, sc.tStart, sc.tEnd, firstFace);
      const vn = sc.nStart < 0 ? -1 : sc.resolveIndex(INDEX_NORMAL, sc.rawN, this.normals.length / 3, sc.nStart, sc.tokEnd[j], firstFace);
      if (this.badPositions.size > 0 || this.badUvs.size > 0) this.refuseBad(v, vt);
      if (vn < 0) this.ranges.data[3 * range + 2] = 1;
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

/**
 * Whether s[at] begins how some Windows programs wrote a value that is no number after its
 * "1." or "-1.": #QNAN, #SNAN, #IND or #INF.
 */
function windowsNaN(s: string, at: number): boolean {
  if (s.charCodeAt(at) !== CH_HASH) return false;
  const w = s.slice(at + 1, at + 5).toUpperCase();
  return w === 'QNAN' || w === 'SNAN' || w.startsWith('IND') || w.startsWith('INF');
}
