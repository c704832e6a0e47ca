/**
 * The OBJ reader's first half: it cuts the text into statements and tokens, reads numbers and
 * face-vertex tokens, counts lines, and words every problem as an {@link ObjParseError}. What a
 * statement means is the mesh builder's business (`obj-builder.ts`).
 *
 * The text is scanned once, by hand (no regular expressions, no per-line `split`), so the time is
 * linear in the length of the text whatever the text holds.
 */
import { WakefieldError } from '../errors.ts';
import { parseDecimal } from './obj-number.ts';
import { CH_0, CH_9, CH_BACKSLASH, CH_BOM, CH_CR, CH_LF, CH_MINUS, CH_PLUS, CH_SLASH, CH_SPACE } from './obj-chars.ts';

/**
 * The OBJ text is malformed. `message` reads `file:line: reason`, e.g.
 * `boat.obj:12: face index 9 is out of range (the file has 8 vertices so far)`.
 */
export class ObjParseError extends WakefieldError {
  override name = 'ObjParseError';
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

/** Statement keywords the builder acts on; anything else is KW_OTHER and skipped. */
export const KW_OTHER = 0;
export const KW_V = 1;
export const KW_VT = 2;
export const KW_VN = 3;
export const KW_F = 4;
export const KW_G = 5;
export const KW_O = 6;
export const KW_USEMTL = 7;

/** The kinds of face index, for {@link ObjScanner.resolveIndex}. */
export const INDEX_POSITION = 0;
export const INDEX_UV = 1;
export const INDEX_NORMAL = 2;
/** For each kind of face index: its name, and the element it counts, singular and plural. */
const INDEX_WORDS = [
  ['face index', 'vertex', 'vertices'],
  ['texture coordinate index', 'texture coordinate', 'texture coordinates'],
  ['normal index', 'normal', 'normals'],
] as const;


function isBlank(c: number): boolean {
  // Control characters count as blanks, like tabs. A BOM in mid-file (from concatenated files)
  // is a blank too, rather than glued to the keyword after it.
  return c <= CH_SPACE || c === CH_BOM;
}

function nextOf(s: string, ch: string, from: number): number {
  const i = s.indexOf(ch, from);
  return i < 0 ? s.length : i;
}

export function plural(n: number, one: string, many: string): string {
  return `${n} ${n === 1 ? one : many}`;
}

function quote(s: string, a: number, b: number): string {
  // Long tokens (a mangled file can have megabyte lines) are cut so the message stays readable.
  return JSON.stringify(b - a > 40 ? s.slice(a, a + 40) + '…' : s.slice(a, b));
}

/**
 * Walks the text statement by statement: `next()` makes the following non-empty statement
 * current, its tokens in `tokStart`/`tokEnd` (offsets into `s`) and its first line in `line`.
 */
export class ObjScanner {
  readonly file: string;
  /** Line where the current statement starts: what errors name. */
  line = 1;
  /** The last physical line the scan has reached (a file without faces is reported there). */
  lastLine = 1;
  /** The string the current tokens index: the text itself, or a statement joined across lines. */
  s = '';
  /** Tokens of the current statement, the keyword first. */
  count = 0;
  tokStart: Int32Array = new Int32Array(64);
  tokEnd: Int32Array = new Int32Array(64);

  /** What {@link corner} read: raw (1-based or negative) indices; uv and normal 0 when absent. */
  rawV = 0;
  rawT = 0;
  rawN = 0;
  /** Token offsets of the position, uv and normal parts of the last corner (uv/normal -1 if absent). */
  vEnd = 0;
  tStart = -1;
  tEnd = -1;
  nStart = -1;

  private readonly text: string;
  private pos: number;
  private physLine = 1;
  // Next LF, CR and '#' at or after pos (length when none); native indexOf keeps the scan fast
  // before the JIT warms up, and each is searched again only once pos has passed it.
  private lf = -1;
  private cr = -1;
  private hashAt = -1;
  /** Pieces of a statement continued with a trailing backslash, and the line it started on. */
  private pending: string[] | null = null;
  private pendingLine = 0;
  private intValue = 0;

  constructor(text: string, file: string) {
    this.text = text;
    this.file = file;
    this.pos = text.length > 0 && text.charCodeAt(0) === CH_BOM ? 1 : 0;
  }

  /** Makes the next statement with at least one token current; false at the end of the text. */
  next(): boolean {
    const t = this.text;
    const n = t.length;
    while (this.pos < n) {
      const pos = this.pos;
      const line = this.physLine;
      this.lastLine = line;
      if (this.lf < pos) this.lf = nextOf(t, '\n', pos);
      if (this.cr < pos) this.cr = nextOf(t, '\r', pos);
      if (this.hashAt < pos) this.hashAt = nextOf(t, '#', pos);
      const eol = this.lf < this.cr ? this.lf : this.cr;
      const hash = this.hashAt < eol ? this.hashAt : -1;
      const end = hash >= 0 ? hash : eol;
      // A backslash ending a comment is part of the comment, not a continuation.
      let cont = -1;
      if (hash < 0) {
        let k = end - 1;
        while (k >= pos && isBlank(t.charCodeAt(k))) k--;
        if (k >= pos && t.charCodeAt(k) === CH_BACKSLASH) cont = k;
      }
      this.pos = eol >= n ? n : eol + (t.charCodeAt(eol) === CH_CR && t.charCodeAt(eol + 1) === CH_LF ? 2 : 1);
      this.physLine = line + 1;
      if (cont >= 0) {
        if (this.pending === null) {
          this.pending = [];
          this.pendingLine = line;
        }
        this.pending.push(t.slice(pos, cont));
      } else if (this.pending !== null) {
        this.pending.push(t.slice(pos, end));
        if (this.flush()) return true;
      } else if (this.tokenize(t, pos, end, line) > 0) {
        return true;
      }
    }
    // A backslash at the very end of the file just ends the statement.
    return this.pending !== null && this.flush();
  }

  private flush(): boolean {
    const joined = this.pending!.join(' ');
    this.pending = null;
    return this.tokenize(joined, 0, joined.length, this.pendingLine) > 0;
  }

  /** Splits s[a, b) at blanks into tokStart/tokEnd; returns the token count. */
  private tokenize(s: string, a: number, b: number, line: number): number {
    this.s = s;
    this.line = line;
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
    this.count = count;
    return count;
  }

  /** The current statement's keyword, as one of the KW_ constants. */
  keyword(): number {
    const s = this.s;
    const k = this.tokStart[0];
    const len = this.tokEnd[0] - k;
    const c0 = s.charCodeAt(k);
    if (len === 1) {
      if (c0 === 102 /* f */) return KW_F;
      if (c0 === 118 /* v */) return KW_V;
      if (c0 === 103 /* g */) return KW_G;
      if (c0 === 111 /* o */) return KW_O;
    } else if (len === 2 && c0 === 118) {
      const c1 = s.charCodeAt(k + 1);
      if (c1 === 116 /* t */) return KW_VT;
      if (c1 === 110 /* n */) return KW_VN;
    } else if (len === 6 && s.startsWith('usemtl', k)) {
      return KW_USEMTL;
    }
    // mtllib, s, l, p, vp, cstype, … are not needed to draw the model.
    return KW_OTHER;
  }

  /** Token `tok` of the current statement as text. */
  word(tok: number): string {
    return this.s.slice(this.tokStart[tok], this.tokEnd[tok]);
  }

  /** Tokens `from` to the last, joined by single spaces. */
  rest(from: number): string {
    let out = this.word(from);
    for (let j = from + 1; j < this.count; j++) out += ' ' + this.word(j);
    return out;
  }

  fail(reason: string): never {
    throw new ObjParseError(this.file, this.line, reason);
  }

  /** Fails naming another line than the statement's (where the value a face uses was written). */
  failAt(line: number, reason: string): never {
    throw new ObjParseError(this.file, line, reason);
  }

  /**
   * Why the last `value` was no finite 32-bit float (not a number, NaN, an infinity, or too
   * large for one), or '' when it was one.
   */
  badValue = '';

  /**
   * Token `tok` as a number that fits a 32-bit float, or NaN with the reason in `badValue` (in
   * words, `where` naming the value): a coordinate only matters where a face uses it.
   */
  value(tok: number, where: string): number {
    const s = this.s;
    const a = this.tokStart[tok];
    const b = this.tokEnd[tok];
    const x = parseDecimal(s, a, b);
    this.badValue = '';
    if (Number.isNaN(x)) {
      const word = s.slice(a, Math.min(b, a + 10)).toLowerCase().replace(/^[+-]/, '');
      const named = word === 'nan' || word === 'inf' || word === 'infinity';
      this.badValue = `${where} is ${quote(s, a, b)}, which is not ${named ? 'a finite number' : 'a number'}`;
    } else if (!Number.isFinite(Math.fround(x))) {
      this.badValue = `${where} is ${quote(s, a, b)}, which is too large (it overflows to infinity)`;
    }
    return this.badValue === '' ? x : Number.NaN;
  }

  /**
   * Reads face vertex token `tok` (`v`, `v/vt`, `v//vn` or `v/vt/vn`) into rawV/rawT/rawN and
   * the offsets of its parts; tStart/nStart are -1 for a part that is absent. A part left empty
   * at the end (`1/`, `1//`, `1/2/`, which some exporters write) is absent, as Blender's and
   * three.js's readers take it.
   */
  corner(tok: number): void {
    const s = this.s;
    const a = this.tokStart[tok];
    const b = this.tokEnd[tok];
    // Check the whole token's shape first, so `1/2/3/4` is reported as malformed, not as range.
    let i = this.readIndex(s, a, b);
    if (i < 0) this.malformed(s, a, b);
    this.rawV = this.intValue;
    this.vEnd = i;
    this.rawT = 0;
    this.tStart = this.tEnd = -1;
    this.rawN = 0;
    this.nStart = -1;
    if (i === b) return;
    if (s.charCodeAt(i) !== CH_SLASH) this.malformed(s, a, b);
    i++;
    if (i < b && s.charCodeAt(i) !== CH_SLASH) {
      this.tStart = i;
      i = this.readIndex(s, i, b);
      if (i < 0) this.malformed(s, a, b);
      this.rawT = this.intValue;
      this.tEnd = i;
    }
    if (i === b) return; // "1/2" or "1/"
    if (s.charCodeAt(i) !== CH_SLASH) this.malformed(s, a, b);
    if (i + 1 === b) return; // "1//" or "1/2/"
    this.nStart = i + 1;
    i = this.readIndex(s, this.nStart, b);
    if (i !== b) this.malformed(s, a, b); // also catches 1/2/3/4
    this.rawN = this.intValue;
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

  /**
   * The 0-based index for the 1-based or negative (relative) index `raw` of an element of
   * `kind` (INDEX_…) when the file has `have` of them so far; written s[a, b) for errors.
   */
  resolveIndex(kind: number, raw: number, have: number, a: number, b: number, firstFace = false): number {
    if (raw === 0) {
      // In the file's first face a 0 is likely a file that counts from 0, not a slip.
      this.fail(
        `${INDEX_WORDS[kind][0]} 0 is not valid (indices start at 1; negative ones count back ` +
          `from the last)${firstFace ? '; if the file counts from 0, every index must be one more' : ''}`,
      );
    }
    if ((raw > 0 && raw > have) || (raw < 0 && -raw > have)) {
      const [what, one, many] = INDEX_WORDS[kind];
      const s = this.s;
      const text = b - a > 24 ? s.slice(a, a + 24) + '…' : s.slice(a, b);
      this.fail(`${what} ${text} is out of range (the file has ${plural(have, one, many)} so far)`);
    }
    return raw > 0 ? raw - 1 : have + raw;
  }
}
