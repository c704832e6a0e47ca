/**
 * A Wavefront OBJ reader producing non-indexed, interleaved triangles ready for
 * `gl.drawArrays(gl.TRIANGLES, …)`.
 *
 * The reader scans the text once, by hand (no regular expressions, no per-line `split`), so its
 * time is linear in the length of the text whatever the text holds, and it reports every
 * problem as an {@link ObjParseError} naming file, line and what was wrong.
 */
import { WakefieldError } from '../errors.ts';

/** An axis-aligned box: the smallest and largest x, y and z. */
export interface ObjBounds {
  min: [number, number, number];
  max: [number, number, number];
}

/**
 * A run of triangles sharing a group (`g`), object (`o`) or material (`usemtl`) name.
 * `first` and `count` are in vertices, for `gl.drawArrays(gl.TRIANGLES, first, count)`.
 */
export interface ObjGroup {
  name: string;
  first: number;
  count: number;
}

/** A parsed OBJ model. */
export interface ObjMesh {
  /** The name given to {@link parseObj} (the file name when loaded with `loadObj`). */
  name: string;
  /**
   * Interleaved vertices, 8 floats each: position x y z, unit normal x y z, texture u v
   * (stride 32 bytes: position at byte 0, normal at 12, uv at 24). Three vertices per triangle.
   */
  vertices: Float32Array;
  /** `vertices.length / 8`; always a multiple of 3. */
  vertexCount: number;
  /** Non-empty groups in order of first appearance; together they cover [0, vertexCount). */
  groups: ObjGroup[];
  /** The box around every drawn position (positions no face uses are left out). */
  bounds: ObjBounds;
  /** The box around the positions drawn by the named group, or null if there is no such group. */
  groupBounds(name: string): ObjBounds | null;
}

/**
 * The OBJ text is malformed. `message` reads `file:line: reason`, e.g.
 * `boat.obj:12: face index 9 is out of range (the file has 8 vertices so far)`.
 */
export class ObjParseError extends WakefieldError {
  /** The file name the text was parsed under. */
  readonly file: string;
  /** The 1-based physical line where the offending statement starts. */
  readonly line: number;
  /** What was wrong, in words, without the `file:line:` prefix. */
  readonly reason: string;
  constructor(file: string, line: number, reason: string) {
    super('obj', `${file}:${line}: ${reason}`);
    this.file = file;
    this.line = line;
    this.reason = reason;
  }
}

/**
 * Parses OBJ text into triangles. Polygons are fan-triangulated; faces before any `g`, `o` or
 * `usemtl` go to the group 'default'; a name seen again later adds to its earlier group. Face
 * vertices without a `vn` normal get the area-weighted average of the normals of the faces in
 * the same group sharing that position. Statements other than `v vt vn f g o usemtl` are skipped.
 *
 * @param text The file's contents (any of LF, CRLF or CR line endings; a leading BOM is ignored).
 * @param name The file name, used in error messages and as {@link ObjMesh.name}.
 * @throws {ObjParseError} for any malformed statement, or when the text has no faces; never
 *   anything else.
 */
export function parseObj(text: string, name = 'model.obj'): ObjMesh {
  return new ObjReader(text, name).read();
}

// 10^0 … 10^22 are exact doubles, so m·10^k and m/10^k are correctly rounded for m < 2^53.
const POW10 = [
  1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
  1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

const CH_SPACE = 32;
const CH_PLUS = 43;
const CH_MINUS = 45;
const CH_DOT = 46;
const CH_SLASH = 47;
const CH_0 = 48;
const CH_9 = 57;
const CH_E = 69;
const CH_e = 101;
const CH_BACKSLASH = 92;
const CH_LF = 10;
const CH_CR = 13;
const CH_BOM = 0xfeff;

function isBlank(c: number): boolean {
  // Control characters count as blanks, like tabs. A BOM in mid-file (from concatenated files)
  // is a blank too, rather than glued to the keyword after it.
  return c <= CH_SPACE || c === CH_BOM;
}

/** A growable typed array; typed storage keeps 100k-line files cheap. */
class Growable<T extends Float32Array | Int32Array> {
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

function nextOf(s: string, ch: string, from: number): number {
  const i = s.indexOf(ch, from);
  return i < 0 ? s.length : i;
}

function plural(n: number, one: string, many: string): string {
  return `${n} ${n === 1 ? one : many}`;
}

function quote(s: string, a: number, b: number): string {
  // Long tokens (a mangled file can have megabyte lines) are cut so the message stays readable.
  return JSON.stringify(b - a > 40 ? s.slice(a, a + 40) + '…' : s.slice(a, b));
}

const AXES: Record<string, string[]> = {
  v: ['x', 'y', 'z'],
  vt: ['u', 'v'],
  vn: ['x', 'y', 'z'],
};
const WHAT: Record<string, string> = {
  v: 'a vertex (v)',
  vt: 'a texture coordinate (vt)',
  vn: 'a normal (vn)',
};

const POSITION = 0;
const UV = 1;
const NORMAL = 2;
/** For each kind of face index: its name, and the element it counts, singular and plural. */
const INDEX_WORDS = [
  ['face index', 'vertex', 'vertices'],
  ['texture coordinate index', 'texture coordinate', 'texture coordinates'],
  ['normal index', 'normal', 'normals'],
] as const;

class ObjReader {
  private readonly text: string;
  private readonly file: string;
  /** Line where the statement being read starts. */
  private line = 1;

  private readonly positions = new Growable(new Float32Array(3 * 256));
  private readonly uvs = new Growable(new Float32Array(2 * 256));
  /** Normalised; a zero-length `vn` is stored as 0,0,0 and replaced by the face normal. */
  private readonly normals = new Growable(new Float32Array(3 * 256));
  /** Per face vertex: position, uv and normal index (0-based; -1 when absent). */
  private readonly corners = new Growable(new Int32Array(3 * 1024));
  /** Per face: first corner, corner count, group id. */
  private readonly faces = new Growable(new Int32Array(3 * 256));

  private readonly groupIds = new Map<string, number>();
  private readonly groupNames: string[] = [];
  /** Per group: whether some face vertex lacks a normal, so the group needs smoothing. */
  private readonly groupSmooth: boolean[] = [];
  private group = -1;

  // Token boundaries of the current statement, reused across statements.
  private tokStart: Int32Array = new Int32Array(64);
  private tokEnd: Int32Array = new Int32Array(64);

  /** The value readIndex read last. */
  private intValue = 0;

  constructor(text: string, file: string) {
    this.text = text;
    this.file = file;
  }

  read(): ObjMesh {
    const t = this.text;
    const n = t.length;
    let pos = n > 0 && t.charCodeAt(0) === CH_BOM ? 1 : 0;
    let line = 1;
    let lastLine = 1;
    // Pieces of a statement continued with a trailing backslash, and the line it started on.
    let pending: string[] | null = null;
    let pendingLine = 0;
    // Next LF, CR and '#' at or after pos (n when none); native indexOf keeps the scan fast
    // before the JIT warms up, and each is searched again only once pos has passed it.
    let lf = -1;
    let cr = -1;
    let hashAt = -1;
    while (pos < n) {
      lastLine = line;
      if (lf < pos) lf = nextOf(t, '\n', pos);
      if (cr < pos) cr = nextOf(t, '\r', pos);
      if (hashAt < pos) hashAt = nextOf(t, '#', pos);
      const eol = lf < cr ? lf : cr;
      const hash = hashAt < eol ? hashAt : -1;
      const end = hash >= 0 ? hash : eol;
      // A backslash ending a comment is part of the comment, not a continuation.
      let cont = -1;
      if (hash < 0) {
        let k = end - 1;
        while (k >= pos && isBlank(t.charCodeAt(k))) k--;
        if (k >= pos && t.charCodeAt(k) === CH_BACKSLASH) cont = k;
      }
      if (cont >= 0) {
        if (pending === null) {
          pending = [];
          pendingLine = line;
        }
        pending.push(t.slice(pos, cont));
      } else if (pending !== null) {
        pending.push(t.slice(pos, end));
        const joined = pending.join(' ');
        pending = null;
        this.statement(joined, 0, joined.length, pendingLine);
      } else {
        this.statement(t, pos, end, line);
      }
      if (eol >= n) break;
      pos = eol + (t.charCodeAt(eol) === CH_CR && t.charCodeAt(eol + 1) === CH_LF ? 2 : 1);
      line++;
    }
    if (pending !== null) {
      const joined = pending.join(' ');
      this.statement(joined, 0, joined.length, pendingLine);
    }
    if (this.faces.length === 0) {
      throw new ObjParseError(
        this.file,
        lastLine,
        'the file has no faces (f statements), so there is nothing to draw',
      );
    }
    return this.build();
  }

  private fail(reason: string): never {
    throw new ObjParseError(this.file, this.line, reason);
  }

  /** Splits s[a, b) at blanks into tokStart/tokEnd; returns the token count. */
  private tokenize(s: string, a: number, b: number): number {
    let count = 0;
    let i = a;
    while (i < b) {
      while (i < b && isBlank(s.charCodeAt(i))) i++;
      if (i >= b) break;
      const start = i;
      while (i < b && !isBlank(s.charCodeAt(i))) i++;
      if (count === this.tokStart.length) {
        const grow = (old: Int32Array): Int32Array => {
          const next = new Int32Array(old.length * 2);
          next.set(old);
          return next;
        };
        this.tokStart = grow(this.tokStart);
        this.tokEnd = grow(this.tokEnd);
      }
      this.tokStart[count] = start;
      this.tokEnd[count] = i;
      count++;
    }
    return count;
  }

  private statement(s: string, a: number, b: number, line: number): void {
    this.line = line;
    const count = this.tokenize(s, a, b);
    if (count === 0) return;
    const k = this.tokStart[0];
    const len = this.tokEnd[0] - k;
    const c0 = s.charCodeAt(k);
    if (len === 1) {
      if (c0 === 102 /* f */) this.face(s, count);
      else if (c0 === 118 /* v */) this.coords(s, count, 'v', 3, 3, this.positions);
      else if (c0 === 103 /* g */ || c0 === 111 /* o */) this.openGroup(s, count);
    } else if (len === 2 && c0 === 118) {
      const c1 = s.charCodeAt(k + 1);
      if (c1 === 116 /* t */) this.coords(s, count, 'vt', 1, 2, this.uvs);
      else if (c1 === 110 /* n */) this.coords(s, count, 'vn', 3, 3, this.normals);
    } else if (len === 6 && s.startsWith('usemtl', k)) {
      this.openGroup(s, count);
    }
    // Anything else (mtllib, s, l, p, vp, cstype, …) is not needed to draw the model.
  }

  private openGroup(s: string, count: number): void {
    // `g a b` puts faces in several groups at once; one group per face is enough here.
    const name = count > 1 ? s.slice(this.tokStart[1], this.tokEnd[1]) : 'default';
    this.group = this.groupId(name);
  }

  private groupId(name: string): number {
    let id = this.groupIds.get(name);
    if (id === undefined) {
      id = this.groupNames.length;
      this.groupIds.set(name, id);
      this.groupNames.push(name);
      this.groupSmooth.push(false);
    }
    return id;
  }

  /** Reads a v, vt or vn statement: `min` to `keep` numbers are stored, the rest ignored. */
  private coords(
    s: string,
    count: number,
    kw: string,
    min: number,
    keep: number,
    out: Growable<Float32Array>,
  ): void {
    const given = count - 1;
    if (given < min) {
      const axes = AXES[kw].slice(0, min).join(' ');
      this.fail(
        `${WHAT[kw]} needs ${plural(min, 'coordinate', 'coordinates')} (${axes}), ` +
          `but this one has ${given}`,
      );
    }
    out.reserve(keep);
    const d = out.data;
    for (let j = 0; j < keep; j++) {
      d[out.length + j] = j < given ? this.number(s, j + 1, kw, AXES[kw][j]) : 0;
    }
    out.length += keep;
    if (kw === 'vn') {
      const o = out.length - 3;
      const x = d[o];
      const y = d[o + 1];
      const z = d[o + 2];
      const l = Math.sqrt(x * x + y * y + z * z);
      if (l > 0 && Number.isFinite(l)) {
        d[o] = x / l;
        d[o + 1] = y / l;
        d[o + 2] = z / l;
      } else {
        d[o] = d[o + 1] = d[o + 2] = 0;
      }
    }
  }

  /** Token `tok` as a number that fits a 32-bit float. */
  private number(s: string, tok: number, kw: string, axis: string): number {
    const a = this.tokStart[tok];
    const b = this.tokEnd[tok];
    const x = parseDecimal(s, a, b);
    const where = `the ${axis} coordinate of ${WHAT[kw]}`;
    if (Number.isNaN(x)) {
      const word = s.slice(a, Math.min(b, a + 10)).toLowerCase().replace(/^[+-]/, '');
      if (word === 'nan' || word === 'inf' || word === 'infinity') {
        this.fail(`${where} is ${quote(s, a, b)}, which is not a finite number`);
      }
      this.fail(`${where} is ${quote(s, a, b)}, which is not a number`);
    }
    if (!Number.isFinite(Math.fround(x))) {
      this.fail(`${where} is ${quote(s, a, b)}, which is too large (it overflows to infinity)`);
    }
    return x;
  }

  private face(s: string, count: number): void {
    const n = count - 1;
    if (n < 3) this.fail(`a face needs at least 3 vertices, but this one has ${n}`);
    if (this.group < 0) this.group = this.groupId('default');
    const first = this.corners.length / 3;
    this.corners.reserve(3 * n);
    for (let j = 1; j < count; j++) this.corner(s, this.tokStart[j], this.tokEnd[j]);
    this.faces.reserve(3);
    const f = this.faces.data;
    f[this.faces.length] = first;
    f[this.faces.length + 1] = n;
    f[this.faces.length + 2] = this.group;
    this.faces.length += 3;
  }

  /** Reads one face vertex, `v`, `v/vt`, `v//vn` or `v/vt/vn`, into `corners`. */
  private corner(s: string, a: number, b: number): void {
    // Check the whole token's shape first, so `1/2/3/4` is reported as malformed, not as range.
    let i = this.readIndex(s, a, b);
    if (i < 0) this.malformed(s, a, b);
    const rv = this.intValue;
    const ev = i;
    let rt = 0;
    let st = 0;
    let et = -1; // -1: no vt
    let rn = 0;
    let sn = -1; // -1: no vn
    if (i < b) {
      if (s.charCodeAt(i) !== CH_SLASH) this.malformed(s, a, b);
      i++;
      if (i < b && s.charCodeAt(i) !== CH_SLASH) {
        st = i;
        i = this.readIndex(s, i, b);
        if (i < 0) this.malformed(s, a, b);
        rt = this.intValue;
        et = i;
      }
      if (i < b) {
        if (s.charCodeAt(i) !== CH_SLASH) this.malformed(s, a, b);
        sn = i + 1;
        i = this.readIndex(s, sn, b);
        if (i !== b) this.malformed(s, a, b); // also catches 1/2/3/4 and 1//
        rn = this.intValue;
      } else if (et < 0) {
        this.malformed(s, a, b); // "1/"
      }
    }
    const v = this.resolve(POSITION, rv, s, a, ev);
    const vt = et < 0 ? -1 : this.resolve(UV, rt, s, st, et);
    const vn = sn < 0 ? -1 : this.resolve(NORMAL, rn, s, sn, b);
    if (vn < 0) this.groupSmooth[this.group] = true;
    const c = this.corners.data;
    const o = this.corners.length;
    c[o] = v;
    c[o + 1] = vt;
    c[o + 2] = vn;
    this.corners.length += 3;
  }

  private malformed(s: string, a: number, b: number): never {
    this.fail(
      `the face vertex ${quote(s, a, b)} is malformed (expected v, v/vt, v//vn or v/vt/vn, ` +
        'each a whole number)',
    );
  }

  /**
   * Reads an optionally signed integer at s[a, b) into intValue; returns the index
   * after its digits, or -1 if there are none.
   */
  private readIndex(s: string, a: number, b: number): number {
    let i = a;
    let neg = false;
    if (i < b) {
      const c = s.charCodeAt(i);
      if (c === CH_MINUS || c === CH_PLUS) {
        neg = c === CH_MINUS;
        i++;
      }
    }
    const digits = i;
    let value = 0;
    for (; i < b; i++) {
      const c = s.charCodeAt(i);
      if (c < CH_0 || c > CH_9) break;
      value = value * 10 + (c - CH_0); // huge indices grow towards Infinity, still out of range
    }
    if (i === digits) return -1;
    this.intValue = neg ? -value : value;
    return i;
  }

  /** The 0-based index for the 1-based or negative (relative) index `raw`, written s[a, b). */
  private resolve(kind: number, raw: number, s: string, a: number, b: number): number {
    const have =
      kind === POSITION
        ? this.positions.length / 3
        : kind === UV
          ? this.uvs.length / 2
          : this.normals.length / 3;
    if (raw === 0) {
      this.fail(
        `${INDEX_WORDS[kind][0]} 0 is not valid (indices start at 1; negative ones count back ` +
          'from the last)',
      );
    }
    if ((raw > 0 && raw > have) || (raw < 0 && -raw > have)) {
      const [what, one, many] = INDEX_WORDS[kind];
      const text = b - a > 24 ? s.slice(a, a + 24) + '…' : s.slice(a, b);
      this.fail(`${what} ${text} is out of range (the file has ${plural(have, one, many)} so far)`);
    }
    return raw > 0 ? raw - 1 : have + raw;
  }

  // Output state, shared by the per-face helpers below (small functions get optimised early).
  private out = new Float32Array(0);
  private o = 0;
  /** Per position: the summed area vectors of the current group's faces using it. */
  private acc = new Float64Array(0);
  /** Current group's bounds: min x y z, max x y z. */
  private readonly box = new Float64Array(6);
  // Normal of the face being written: unit length, or (0, 1, 0) when the face is degenerate.
  private fx = 0;
  private fy = 1;
  private fz = 0;

  private build(): ObjMesh {
    const faces = this.faces.data;
    const faceCount = this.faces.length / 3;
    const groupCount = this.groupNames.length;

    // Bucket faces by group, stably, so file order is kept within each group.
    const groupFaceStart = new Int32Array(groupCount + 1);
    let totalTris = 0;
    for (let f = 0; f < faceCount; f++) {
      groupFaceStart[faces[3 * f + 2] + 1]++;
      totalTris += faces[3 * f + 1] - 2;
    }
    for (let g = 0; g < groupCount; g++) groupFaceStart[g + 1] += groupFaceStart[g];
    const order = new Int32Array(faceCount);
    const fill = groupFaceStart.slice(0, groupCount);
    for (let f = 0; f < faceCount; f++) order[fill[faces[3 * f + 2]]++] = f;

    this.out = new Float32Array(totalTris * 3 * 8);
    this.o = 0;
    if (this.groupSmooth.some(Boolean)) this.acc = new Float64Array(this.positions.length);
    const box = this.box;
    const groups: ObjGroup[] = [];
    const boundsByName = new Map<string, ObjBounds>();
    const all: ObjBounds = {
      min: [Infinity, Infinity, Infinity],
      max: [-Infinity, -Infinity, -Infinity],
    };
    for (let g = 0; g < groupCount; g++) {
      const f0 = groupFaceStart[g];
      const f1 = groupFaceStart[g + 1];
      if (f0 === f1) continue;
      const smooth = this.groupSmooth[g];
      if (smooth) for (let k = f0; k < f1; k++) this.accumulate(order[k]);
      box.fill(Infinity, 0, 3);
      box.fill(-Infinity, 3, 6);
      const first = this.o / 8;
      for (let k = f0; k < f1; k++) this.writeFace(order[k]);
      // Clear only what this group touched, so many groups stay linear in total.
      if (smooth) for (let k = f0; k < f1; k++) this.clearSums(order[k]);
      const name = this.groupNames[g];
      groups.push({ name, first, count: this.o / 8 - first });
      const b: ObjBounds = { min: [box[0], box[1], box[2]], max: [box[3], box[4], box[5]] };
      boundsByName.set(name, b);
      for (let j = 0; j < 3; j++) {
        all.min[j] = Math.min(all.min[j], b.min[j]);
        all.max[j] = Math.max(all.max[j], b.max[j]);
      }
    }

    const copy = (b: ObjBounds): ObjBounds => ({
      min: [b.min[0], b.min[1], b.min[2]],
      max: [b.max[0], b.max[1], b.max[2]],
    });
    return {
      name: this.file,
      vertices: this.out,
      vertexCount: this.o / 8,
      groups,
      bounds: all,
      groupBounds(name: string): ObjBounds | null {
        const b = boundsByName.get(name);
        return b === undefined ? null : copy(b);
      },
    };
  }

  /**
   * Sets fx fy fz to face f's area vector: the fan's cross products summed, which is twice the
   * polygon's area, so larger faces weigh more when smoothing.
   */
  private areaVector(f: number): void {
    const pos = this.positions.data;
    const corners = this.corners.data;
    const c0 = this.faces.data[3 * f];
    const n = this.faces.data[3 * f + 1];
    let nx = 0;
    let ny = 0;
    let nz = 0;
    const p0 = 3 * corners[3 * c0];
    const x0 = pos[p0];
    const y0 = pos[p0 + 1];
    const z0 = pos[p0 + 2];
    let pb = 3 * corners[3 * c0 + 3];
    let bx = pos[pb] - x0;
    let by = pos[pb + 1] - y0;
    let bz = pos[pb + 2] - z0;
    for (let i = 2; i < n; i++) {
      const ax = bx;
      const ay = by;
      const az = bz;
      pb = 3 * corners[3 * (c0 + i)];
      bx = pos[pb] - x0;
      by = pos[pb + 1] - y0;
      bz = pos[pb + 2] - z0;
      nx += ay * bz - az * by;
      ny += az * bx - ax * bz;
      nz += ax * by - ay * bx;
    }
    this.fx = nx;
    this.fy = ny;
    this.fz = nz;
  }

  /** Adds face f's area vector to the sums of the positions it uses. */
  private accumulate(f: number): void {
    this.areaVector(f);
    const acc = this.acc;
    const corners = this.corners.data;
    const c0 = this.faces.data[3 * f];
    const n = this.faces.data[3 * f + 1];
    for (let i = 0; i < n; i++) {
      const p = 3 * corners[3 * (c0 + i)];
      acc[p] += this.fx;
      acc[p + 1] += this.fy;
      acc[p + 2] += this.fz;
    }
  }

  /** Zeroes the sums of the positions face f uses. */
  private clearSums(f: number): void {
    const acc = this.acc;
    const corners = this.corners.data;
    const c0 = this.faces.data[3 * f];
    const n = this.faces.data[3 * f + 1];
    for (let i = 0; i < n; i++) {
      const p = 3 * corners[3 * (c0 + i)];
      acc[p] = acc[p + 1] = acc[p + 2] = 0;
    }
  }

  /** Writes face f's fan triangles to `out`. */
  private writeFace(f: number): void {
    this.areaVector(f);
    const l = Math.sqrt(this.fx * this.fx + this.fy * this.fy + this.fz * this.fz);
    if (l > 0 && Number.isFinite(l)) {
      this.fx /= l;
      this.fy /= l;
      this.fz /= l;
    } else {
      this.fx = 0;
      this.fy = 1;
      this.fz = 0;
    }
    const c0 = this.faces.data[3 * f];
    const n = this.faces.data[3 * f + 1];
    for (let i = 1; i + 1 < n; i++) {
      this.writeVertex(c0);
      this.writeVertex(c0 + i);
      this.writeVertex(c0 + i + 1);
    }
  }

  /** Writes corner c as one interleaved vertex. */
  private writeVertex(c: number): void {
    const corners = this.corners.data;
    const pos = this.positions.data;
    const out = this.out;
    const box = this.box;
    const o = this.o;
    const p = 3 * corners[3 * c];
    const t = corners[3 * c + 1];
    const q = corners[3 * c + 2];
    const x = pos[p];
    const y = pos[p + 1];
    const z = pos[p + 2];
    out[o] = x;
    out[o + 1] = y;
    out[o + 2] = z;
    if (x < box[0]) box[0] = x;
    if (y < box[1]) box[1] = y;
    if (z < box[2]) box[2] = z;
    if (x > box[3]) box[3] = x;
    if (y > box[4]) box[4] = y;
    if (z > box[5]) box[5] = z;
    let ux = this.fx;
    let uy = this.fy;
    let uz = this.fz;
    if (q >= 0) {
      const nrm = this.normals.data;
      const e = 3 * q;
      // A zero-length vn was stored as 0,0,0; the face normal stands in for it.
      if (nrm[e] !== 0 || nrm[e + 1] !== 0 || nrm[e + 2] !== 0) {
        ux = nrm[e];
        uy = nrm[e + 1];
        uz = nrm[e + 2];
      }
    } else {
      const acc = this.acc;
      const sx = acc[p];
      const sy = acc[p + 1];
      const sz = acc[p + 2];
      const l = Math.sqrt(sx * sx + sy * sy + sz * sz);
      // Opposite faces can cancel to zero; the face's own normal is the best guess then.
      if (l > 0 && Number.isFinite(l)) {
        ux = sx / l;
        uy = sy / l;
        uz = sz / l;
      }
    }
    out[o + 3] = ux;
    out[o + 4] = uy;
    out[o + 5] = uz;
    if (t >= 0) {
      const uvs = this.uvs.data;
      out[o + 6] = uvs[2 * t];
      out[o + 7] = uvs[2 * t + 1];
    }
    this.o = o + 8;
  }
}

/**
 * The decimal number s[a, b) (`[+-]digits[.digits][(e|E)[+-]digits]`, digits allowed on either
 * side of the point but not missing on both), or NaN if it is not one. Hex, `Infinity`, `1_0`
 * and other forms `Number()` would accept are rejected.
 */
function parseDecimal(s: string, a: number, b: number): number {
  let i = a;
  let neg = false;
  let c = i < b ? s.charCodeAt(i) : 0;
  if (c === CH_PLUS || c === CH_MINUS) {
    neg = c === CH_MINUS;
    i++;
  }
  let mant = 0;
  let sig = 0; // significant digits kept in mant
  let exp = 0;
  let digits = 0;
  for (; i < b; i++) {
    c = s.charCodeAt(i);
    if (c < CH_0 || c > CH_9) break;
    digits++;
    if (mant !== 0 || c !== CH_0) {
      mant = mant * 10 + (c - CH_0);
      sig++;
    }
  }
  if (i < b && s.charCodeAt(i) === CH_DOT) {
    for (i++; i < b; i++) {
      c = s.charCodeAt(i);
      if (c < CH_0 || c > CH_9) break;
      digits++;
      if (mant !== 0 || c !== CH_0) {
        mant = mant * 10 + (c - CH_0);
        sig++;
      }
      exp--;
    }
  }
  if (digits === 0) return NaN;
  if (i < b && (s.charCodeAt(i) === CH_E || s.charCodeAt(i) === CH_e)) {
    i++;
    let eneg = false;
    c = i < b ? s.charCodeAt(i) : 0;
    if (c === CH_PLUS || c === CH_MINUS) {
      eneg = c === CH_MINUS;
      i++;
    }
    const e0 = i;
    let e = 0;
    for (; i < b; i++) {
      c = s.charCodeAt(i);
      if (c < CH_0 || c > CH_9) break;
      if (e < 100000) e = e * 10 + (c - CH_0);
    }
    if (i === e0) return NaN;
    exp += eneg ? -e : e;
  }
  if (i !== b) return NaN;
  if (mant === 0) return neg ? -0 : 0;
  if (sig <= 15 && exp >= -22 && exp <= 22) {
    // Clinger's fast path: one correctly rounded operation on exact operands.
    const x = exp < 0 ? mant / POW10[-exp] : mant * POW10[exp];
    return neg ? -x : x;
  }
  return parseFloat(s.slice(a, b));
}
