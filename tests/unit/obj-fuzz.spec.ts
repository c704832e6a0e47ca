import { test, expect } from '@playwright/test';
import { parseObj, ObjParseError, type ObjMesh } from '../../src/model/obj.ts';

// Seeded fuzzing of parseObj. Whatever the text, parseObj must either return a well-formed mesh
// or throw an ObjParseError naming a line of the text, and never hang. Every case derives from a
// fixed seed, so a failure names the seed that reproduces it.

/** mulberry32: a tiny, fast, well-mixed 32-bit PRNG; returns floats in [0, 1). */
function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

class Rng {
  private readonly next: () => number;
  constructor(seed: number) {
    this.next = mulberry32(seed);
  }
  float(): number {
    return this.next();
  }
  /** An integer in [0, n). */
  int(n: number): number {
    return Math.floor(this.next() * n);
  }
  /** An integer in [lo, hi]. */
  range(lo: number, hi: number): number {
    return lo + this.int(hi - lo + 1);
  }
  chance(p: number): boolean {
    return this.next() < p;
  }
  pick<T>(items: readonly T[]): T {
    return items[this.int(items.length)];
  }
}

const FILE = 'fuzz.obj';

function lineCount(text: string): number {
  return text.split(/\r\n|\r|\n/).length;
}

function describe(text: string): string {
  const shown = text.length > 600 ? text.slice(0, 600) + `… (${text.length} chars)` : text;
  return JSON.stringify(shown);
}

/** Checks the structural promises of a mesh; returns a problem, or null when it is well-formed. */
function meshProblem(m: ObjMesh): string | null {
  if (!(m.vertices instanceof Float32Array)) return 'vertices is not a Float32Array';
  if (m.vertices.length !== m.vertexCount * 8) {
    return `vertices.length ${m.vertices.length} != 8 * ${m.vertexCount}`;
  }
  const idx = m.indices;
  const wantType = m.vertexCount <= 0x10000 ? Uint16Array : Uint32Array;
  if (!(idx instanceof wantType)) return `indices is a ${idx.constructor.name} for ${m.vertexCount} vertices`;
  if (idx.length <= 0 || idx.length % 3 !== 0) return `indices.length ${idx.length} is not a positive multiple of 3`;
  const used = new Uint8Array(m.vertexCount);
  for (let i = 0; i < idx.length; i++) {
    if (idx[i] >= m.vertexCount) return `index ${i} is ${idx[i]}, past the ${m.vertexCount} vertices`;
    used[idx[i]] = 1;
  }
  if (!used.every((u) => u === 1)) return 'some vertex is never drawn';
  const d = m.vertices;
  for (let i = 0; i < d.length; i++) if (!Number.isFinite(d[i])) return `vertices[${i}] is ${d[i]}`;
  for (let i = 0; i < m.vertexCount; i++) {
    const o = 8 * i;
    const len = Math.hypot(d[o + 3], d[o + 4], d[o + 5]);
    if (Math.abs(len - 1) > 1e-3) return `normal of vertex ${i} has length ${len}`;
    for (let k = 0; k < 3; k++) {
      if (d[o + k] < m.bounds.min[k] || d[o + k] > m.bounds.max[k]) return `vertex ${i} lies outside bounds`;
    }
  }
  let end = 0;
  const ranges = new Set<string>();
  const names = new Set<string>();
  let last = '';
  for (const g of m.groups) {
    if (g.first !== end) return `group ${g.name} starts at ${g.first}, expected ${end}`;
    if (g.count <= 0 || g.count % 3 !== 0) return `group ${g.name} has count ${g.count}`;
    if (g.material !== undefined && typeof g.material !== 'string') return `group ${g.name} has material ${String(g.material)}`;
    const key = `${g.name}\n${g.material}`;
    if (ranges.has(key)) return `group ${g.name} with material ${g.material} appears twice`;
    ranges.add(key);
    // One name's ranges are neighbours.
    if (g.name !== last && names.has(g.name)) return `group ${g.name} is split by another`;
    names.add(g.name);
    last = g.name;
    const b = m.groupBounds(g.name);
    if (b === null) return `groupBounds(${g.name}) is null`;
    for (let i = g.first; i < g.first + g.count; i++) {
      for (let k = 0; k < 3; k++) {
        const x = d[8 * idx[i] + k];
        if (x < b.min[k] || x > b.max[k]) return `corner ${i} lies outside the bounds of ${g.name}`;
      }
    }
    end += g.count;
  }
  if (end !== idx.length) return `groups cover ${end} of ${idx.length} indices`;
  return null;
}

interface Outcome {
  ok: number;
  errors: number;
}

/** Parses `text`, failing the test unless the result is a good mesh or a good ObjParseError. */
function check(text: string, seed: number, outcome: Outcome): ObjMesh | null {
  let mesh: ObjMesh;
  try {
    mesh = parseObj(text, FILE);
  } catch (err) {
    if (!(err instanceof ObjParseError)) {
      throw new Error(`seed ${seed}: threw ${String(err)} (not an ObjParseError) for ${describe(text)}`);
    }
    const lines = lineCount(text);
    if (!Number.isInteger(err.line) || err.line < 1 || err.line > lines) {
      throw new Error(
        `seed ${seed}: error line ${err.line} outside 1..${lines}: ${err.message} for ${describe(text)}`,
      );
    }
    if (err.file !== FILE || err.reason === '' || err.message !== `${FILE}:${err.line}: ${err.reason}`) {
      throw new Error(`seed ${seed}: badly formed error ${JSON.stringify(err.message)}`);
    }
    outcome.errors++;
    return null;
  }
  const problem = meshProblem(mesh);
  if (problem !== null) throw new Error(`seed ${seed}: ${problem} for ${describe(text)}`);
  outcome.ok++;
  return mesh;
}

// ---- Token soup -------------------------------------------------------------------------------

const KEYWORDS = [
  'v', 'vt', 'vn', 'f', 'f', 'f', 'g', 'o', 'usemtl', 's', 'l', 'p', 'vp', 'mtllib', 'cstype', '#', '', 'V', 'fo',
];
const ARGS = [
  '0', '1', '2', '3', '-1', '-2', '-3', '.5', '-.5', '+1.', '1e-3', '2.5E+2', '1e999', '-1e999', '1e39', 'nan',
  'NaN', 'inf', '-Infinity', 'abc', '1e', '1..2', '99999999999999999999', '-99999', '4294967297', '-0',
  '1/1', '1//1', '1/1/1', '-1/-1/-1', '2/-1', '1//', 'a/b', '1/2/3/4', '/', '//', '3/', '/3', '1/2/',
  '#', '#c', '\\', 'x\\', '\uFEFF', 'name', 'hull', 'deck',
];
const SEPARATORS = [' ', ' ', ' ', '\t', '  ', ' \t '];
const ENDINGS = ['\n', '\n', '\r\n', '\r', ' \\\n', '\\\r\n', '\n\n'];
const PRELUDE = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n';

// Arguments that are valid after the prelude, so some soups parse and reach the mesh builder.
const TAME_NUMBERS = ['0', '1', '-1', '.5', '-.5', '+2.', '1e-3', '2.5E+2', '-0'];
const TAME_INDICES = ['1', '2', '3', '-1', '-2', '-3', '1/1', '2//1', '3/1/1', '-1/-1/-1'];
const TAME_ENDINGS = ['\n', '\r\n', '\r', ' # c\n'];

function tokenSoup(rng: Rng): string {
  const tame = rng.chance(0.3);
  let text = tame || rng.chance(0.5) ? PRELUDE : '';
  if (rng.chance(0.1)) text = '\uFEFF' + text;
  const lines = rng.range(0, 30);
  for (let i = 0; i < lines; i++) {
    const kw = rng.pick(KEYWORDS);
    let line = kw;
    if (tame && (kw === 'v' || kw === 'vn' || kw === 'vt')) {
      for (let j = rng.range(3, 4); j > 0; j--) line += rng.pick(SEPARATORS) + rng.pick(TAME_NUMBERS);
    } else if (tame && kw === 'f') {
      for (let j = rng.range(3, 6); j > 0; j--) line += rng.pick(SEPARATORS) + rng.pick(TAME_INDICES);
    } else if (!tame || kw !== '#') {
      const pool = tame ? TAME_NUMBERS : ARGS;
      for (let j = rng.range(0, 6); j > 0; j--) line += rng.pick(SEPARATORS) + rng.pick(pool);
    }
    text += line + rng.pick(tame ? TAME_ENDINGS : ENDINGS);
  }
  return rng.chance(0.2) ? text.slice(0, rng.int(text.length + 1)) : text;
}

// ---- Valid meshes, with the output they must produce --------------------------------------------

interface ExpectedCorner {
  p: number[];
  uv: number[];
  /** The explicit normal, normalised, or null when smoothed. */
  n: number[] | null;
}

interface ValidMesh {
  text: string;
  /** Per range in output order: its group name, material and faces (their corners) in order. */
  groups: { name: string; material: string | null; faces: ExpectedCorner[][] }[];
}

/** A number written in one of the spellings OBJ files use, and the float32 value it denotes. */
function numberText(rng: Rng, x: number): [string, number] {
  let s: string;
  switch (rng.int(6)) {
    case 0:
      s = x.toFixed(rng.int(7));
      break;
    case 1:
      s = x.toExponential(rng.int(6));
      if (rng.chance(0.5)) s = s.toUpperCase();
      break;
    case 2:
      s = String(x);
      break;
    case 3:
      s = x.toFixed(rng.range(1, 4)).replace(/^(-?)0\./, '$1.');
      break;
    case 4:
      s = String(Math.round(x));
      break;
    default:
      s = (x >= 0 ? '+' : '') + x.toPrecision(rng.range(1, 17));
  }
  return [s, Math.fround(parseFloat(s))];
}

const FILLER = ['# comment', '#', '', '   ', 's 1', 'mtllib boat.mtl', 'l 1 2', '# c \\'];

function validMesh(rng: Rng): ValidMesh {
  const positions: number[][] = [];
  const uvs: number[][] = [];
  const normals: number[][] = [];
  const statements: string[] = [];
  // The rules: g and o name the group, usemtl sets the material (held across g and o); ranges
  // go by group name in order of first appearance, then by material in order of first use.
  const order: string[] = [];
  const materialsOf = new Map<string, (string | null)[]>();
  const faces = new Map<string, ExpectedCorner[][]>();
  let group: string | null = null;
  let material: string | null = null;
  const materialNames = ['wood', 'paint', 'Metal', 'mat.001', 'white'];
  const groupNames = ['hull', 'deck', 'inner', 'outer', 'cabin', 'default', 'mat.001'];
  const sep = (): string => (rng.chance(0.8) ? ' ' : rng.pick(SEPARATORS));

  const coords = (kw: string, n: number, scale: number): number[] => {
    let line = kw;
    const values: number[] = [];
    for (let i = 0; i < n; i++) {
      const [s, x] = numberText(rng, (rng.float() * 2 - 1) * scale);
      line += sep() + s;
      values.push(x);
    }
    statements.push(line);
    return values;
  };
  const addPosition = (): void => {
    const p = coords('v', 3, 10);
    if (rng.chance(0.1)) statements[statements.length - 1] += ' 1.0';
    positions.push(p);
  };
  const addUv = (): void => {
    const t = coords('vt', rng.chance(0.2) ? 1 : 2, 1);
    if (t.length === 1) t.push(0);
    uvs.push(t);
  };
  const addNormal = (): void => {
    let n = coords('vn', 3, 1);
    while (Math.hypot(n[0], n[1], n[2]) < 0.1) {
      statements.pop();
      n = coords('vn', 3, 1);
    }
    const l = Math.hypot(n[0], n[1], n[2]);
    normals.push(n.map((x) => x / l));
  };
  const ref = (count: number, i: number): string => String(rng.chance(0.3) ? i - count : i + 1);
  const addFace = (): void => {
    if (group === null) {
      group = 'default';
      if (!order.includes(group)) order.push(group);
    }
    const n = rng.chance(0.6) ? rng.range(3, 4) : rng.range(5, 12);
    const face: ExpectedCorner[] = [];
    let line = 'f';
    for (let k = 0; k < n; k++) {
      const v = rng.int(positions.length);
      const forms = ['v'];
      if (uvs.length > 0) forms.push('v/vt');
      if (normals.length > 0) forms.push('v//vn');
      if (uvs.length > 0 && normals.length > 0) forms.push('v/vt/vn');
      const form = rng.pick(forms);
      const t = form.includes('vt') ? rng.int(uvs.length) : -1;
      const nn = form.includes('vn') ? rng.int(normals.length) : -1;
      let tok = ref(positions.length, v);
      if (form === 'v/vt' || form === 'v/vt/vn') tok += '/' + ref(uvs.length, t);
      if (form === 'v//vn') tok += '//' + ref(normals.length, nn);
      if (form === 'v/vt/vn') tok += '/' + ref(normals.length, nn);
      // Some exporters leave the missing parts' slashes in: 1/, 1//, 1/2/.
      if (rng.chance(0.1)) tok += form === 'v' ? rng.pick(['/', '//']) : form === 'v/vt' ? '/' : '';
      line += sep() + tok;
      face.push({ p: positions[v], uv: t >= 0 ? uvs[t] : [0, 0], n: nn >= 0 ? normals[nn] : null });
    }
    statements.push(line);
    const key = `${group}\n${material}`;
    const list = faces.get(key) ?? [];
    list.push(face);
    faces.set(key, list);
    const mats = materialsOf.get(group) ?? [];
    if (!mats.includes(material)) mats.push(material);
    materialsOf.set(group, mats);
  };
  const openGroup = (): void => {
    const kw = rng.pick(['g', 'o', 'usemtl']);
    if (kw === 'usemtl') {
      material = rng.chance(0.1) ? null : rng.pick(materialNames);
      statements.push(material === null ? 'usemtl' : `usemtl ${material}`);
      return;
    }
    if (kw === 'g' && rng.chance(0.1)) {
      statements.push('g');
      group = 'default';
    } else {
      group = rng.pick(groupNames);
      statements.push(kw + ' ' + group + (kw === 'g' && rng.chance(0.2) ? ' other' : ''));
    }
    if (!order.includes(group)) order.push(group);
  };

  for (let i = 0; i < 3; i++) addPosition();
  const steps = rng.range(1, 40);
  for (let i = 0; i < steps; i++) {
    const r = rng.float();
    if (r < 0.25) addPosition();
    else if (r < 0.35) addUv();
    else if (r < 0.45) addNormal();
    else if (r < 0.75) addFace();
    else if (r < 0.85) openGroup();
    else if (r < 0.9) statements.push(rng.pick(FILLER));
    else statements.push('vp 0.5 0.5');
  }
  addFace();

  let text = rng.chance(0.1) ? '\uFEFF' : '';
  for (let s of statements) {
    if (rng.chance(0.1)) s += ' # note';
    // Continue a statement over two lines at a space between its tokens.
    const space = s.indexOf(' ', 2);
    if (rng.chance(0.08) && space > 0 && !s.includes('#')) {
      s = s.slice(0, space) + rng.pick([' \\', '\\', ' \\ ']) + rng.pick(['\n', '\r\n', '\r']) + s.slice(space);
    }
    if (rng.chance(0.1)) s = rng.pick(['\t', '  ']) + s;
    text += s + rng.pick(['\n', '\n', '\r\n', '\r']);
  }
  return {
    text,
    groups: order.flatMap((name) =>
      (materialsOf.get(name) ?? []).map((m) => ({ name, material: m, faces: faces.get(`${name}\n${m}`)! })),
    ),
  };
}

/**
 * The mesh against the reference, face by face: a face of n corners is n − 2 triangles, in file
 * order within its range. A triangle is its corners in order; a larger face's triangles are
 * made of its own corners, every one of them used (which ones go together is the reader's to
 * choose: the fan where it tiles the face, else the face's ears; tests/unit/obj-polygons.spec.ts
 * checks the geometry).
 */
function compareWithReference(mesh: ObjMesh, want: ValidMesh, seed: number): void {
  const fail = (what: string): never => {
    throw new Error(`seed ${seed}: ${what} for ${describe(want.text)}`);
  };
  const names = mesh.groups.map((g) => `${g.name}/${g.material ?? '-'}:${g.count}`).join(' ');
  const triangleCorners = (faces: ExpectedCorner[][]): number => faces.reduce((a, f) => a + 3 * (f.length - 2), 0);
  const wantNames = want.groups.map((g) => `${g.name}/${g.material ?? '-'}:${triangleCorners(g.faces)}`).join(' ');
  if (names !== wantNames) fail(`groups ${names}, expected ${wantNames}`);
  const d = mesh.vertices;
  const same = (i: number, c: ExpectedCorner): string | null => {
    const o = 8 * mesh.indices[i];
    for (let k = 0; k < 3; k++) if (d[o + k] !== c.p[k]) return `position ${d[o + k]} != ${c.p[k]}`;
    for (let k = 0; k < 2; k++) if (d[o + 6 + k] !== Math.fround(c.uv[k])) return `uv ${d[o + 6 + k]} != ${c.uv[k]}`;
    if (c.n !== null) for (let k = 0; k < 3; k++) if (Math.abs(d[o + 3 + k] - c.n[k]) > 1e-5) return `normal ${d[o + 3 + k]} != ${c.n[k]}`;
    return null;
  };
  let i = 0;
  for (const g of want.groups) {
    for (const face of g.faces) {
      const end = i + 3 * (face.length - 2);
      if (face.length === 3) {
        for (const c of face) {
          const wrong = same(i, c);
          if (wrong) fail(`vertex ${i} ${wrong}`);
          i++;
        }
        continue;
      }
      const used = new Set<number>();
      for (; i < end; i++) {
        const k = face.findIndex((c) => same(i, c) === null);
        if (k < 0) fail(`vertex ${i} (${same(i, face[0])}) is none of its face's ${face.length} corners`);
        // A corner written twice in a face counts as used with its twin.
        face.forEach((c, j) => same(i, c) === null && used.add(j));
      }
      if (used.size !== face.length) fail(`a face of ${face.length} corners drew ${used.size} of them, ending at vertex ${i}`);
    }
  }
}

// ---- Mutations ----------------------------------------------------------------------------------

const INJECTIONS = [
  ' 99999999999 ', ' -99999 ', ' 0 ', ' -0 ', ' nan ', ' NaN ', ' 1e999 ', ' -1e999 ', ' 1e39 ', '/', '//', '///',
  '\\', '\\\n', '\\\r\n', '\uFEFF', '#', '\n', '\r', '\r\n', 'f ', 'v ', 'vt ', 'vn ', 'g ', '\t', '-', '.', 'e',
  '+', 'E+', ' 1/2/3/4 ', ' a/b ', ' 1// ', '\0', '\u00a0', '\u2028',
];

function longLine(rng: Rng): string {
  const n = rng.range(1000, 20000);
  switch (rng.int(6)) {
    case 0:
      return '\nf' + ' 1 2 3'.repeat(Math.ceil(n / 6)) + '\n';
    case 1:
      return '\nf' + ' -1'.repeat(Math.ceil(n / 3)) + '\n';
    case 2:
      return '\nv ' + '9'.repeat(n) + ' 0 0\n';
    case 3:
      return '\n# ' + 'x'.repeat(n) + '\n';
    case 4:
      return '\ng ' + 'n'.repeat(n) + '\n';
    default:
      return '/'.repeat(n);
  }
}

function mutate(text: string, rng: Rng): string {
  const count = rng.range(1, 6);
  let s = text;
  for (let k = 0; k < count; k++) {
    const at = rng.int(s.length + 1);
    switch (rng.int(9)) {
      case 0: // delete a run of characters
        s = s.slice(0, at) + s.slice(at + rng.range(1, 4));
        break;
      case 1: // duplicate a character
        s = s.slice(0, at) + s.charAt(at) + s.slice(at);
        break;
      case 2: // swap two neighbours
        if (at + 1 < s.length) s = s.slice(0, at) + s.charAt(at + 1) + s.charAt(at) + s.slice(at + 2);
        break;
      case 3:
      case 4:
        s = s.slice(0, at) + rng.pick(INJECTIONS) + s.slice(at);
        break;
      case 5: { // a backslash ending some line
        const eol = s.indexOf('\n', at);
        if (eol >= 0) s = s.slice(0, eol) + '\\' + s.slice(eol);
        else s += '\\';
        break;
      }
      case 6: { // a digit replaced, making indices huge, negative or zero
        const digit = s.slice(at).search(/[0-9]/);
        if (digit >= 0) {
          const p = at + digit;
          s = s.slice(0, p) + rng.pick(['0', '-', '999999', '-999999', '1e5', '.']) + s.slice(p + 1);
        }
        break;
      }
      case 7:
        if (rng.chance(0.3)) s = s.slice(0, at) + longLine(rng) + s.slice(at);
        break;
      default: // truncation
        if (rng.chance(0.3)) s = s.slice(0, at);
    }
  }
  return s;
}

// ---- Tests --------------------------------------------------------------------------------------

test.describe('parseObj fuzz', () => {
  test.setTimeout(20_000);

  test('random token soup either parses or throws ObjParseError naming a real line', () => {
    const outcome: Outcome = { ok: 0, errors: 0 };
    for (let i = 0; i < 1000; i++) {
      const seed = 0x50a9 + i;
      check(tokenSoup(new Rng(seed)), seed, outcome);
    }
    expect(outcome.ok + outcome.errors).toBe(1000);
    expect(outcome.errors).toBeGreaterThan(100);
    expect(outcome.ok).toBeGreaterThan(20);
  });

  test('valid random meshes parse exactly as a reference model says', () => {
    const outcome: Outcome = { ok: 0, errors: 0 };
    for (let i = 0; i < 1000; i++) {
      const seed = 0xbea7 + i;
      const want = validMesh(new Rng(seed));
      const mesh = check(want.text, seed, outcome);
      if (mesh === null) throw new Error(`seed ${seed}: a valid mesh did not parse: ${describe(want.text)}`);
      compareWithReference(mesh, want, seed);
    }
    expect(outcome.ok).toBe(1000);
  });

  test('mutated meshes either parse or throw ObjParseError naming a real line', () => {
    const outcome: Outcome = { ok: 0, errors: 0 };
    for (let i = 0; i < 2000; i++) {
      const seed = 0x3a7e + i;
      const rng = new Rng(seed);
      check(mutate(validMesh(rng).text, rng), seed, outcome);
    }
    expect(outcome.ok + outcome.errors).toBe(2000);
    expect(outcome.errors).toBeGreaterThan(200);
    expect(outcome.ok).toBeGreaterThan(200);
  });

  test('pathological inputs finish quickly', () => {
    const tri = 'v 0 0 0\nv 1 0 0\nv 0 1 0\n';
    const cases: [string, string][] = [
      ['a 200k-vertex polygon', tri + 'f ' + '1 2 3 '.repeat(66_667) + '\n'],
      ['a 1 MB run of slashes', tri + 'f 1 2 ' + '/'.repeat(1 << 20)],
      ['a 1 MB number', 'v ' + '1'.repeat(1 << 20) + ' 0 0\n'],
      ['a 1 MB index', tri + 'f 1 2 ' + '9'.repeat(1 << 20)],
      ['100k continuation lines', tri + 'f 1 2 3' + ' \\\n'.repeat(100_000) + '1\n'],
      ['100k comment lines', '#\n'.repeat(100_000) + tri + 'f 1 2 3'],
      ['1 MB of blanks and CRs', ' \t\r'.repeat(350_000) + tri + 'f 1 2 3'],
      ['10k groups', tri + Array.from({ length: 10_000 }, (_, i) => `g g${i}\nf 1 2 3\n`).join('')],
      ['100k positions, one face', 'v 1 2 3\n'.repeat(100_000) + 'f 1 -1 50000'],
      ['1 MB of hashes', '#'.repeat(1 << 20)],
      ['1 MB of backslashes', '\\'.repeat(1 << 20)],
      ['1 MB of minus signs', 'v ' + '-'.repeat(1 << 20)],
    ];
    const outcome: Outcome = { ok: 0, errors: 0 };
    for (const [name, text] of cases) {
      const t0 = performance.now();
      check(text, 0, outcome);
      const ms = performance.now() - t0;
      expect(ms, name).toBeLessThan(5000); // linear work takes milliseconds; a hang never ends
    }
  });
});
