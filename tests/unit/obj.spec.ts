import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { parseObj, ObjParseError, type ObjMesh } from '../../src/model/obj.ts';
import { formatBytes, loadObj, LOAD_TIMEOUT_MS, progressNotice, type LoadProgress } from '../../src/model/load.ts';
import { LoadError, WakefieldError } from '../../src/errors.ts';

type V3 = [number, number, number];
interface Corner {
  p: V3;
  n: V3;
  uv: [number, number];
}

/** Triangle corner i of the mesh (the vertex its index i names), unpacked. */
function at(mesh: ObjMesh, i: number): Corner {
  const d = mesh.vertices;
  const o = mesh.indices[i] * 8;
  return { p: [d[o], d[o + 1], d[o + 2]], n: [d[o + 3], d[o + 4], d[o + 5]], uv: [d[o + 6], d[o + 7]] };
}

/** The position of every triangle corner, in order. */
function positions(mesh: ObjMesh): V3[] {
  return Array.from({ length: mesh.indices.length }, (_, i) => at(mesh, i).p);
}

function expectVec(actual: number[], expected: number[], digits = 6): void {
  expect(actual.length).toBe(expected.length);
  actual.forEach((x, i) => expect(x, `component ${i} of [${actual}]`).toBeCloseTo(expected[i], digits));
}

/** Parses `text` expecting an ObjParseError; checks line and reason, returns the error. */
function parseError(text: string, line: number, reason: string | RegExp, file = 'boat.obj'): ObjParseError {
  let caught: unknown;
  try {
    parseObj(text, file);
  } catch (err) {
    caught = err;
  }
  expect(caught).toBeInstanceOf(ObjParseError);
  const err = caught as ObjParseError;
  expect(err.line).toBe(line);
  expect(err.file).toBe(file);
  if (typeof reason === 'string') expect(err.reason).toBe(reason);
  else expect(err.reason).toMatch(reason);
  expect(err.message).toBe(`${file}:${line}: ${err.reason}`);
  return err;
}

const TRI = 'v 0 0 0\nv 1 0 0\nv 0 1 0\n';
const QUAD = 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n';

test.describe('parseObj: statements and index forms', () => {
  test('v form: positions, face normal from CCW winding, uv 0,0, default group, bounds', () => {
    const m = parseObj(TRI + 'f 1 2 3\n', 'tri.obj');
    expect(m.name).toBe('tri.obj');
    expect(m.vertexCount).toBe(3);
    expect(m.vertices).toBeInstanceOf(Float32Array);
    expect(m.vertices.length).toBe(24);
    expect(Array.from(m.indices)).toEqual([0, 1, 2]);
    expect(positions(m)).toEqual([[0, 0, 0], [1, 0, 0], [0, 1, 0]]);
    for (let i = 0; i < 3; i++) {
      expect(at(m, i).n).toEqual([0, 0, 1]);
      expect(at(m, i).uv).toEqual([0, 0]);
    }
    expect(m.groups).toEqual([{ name: 'default', first: 0, count: 3 }]);
    expect(m.bounds).toEqual({ min: [0, 0, 0], max: [1, 1, 0] });
    expect(m.groupBounds('default')).toEqual({ min: [0, 0, 0], max: [1, 1, 0] });
    expect(m.groupBounds('nope')).toBeNull();
  });

  test('the default name is model.obj', () => {
    expect(parseObj(TRI + 'f 1 2 3').name).toBe('model.obj');
    expect(() => parseObj('f 1 2 3')).toThrow(/^model\.obj:1: /);
  });

  test('clockwise winding faces the other way', () => {
    const m = parseObj(TRI + 'f 1 3 2\n');
    expect(at(m, 0).n).toEqual([0, 0, -1]);
  });

  test('v/vt form: uvs; a missing v is 0 and w is ignored', () => {
    const m = parseObj(TRI + 'vt 0.25 0.75\nvt 0.5\nvt 1 0.5 0.9\nf 1/1 2/2 3/3\n');
    expect(at(m, 0).uv).toEqual([0.25, 0.75]);
    expect(at(m, 1).uv).toEqual([0.5, 0]);
    expect(at(m, 2).uv).toEqual([1, 0.5]);
    expect(at(m, 0).n).toEqual([0, 0, 1]);
  });

  test('v//vn form: explicit normals are used, normalised', () => {
    const m = parseObj(TRI + 'vn 0 0 2\nvn 3 4 0\nvn 0 -1 0\nf 1//1 2//2 3//3\n');
    expectVec(at(m, 0).n, [0, 0, 1]);
    expectVec(at(m, 1).n, [0.6, 0.8, 0]);
    expectVec(at(m, 2).n, [0, -1, 0]);
    expect(at(m, 1).uv).toEqual([0, 0]);
  });

  test('v/vt/vn form', () => {
    const m = parseObj(TRI + 'vt 0.5 0.5\nvt 1 1\nvn 1 0 0\nf 1/2/1 2/1/1 3/2/1\n');
    expect(at(m, 0)).toEqual({ p: [0, 0, 0], n: [1, 0, 0], uv: [1, 1] });
    expect(at(m, 1)).toEqual({ p: [1, 0, 0], n: [1, 0, 0], uv: [0.5, 0.5] });
    expect(at(m, 2)).toEqual({ p: [0, 1, 0], n: [1, 0, 0], uv: [1, 1] });
  });

  test('a face may mix index forms', () => {
    const m = parseObj(TRI + 'vt 0.5 0.25\nvn 1 0 0\nf 1 2/1 3//1\n');
    expect(at(m, 0)).toEqual({ p: [0, 0, 0], n: [0, 0, 1], uv: [0, 0] });
    expect(at(m, 1)).toEqual({ p: [1, 0, 0], n: [0, 0, 1], uv: [0.5, 0.25] });
    expect(at(m, 2)).toEqual({ p: [0, 1, 0], n: [1, 0, 0], uv: [0, 0] });
  });


  test('a part left empty at the end is absent: 1/, 1// and 1/2/ read as 1 and 1/2', () => {
    const m = parseObj(TRI + 'vt 0.5 0.25\nvn 1 0 0\nf 1/ 2// 3/1/\n');
    const plain = parseObj(TRI + 'vt 0.5 0.25\nvn 1 0 0\nf 1 2 3/1\n');
    expect(m.vertices).toEqual(plain.vertices);
    expect(m.indices).toEqual(plain.indices);
    expect(at(m, 2).uv).toEqual([0.5, 0.25]);
    expect(at(m, 2).n).toEqual([0, 0, 1]);
  });

  test('negative indices count back from the latest element', () => {
    const m = parseObj(TRI + 'vt 0.5 0.5\nvn 0 1 0\nf -3/-1/-1 -2/-1/-1 -1/-1/-1\nv 5 5 5\nf -4 -3 -1\n');
    expect(positions(m)).toEqual([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 0], [1, 0, 0], [5, 5, 5]]);
    expect(at(m, 0).n).toEqual([0, 1, 0]);
    expect(at(m, 2).uv).toEqual([0.5, 0.5]);
  });

  test('a convex quad is fan-triangulated into (1 2 3) (1 3 4)', () => {
    const m = parseObj(QUAD + 'f 1 2 3 4\n');
    expect(m.vertexCount).toBe(4);
    expect(Array.from(m.indices)).toEqual([0, 1, 2, 0, 2, 3]);
    expect(positions(m)).toEqual([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 0], [1, 1, 0], [0, 1, 0]]);
    for (let i = 0; i < 6; i++) expect(at(m, i).n).toEqual([0, 0, 1]);
    expect(m.groups).toEqual([{ name: 'default', first: 0, count: 6 }]);
  });

  test('a polygon of 1000 vertices becomes 998 triangles', () => {
    const n = 1000;
    let text = '';
    for (let i = 0; i < n; i++) {
      const a = (2 * Math.PI * i) / n;
      text += `v ${Math.cos(a)} ${Math.sin(a)} 0\n`;
    }
    text += 'f ' + Array.from({ length: n }, (_, i) => i + 1).join(' ') + '\n';
    const m = parseObj(text);
    expect(m.indices.length).toBe(3 * (n - 2));
    expect(m.vertexCount).toBe(n);
    expect(at(m, 3 * 500 + 2).p[0]).toBeCloseTo(Math.cos((2 * Math.PI * 502) / n), 6);
    for (let i = 0; i < m.indices.length; i += 97) expectVec(at(m, i).n, [0, 0, 1]);
  });

  test('v ignores w and any further numbers (e.g. vertex colours)', () => {
    const m = parseObj('v 0 0 0 1\nv 1 0 0 0.5 0.1 0.2\nv 0 1 0 x y\nf 1 2 3\n');
    expect(positions(m)).toEqual([[0, 0, 0], [1, 0, 0], [0, 1, 0]]);
  });

  test('exponents and leading-dot numbers', () => {
    const m = parseObj('v 1e-3 2.5E+2 .5\nv -.5 +1. 1E2\nv 0.1 -0 3e0\nf 1 2 3\n');
    expect(positions(m)).toEqual([
      [Math.fround(1e-3), 250, 0.5],
      [-0.5, 1, 100],
      [Math.fround(0.1), -0, 3],
    ]);
  });

  test('numbers with many digits or large exponents round like parseFloat', () => {
    const nums = ['3.14159265358979323846', '1.7976931348623157e30', '123456789012345678', '4.9e-30', '0.000000000000000000000001'];
    const m = parseObj(`v ${nums[0]} ${nums[1]} ${nums[2]}\nv ${nums[3]} ${nums[4]} 0\nv 0 1 0\nf 1 2 3\n`);
    expect(at(m, 0).p).toEqual(nums.slice(0, 3).map((s) => Math.fround(parseFloat(s))));
    expect(at(m, 1).p).toEqual([Math.fround(4.9e-30), Math.fround(1e-24), 0]);
  });

  test('comments: whole lines, after statements, and touching a token', () => {
    const m = parseObj('# a boat\nv 0 0 0 # origin\nv 1 0 0#x\n  # indented\nv 0 1 0\nf 1 2 3 # the only face\n');
    expect(positions(m)).toEqual([[0, 0, 0], [1, 0, 0], [0, 1, 0]]);
  });

  test('blank lines, tabs and runs of whitespace', () => {
    const m = parseObj('\n\n  \t\nv\t0   0\t\t0\n\t v 1 0 0  \n\nv  0  1  0\t\nf\t1 \t 2    3   \n\n');
    expect(positions(m)).toEqual([[0, 0, 0], [1, 0, 0], [0, 1, 0]]);
  });

  test('CRLF line endings, with error lines counted correctly', () => {
    const m = parseObj(TRI.replace(/\n/g, '\r\n') + 'f 1 2 3\r\n');
    expect(m.vertexCount).toBe(3);
    parseError('v 0 0 0\r\n\r\nv 1 0 0\r\nf 1 2 4\r\n', 4, 'face index 4 is out of range (the file has 2 vertices so far)');
  });

  test('lone CR line endings, and a mix of all three', () => {
    const m = parseObj('v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r');
    expect(positions(m)).toEqual([[0, 0, 0], [1, 0, 0], [0, 1, 0]]);
    parseError('v 0 0 0\rv 1 0 0\r\nv 0 1 0\n\r\rf 1 2 0', 6, /^face index 0 is not valid/);
  });

  test('a leading UTF-8 byte-order mark is ignored', () => {
    const m = parseObj('\uFEFFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
    expect(m.vertexCount).toBe(3);
    expect(at(m, 1).p).toEqual([1, 0, 0]);
  });

  test('backslash continuations join lines; errors name the line the statement starts on', () => {
    const m = parseObj('v 0 \\\n0 0\nv 1 0 0\nv 0 1 0 \\  \n\nf 1 \\\r\n2 \\\r3\n');
    expect(positions(m)).toEqual([[0, 0, 0], [1, 0, 0], [0, 1, 0]]);
    parseError(TRI + 'f 1 \\\n 2 \\\n 7\nf 1 2 3\n', 4, 'face index 7 is out of range (the file has 3 vertices so far)');
    // A backslash at the very end of the file just ends the statement.
    expect(parseObj(TRI + 'f 1 2 3 \\').vertexCount).toBe(3);
  });

  test('a backslash inside a comment does not continue the line', () => {
    const m = parseObj('# note \\\nv 0 0 0\nv 1 0 0 # x \\\nv 0 1 0\nf 1 2 3\n');
    expect(positions(m)).toEqual([[0, 0, 0], [1, 0, 0], [0, 1, 0]]);
  });

  test('unused statements are skipped silently', () => {
    const text =
      'mtllib boat.mtl\no hull\ns 1\ns off\nvp 0.5 0.5\ncstype bezier\ndeg 3\nl 1 2\np 1\n' +
      TRI +
      'curv 0 1 1 2\nfoo bar baz\nV 9 9 9\nf 1 2 3\nend\n';
    const m = parseObj(text);
    expect(m.vertexCount).toBe(3);
    expect(m.groups).toEqual([{ name: 'hull', first: 0, count: 3 }]);
  });
});

test.describe('parseObj: groups', () => {
  const FOUR = QUAD + 'v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n';

  test('faces before any group statement go to default; g and o name groups, usemtl does not', () => {
    const m = parseObj(FOUR + 'f 1 2 3\ng hull\nf 1 3 4\no deck\nf 5 6 7\nusemtl paint\nf 5 7 8 6\n');
    expect(m.groups).toEqual([
      { name: 'default', first: 0, count: 3 },
      { name: 'hull', first: 3, count: 3 },
      { name: 'deck', first: 6, count: 3 },
      { name: 'deck', first: 9, count: 6, material: 'paint' },
    ]);
    expect(m.indices.length).toBe(15);
    expect(m.groupBounds('deck')).toEqual({ min: [0, 0, 1], max: [1, 1, 1] });
    expect(m.groupBounds('hull')).toEqual({ min: [0, 0, 0], max: [1, 1, 0] });
    expect(m.groupBounds('paint')).toBeNull();
    expect(m.bounds).toEqual({ min: [0, 0, 0], max: [1, 1, 1] });
  });

  test('a name seen again joins its earlier group, keeping groups contiguous in first-appearance order', () => {
    const m = parseObj(FOUR + 'g a\nf 1 2 3\ng b\nf 5 6 7\ng a\nf 1 3 4\ng b\nf 5 7 8\n');
    expect(m.groups).toEqual([
      { name: 'a', first: 0, count: 6 },
      { name: 'b', first: 6, count: 6 },
    ]);
    expect(positions(m)).toEqual([
      [0, 0, 0], [1, 0, 0], [1, 1, 0],
      [0, 0, 0], [1, 1, 0], [0, 1, 0],
      [0, 0, 1], [1, 0, 1], [1, 1, 1],
      [0, 0, 1], [1, 1, 1], [0, 1, 1],
    ]);
  });

  test('a cube in the style of tinyobjloader\u2019s cube.obj: six g groups, not four named after materials', () => {
    // Each face is `g <side> cube` (the side, inside the object) followed by a usemtl; the six
    // sides share four materials.
    const sides: [string, string, string][] = [
      ['front', 'white', '5 6 7 8'],
      ['back', 'white', '1 4 3 2'],
      ['right', 'red', '2 3 7 6'],
      ['top', 'white', '4 8 7 3'],
      ['left', 'green', '1 5 8 4'],
      ['bottom', 'light', '1 2 6 5'],
    ];
    let text = 'mtllib cube.mtl\n\n' + FOUR + '\n';
    for (const [side, material, face] of sides) text += `g ${side} cube\nusemtl ${material}\nf ${face}\n\n`;
    const m = parseObj(text, 'cube.obj');
    expect(m.groups).toEqual(sides.map(([name, material], i) => ({ name, first: 6 * i, count: 6, material })));
    expect(m.groupBounds('front')).toEqual({ min: [0, 0, 1], max: [1, 1, 1] });
    expect(m.groupBounds('left')).toEqual({ min: [0, 0, 0], max: [0, 1, 1] });
    expect(m.groupBounds('white')).toBeNull();
    expect(m.groupBounds('cube')).toBeNull();
  });

  test('a Blender-style export: o names each part, usemtl only gives its material', () => {
    const text =
      '# Blender 4.1.1\n# www.blender.org\nmtllib boat.mtl\n' +
      'o Motor\nv 0 0 2\nv 0.2 0 2\nv 0.2 0.5 2\nvn 0 0 1\nvt 0 0\ns 0\nusemtl Metal\nf 1/1/1 2/1/1 3/1/1\n' +
      'o Tiller\nv 0 0.5 1.5\nv 0 0.5 2\nv 0.1 0.6 2\nvn 0 1 0\ns 0\nusemtl Metal\nf 4/1/2 5/1/2 6/1/2\n' +
      'o Propeller\nv 0 -0.4 2.3\nv 0.1 -0.4 2.3\nv 0 -0.3 2.3\nusemtl Metal\nf 7/1/1 8/1/1 9/1/1\n';
    const m = parseObj(text);
    expect(m.groups).toEqual([
      { name: 'Motor', first: 0, count: 3, material: 'Metal' },
      { name: 'Tiller', first: 3, count: 3, material: 'Metal' },
      { name: 'Propeller', first: 6, count: 3, material: 'Metal' },
    ]);
    expect(m.groupBounds('Motor')).toEqual({ min: [0, 0, 2], max: [Math.fround(0.2), 0.5, 2] });
    expect(m.groupBounds('Metal')).toBeNull();
  });

  test('a material change splits a group into ranges that keep its name; groupBounds covers them all', () => {
    const m = parseObj(FOUR + 'g hull\nusemtl paint\nf 1 2 3\nusemtl wood\nf 1 3 4\nusemtl paint\nf 5 6 7\ng deck\nf 5 7 8\n');
    expect(m.groups).toEqual([
      // hull's faces in paint are one range (file order kept within it), then those in wood.
      { name: 'hull', first: 0, count: 6, material: 'paint' },
      { name: 'hull', first: 6, count: 3, material: 'wood' },
      // The material holds across g until the next usemtl.
      { name: 'deck', first: 9, count: 3, material: 'paint' },
    ]);
    expect(positions(m).slice(0, 6)).toEqual([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1]]);
    expect(m.groupBounds('hull')).toEqual({ min: [0, 0, 0], max: [1, 1, 1] });
    expect(m.groupBounds('deck')).toEqual({ min: [0, 0, 1], max: [1, 1, 1] });
  });

  test('one name\u2019s ranges stay together, in order of first use; usemtl without a name clears the material', () => {
    const m = parseObj(FOUR + 'g a\nusemtl x\nf 1 2 3\ng b\nf 5 6 7\ng a\nusemtl y\nf 1 3 4\nusemtl\nf 5 7 8\n');
    expect(m.groups.map((g) => `${g.name}/${g.material ?? '-'}`)).toEqual(['a/x', 'a/y', 'a/-', 'b/x']);
  });

  test('o takes the rest of its line as the name; g takes its first name', () => {
    const m = parseObj(FOUR + 'o Outer  Hull\nf 1 2 3\ng Inner Hull\nf 5 6 7\nusemtl Dark  Wood\nf 5 7 8\n');
    expect(m.groups).toEqual([
      { name: 'Outer Hull', first: 0, count: 3 },
      { name: 'Inner', first: 3, count: 3 },
      { name: 'Inner', first: 6, count: 3, material: 'Dark Wood' },
    ]);
  });

  test('g with several names uses the first; g with none is default; empty groups are left out', () => {
    const m = parseObj(FOUR + 'g empty\ng first second\nf 1 2 3\ng\nf 5 6 7\ng first\nf 1 3 4\n');
    expect(m.groups).toEqual([
      { name: 'first', first: 0, count: 6 },
      { name: 'default', first: 6, count: 3 },
    ]);
    expect(m.groupBounds('empty')).toBeNull();
    expect(m.groupBounds('second')).toBeNull();
  });

  test('groupBounds returns a copy', () => {
    const m = parseObj(TRI + 'f 1 2 3\n');
    m.groupBounds('default')!.min[0] = 99;
    expect(m.groupBounds('default')!.min[0]).toBe(0);
  });

  test('bounds cover drawn positions only', () => {
    const m = parseObj(TRI + 'v 100 100 100\nf 1 2 3\n');
    expect(m.bounds).toEqual({ min: [0, 0, 0], max: [1, 1, 0] });
  });
});

test.describe('parseObj: normals', () => {
  // Positions: 1 origin, 2 (2,0,0), 3 (0,2,0), 4 (0,0,1). Face 1 2 3 has area 2 facing +z,
  // face 1 4 2 has area 1 facing +y.
  const WEDGE = 'v 0 0 0\nv 2 0 0\nv 0 2 0\nv 0 0 1\n';

  test('missing normals are the area-weighted average of the faces sharing the position', () => {
    const m = parseObj(WEDGE + 'f 1 2 3\nf 1 4 2\n');
    const shared = [0, 1 / Math.sqrt(5), 2 / Math.sqrt(5)];
    expectVec(at(m, 0).n, shared); // position 1
    expectVec(at(m, 1).n, shared); // position 2
    expectVec(at(m, 2).n, [0, 0, 1]); // position 3, only in the +z face
    expectVec(at(m, 3).n, shared);
    expectVec(at(m, 4).n, [0, 1, 0]); // position 4, only in the +y face
    expectVec(at(m, 5).n, shared);
  });

  test('polygons weigh by their whole area', () => {
    // A 2x2 quad facing +z (area 4) and a unit triangle facing +y sharing positions 1 and 2.
    const m = parseObj('v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nv 0 0 2\nf 1 2 3 4\nf 1 5 2\n');
    const shared = [0, 2 / Math.sqrt(20), 4 / Math.sqrt(20)];
    expectVec(at(m, 0).n, shared);
    expectVec(at(m, 1).n, shared);
    expectVec(at(m, 2).n, [0, 0, 1]);
  });

  test('faces of different groups never smooth together (inner and outer hull)', () => {
    const m = parseObj(WEDGE + 'g outer\nf 1 2 3\ng inner\nf 1 3 2\n');
    for (let i = 0; i < 3; i++) expectVec(at(m, i).n, [0, 0, 1]);
    for (let i = 3; i < 6; i++) expectVec(at(m, i).n, [0, 0, -1]);
  });

  test('faces of different materials do not smooth together either', () => {
    const m = parseObj(WEDGE + 'usemtl a\nf 1 2 3\nusemtl b\nf 1 4 2\n');
    expectVec(at(m, 0).n, [0, 0, 1]);
    expectVec(at(m, 3).n, [0, 1, 0]);
  });

  test('normals that cancel out fall back to the face normal', () => {
    const m = parseObj(WEDGE + 'f 1 2 3\nf 1 3 2\n');
    for (let i = 0; i < 3; i++) expectVec(at(m, i).n, [0, 0, 1]);
    for (let i = 3; i < 6; i++) expectVec(at(m, i).n, [0, 0, -1]);
  });

  test('a degenerate face gets (0, 1, 0)', () => {
    const m = parseObj('v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\nf 1 1 1\n');
    for (let i = 0; i < 6; i++) expect(at(m, i).n).toEqual([0, 1, 0]);
  });

  test('faces with explicit normals still count toward their neighbours\u2019 smoothing', () => {
    const m = parseObj(WEDGE + 'vn 1 0 0\nf 1//1 2//1 3//1\nf 1 4 2\n');
    expectVec(at(m, 0).n, [1, 0, 0]);
    const shared = [0, 1 / Math.sqrt(5), 2 / Math.sqrt(5)];
    expectVec(at(m, 3).n, shared);
    expectVec(at(m, 4).n, [0, 1, 0]);
  });

  test('a zero-length vn falls back to the face normal', () => {
    const m = parseObj(TRI + 'vn 0 0 0\nf 1//1 2//1 3//1\n');
    for (let i = 0; i < 3; i++) expect(at(m, i).n).toEqual([0, 0, 1]);
  });

  test('large coordinates still give unit normals', () => {
    const m = parseObj('v 0 0 0\nv 3e38 0 0\nv 0 3e38 0\nvn 3e38 3e38 0\nf 1 2 3\nf 1//1 2//1 3//1\n');
    expectVec(at(m, 0).n, [0, 0, 1]);
    expectVec(at(m, 3).n, [Math.SQRT1_2, Math.SQRT1_2, 0]);
  });
});

test.describe('parseObj: indexed vertices', () => {
  test('the boat: corners share vertices, every vertex is drawn, every index is in range', () => {
    const m = parseObj(readFileSync('public/models/boat.obj', 'utf8'), 'boat.obj');
    const used = new Uint8Array(m.vertexCount);
    let outside = 0;
    for (const i of m.indices) {
      if (i >= m.vertexCount) outside++;
      used[i] = 1;
    }
    expect(outside).toBe(0);
    expect(used.every((u) => u === 1)).toBe(true);
    expect(m.vertexCount).toBeLessThan(m.indices.length / 2);
    expect(m.indices).toBeInstanceOf(Uint16Array);
  });

  test('the same position/uv/normal indices share a vertex, across groups too; other indices stay apart', () => {
    const m = parseObj(
      TRI + 'v 1 1 0\nvt 0 0\nvt 0 0\nvn 0 0 1\n' +
        'g a\nf 1/1/1 2/1/1 3/1/1\nf 2/1/1 4/1/1 3/1/1\n' + // 2 and 3 shared: 4 vertices
        'f 1/2/1 2/1/1 3/1/1\n' + // uv index 2, though equal in value: a new vertex for position 1
        'g b\nf 1/1/1 2/1/1 3/1/1\n', // another group, the same vertices (same given normal)
    );
    expect(m.vertexCount).toBe(4 + 1);
    expect(Array.from(m.indices)).toEqual([0, 1, 2, 1, 3, 2, 4, 1, 2, 0, 1, 2]);
    expect(m.groupBounds('b')).toEqual({ min: [0, 0, 0], max: [1, 1, 0] });
  });

  test('groups whose smoothed normals differ keep vertices of their own', () => {
    // A tent: each side alone smooths to its own normal at the ridge, so the ridge is made twice;
    // a copy of side b, in group c, smooths alike and shares b's vertices.
    const tent = 'v 0 0 0\nv 0 0 1\nv 1 1 0\nv 1 1 1\nv 2 0 0\nv 2 0 1\n';
    const m = parseObj(tent + 'g a\nf 1 2 4 3\ng b\nf 3 4 6 5\ng c\nf 3 4 6 5\n');
    expect(m.vertexCount).toBe(8);
    expect(Array.from(m.indices.slice(12))).toEqual(Array.from(m.indices.slice(6, 12)));
    expect(at(m, 5).p).toEqual(at(m, 6).p);
    expect(at(m, 5).n).not.toEqual(at(m, 6).n);
    expect(m.groupBounds('c')).toEqual({ min: [1, 0, 0], max: [2, 1, 1] });
  });

  test('corners whose normal comes from their face are not shared between faces', () => {
    // A zero-length vn stands for the face normal, which differs between these two faces.
    const m = parseObj(QUAD + 'v 0 0 1\nvn 0 0 0\nf 1//1 2//1 3//1\nf 1//1 5//1 2//1\n');
    expect(m.vertexCount).toBe(6);
    expect(at(m, 0).n).toEqual([0, 0, 1]);
    expect(at(m, 3).n).toEqual([0, 1, 0]);
  });

  test('16-bit indices up to 65 536 vertices, 32-bit beyond', () => {
    const strip = (n: number): string => {
      let text = 'vn 0 0 1\n';
      for (let i = 0; i < n; i++) text += `v ${i} ${i % 2} 0\n`;
      for (let i = 1; i + 2 <= n; i++) text += `f ${i}//1 ${i + 1}//1 ${i + 2}//1\n`;
      return text;
    };
    const small = parseObj(strip(65536));
    expect(small.vertexCount).toBe(65536);
    expect(small.indices).toBeInstanceOf(Uint16Array);
    const big = parseObj(strip(65537));
    expect(big.vertexCount).toBe(65537);
    expect(big.indices).toBeInstanceOf(Uint32Array);
    expect(big.indices[big.indices.length - 1]).toBe(65536);
  });
});

test.describe('parseObj: errors', () => {
  test('errors are ObjParseError, a WakefieldError of kind obj, with file, line and reason', () => {
    const err = parseError(
      'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n# the deck\n\nf 1 2 3\nf 1 2 9\n',
      12,
      'face index 9 is out of range (the file has 8 vertices so far)',
    );
    expect(err).toBeInstanceOf(WakefieldError);
    expect(err).toBeInstanceOf(Error);
    expect(err.kind).toBe('obj');
    expect(err.name).toBe('ObjParseError');
    expect(err.message).toBe('boat.obj:12: face index 9 is out of range (the file has 8 vertices so far)');
  });

  test('face index zero', () => {
    parseError(TRI + 'f 1 2 3\nf 1 0 2\n', 5, 'face index 0 is not valid (indices start at 1; negative ones count back from the last)');
    // In the first face, most likely a file that counts from 0 (as one of tinyobjloader's does).
    parseError(TRI + 'vt 0 0\nf 0/0 1/0 2/0\n', 5, 'face index 0 is not valid (indices start at 1; negative ones count back from the last); if the file counts from 0, every index must be one more');
    parseError(TRI + 'f 1 2 -0\n', 4, /^face index 0 is not valid/);
    parseError(TRI + 'vt 0 0\nf 1/0 2/1 3/1\n', 5, /^texture coordinate index 0 is not valid/);
    parseError(TRI + 'vn 0 0 1\nf 1//1 2//0 3//1\n', 5, /^normal index 0 is not valid/);
  });

  test('face index out of range: beyond the count so far', () => {
    parseError('v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n', 2, 'face index 2 is out of range (the file has 1 vertex so far)');
    parseError('f 1 2 3\n', 1, 'face index 1 is out of range (the file has 0 vertices so far)');
    parseError(TRI + 'f 1 2 99999999999999999999999\n', 4, 'face index 99999999999999999999999 is out of range (the file has 3 vertices so far)');
  });

  test('face index out of range: negative reaching before the first', () => {
    parseError(TRI + 'f -1 -2 -4\n', 4, 'face index -4 is out of range (the file has 3 vertices so far)');
  });

  test('texture coordinate and normal indices out of range', () => {
    parseError(TRI + 'vt 0 0\nf 1/1 2/2 3/1\n', 5, 'texture coordinate index 2 is out of range (the file has 1 texture coordinate so far)');
    parseError(TRI + 'f 1//1 2//1 3//1\n', 4, 'normal index 1 is out of range (the file has 0 normals so far)');
    parseError(TRI + 'vn 0 0 1\nvn 0 1 0\nf 1//-3 2//1 3//1\n', 6, 'normal index -3 is out of range (the file has 2 normals so far)');
  });

  test('a non-numeric coordinate, where a face uses it', () => {
    const REASONS: Record<string, string> = {
      'v 0 zero 0': 'the y coordinate of a vertex (v) is "zero", which is not a number',
      'v 1e 0 0': 'the x coordinate of a vertex (v) is "1e", which is not a number',
      'v 1,5 0 0': 'the x coordinate of a vertex (v) is "1,5", which is not a number',
      'v . 0 0': 'the x coordinate of a vertex (v) is ".", which is not a number',
      'v 0 0 -': 'the z coordinate of a vertex (v) is "-", which is not a number',
      'v 0 0 3.1+e2': 'the z coordinate of a vertex (v) is "3.1+e2", which is not a number',
    };
    for (const [line, reason] of Object.entries(REASONS)) parseError(`${TRI}${line}\nf 1 2 4\n`, 4, `${reason}, and the face on line 5 uses it`);
    parseError(TRI + 'vt 0.5 1..5\nf 1/1 2 3\n', 4, 'the v coordinate of a texture coordinate (vt) is "1..5", which is not a number, and the face on line 5 uses it');
    // Unused, it is no error (assimp's number_formats.obj holds "3.1+e2" in vertices no face uses).
    expect(parseObj(TRI + 'v 0 0 3.1+e2\nvt 0x1\nf 1 2 3\n').indices.length).toBe(3);
    // A normal that is no number gives no direction: its corners take the face's.
    const m = parseObj(TRI + 'vn 0 0 0x1\nf 1//1 2//1 3//1\n');
    expect(at(m, 0).n).toEqual([0, 0, 1]);
  });

  test('a missing coordinate', () => {
    parseError('v 0 0\n', 1, 'a vertex (v) needs 3 coordinates (x y z), but this one has 2');
    parseError('\nvt\n', 2, 'a texture coordinate (vt) needs 1 coordinate (u), but this one has 0');
    parseError('vn 0 1 # z\n', 1, 'a normal (vn) needs 3 coordinates (x y z), but this one has 2');
    // A broken value as some Windows programs wrote it: its '#' starts a comment, and what is
    // left is no position where a face uses it, and no direction for a normal.
    parseError(TRI + 'v 0 -1.#IND 0\nf 1 2 4\n', 4, 'a vertex (v) needs 3 coordinates (x y z), but this one has 2; the "#" right after "-1." starts a comment (a number written like 1.#QNAN or 1.#INF is not one), and the face on line 5 uses it');
    const m = parseObj(TRI + 'vn 1.#QNAN 0 0\nvn -1.#IND -1.#IND -1.#IND\nf 1//1 2//2 3//1\n');
    for (let i = 0; i < 3; i++) expect(at(m, i).n).toEqual([0, 0, 1]);
    // Cut in its last coordinate, the statement has its numbers, but that "1." is no number.
    parseError(TRI + 'v 0 1 1.#QNAN\nf 1 2 4\n', 4, 'the z coordinate of a vertex (v) is "1." followed by "#", which starts a comment (a number written like 1.#QNAN or 1.#INF is not one), and the face on line 5 uses it');
    parseError(TRI + 'vt 1.#INF 0\nf 1/1 2 3\n', 4, /^the u coordinate of a texture coordinate \(vt\) is "1\." followed by "#"/);
    const last = parseObj(TRI + 'vn 0 0 -1.#IND\nf 1//1 2//1 3//1\n');
    expect(at(last, 0).n).toEqual([0, 0, 1]);
    // A comment touching an ordinary number is a comment, and a cut past the kept values is ignored.
    expect(positions(parseObj('v 0 0 0#c\nv 1 0 0 1.#IND\nv 0 1 0\nf 1 2 3\n'))).toEqual([[0, 0, 0], [1, 0, 0], [0, 1, 0]]);
  });

  test('NaN and infinite numbers, including overflow: refused where a face uses them, naming both lines', () => {
    const used = (line: string) => `${TRI}${line}\nf 1 2 4\n`;
    parseError(used('v NaN 0 0'), 4, 'the x coordinate of a vertex (v) is "NaN", which is not a finite number, and the face on line 5 uses it');
    parseError(used('v 0 -inf 0'), 4, 'the y coordinate of a vertex (v) is "-inf", which is not a finite number, and the face on line 5 uses it');
    parseError(used('v 1e999 0 0'), 4, 'the x coordinate of a vertex (v) is "1e999", which is too large (it overflows to infinity), and the face on line 5 uses it');
    // Finite as a double but not as the 32-bit float the GPU gets.
    parseError(TRI + 'vt 0 1e39\nf 1/1 2 3\n', 4, /"1e39", which is too large \(it overflows to infinity\), and the face on line 5 uses it$/);
    parseError(TRI + 'v 1.7976931348623157e+308 0 inf\nf 1 2 3\nf -1 1 2\n', 4, /x coordinate .* and the face on line 6 uses it$/);
  });

  test('a value that is not finite where no face uses it is no error (a file may hold one where nothing is drawn from it)', () => {
    const m = parseObj(TRI + 'v 1.7976931348623157e+308 -1e+308 NaN\nvt inf 0\nvt 0.5 0.5\nf 1/2 2/2 3/2\n');
    expect(positions(m)).toEqual([[0, 0, 0], [1, 0, 0], [0, 1, 0]]);
    expect(m.bounds).toEqual({ min: [0, 0, 0], max: [1, 1, 0] });
  });

  test('a normal that is not finite gives no direction: its corners take their face\u2019s, as a zero-length one', () => {
    const m = parseObj(TRI + 'vn nan nan nan\nvn 0 0 1e39\nf 1//1 2//2 3//1\n');
    for (let i = 0; i < 3; i++) expect(at(m, i).n).toEqual([0, 0, 1]);
  });

  test('a face with fewer than 3 vertices', () => {
    parseError(TRI + 'f 1 2\n', 4, 'a face needs at least 3 vertices, but this one has 2');
    parseError(TRI + 'f\n', 4, 'a face needs at least 3 vertices, but this one has 0');
    parseError(TRI + 'f 1 # 2 3\n', 4, 'a face needs at least 3 vertices, but this one has 1');
  });

  test('malformed index tokens', () => {
    for (const tok of ['a/b', '1/2/3/4', '/', '//', '/1', '//1', '1x', '1.5', '1/-', '1//-', '1/2/3/', '1///', '+', '1\\2']) {
      parseError(
        TRI + `vt 0 0\nvn 0 0 1\nf 1 2 ${tok}\n`,
        6,
        `the face vertex ${JSON.stringify(tok)} is malformed (expected v, v/vt, v//vn or v/vt/vn, each a whole number)`,
      );
    }
  });

  test('long tokens are shortened in messages', () => {
    const err = parseError(`v ${'9'.repeat(50)}x 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n`, 1, /which is not a number, and the face on line 4 uses it$/);
    expect(err.reason).toContain(`"${'9'.repeat(40)}…"`);
  });

  test('a file with no faces', () => {
    parseError('', 1, 'the file has no faces (f statements), so there is nothing to draw');
    parseError(TRI, 3, /^the file has no faces/);
    parseError('# only a comment\n\n# and another', 3, /^the file has no faces/);
    parseError('\uFEFF', 1, /^the file has no faces/);
  });

  test('the first error in the file wins', () => {
    parseError('v 0 0 0\nv x 0 0\nf 1 2 0\n', 2, /x coordinate/);
  });
});

test.describe('parseObj: a large file', () => {
  // Its speed is measured by the benchmark (npm run bench), never asserted in a test.
  test('a 100k-line file parses whole, into one group per g statement', () => {
    const lines: string[] = [];
    const side = 150;
    for (let j = 0; j < side; j++) {
      for (let i = 0; i < side; i++) lines.push(`v ${i * 0.01} ${Math.sin(i * 0.1) * 0.3} ${j * 0.01}`);
    }
    for (let j = 0; j < side; j++) {
      for (let i = 0; i < side; i++) lines.push(`vt ${i / side} ${j / side}`);
    }
    let g = 0;
    while (lines.length < 100_000) {
      const i = g % (side - 1);
      const j = Math.floor(g / (side - 1)) % (side - 1);
      const a = j * side + i + 1;
      if (g % 5000 === 0) lines.push(`g part${g / 5000}`);
      lines.push(`f ${a}/${a} ${a + 1}/${a + 1} ${a + side + 1}/${a + side + 1} ${a + side}/${a + side}`);
      g++;
    }
    const text = lines.join('\n');
    const m = parseObj(text);
    expect(m.indices.length).toBe(g * 6);
    expect(m.groups.length).toBe(Math.ceil(g / 5000));
    expect(m.groups.reduce((n, gr) => n + gr.count, 0)).toBe(m.indices.length);
  });
});

test.describe('loadObj', () => {
  const OBJ = TRI + 'f 1 2 3\n';
  const fakeFetch =
    (make: (url: string) => Response | Promise<Response>): typeof fetch =>
    async (input) =>
      make(String(input));

  test('loads and parses, naming the file after the last path segment', async () => {
    let asked = '';
    const mesh = await loadObj(
      'models/boat.obj?v=3#top',
      fakeFetch((url) => {
        asked = url;
        return new Response(OBJ, { headers: { 'content-type': 'text/plain' } });
      }),
    );
    expect(asked).toBe('models/boat.obj?v=3#top');
    expect(mesh.name).toBe('boat.obj');
    expect(mesh.vertexCount).toBe(3);
  });

  test('HTTP 404 is a LoadError naming status and statusText', async () => {
    const url = 'https://example.test/models/missing.obj';
    const notFound = fakeFetch(() => new Response('nope', { status: 404, statusText: 'Not Found' }));
    const err = await loadObj(url, notFound).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(LoadError);
    expect((err as LoadError).url).toBe(url);
    expect((err as LoadError).kind).toBe('load');
    expect((err as LoadError).message).toBe(`Could not fetch the model at ${url}: the server answered HTTP 404 Not Found.`);
  });

  test('a network failure is a LoadError with the reason', async () => {
    const err = await loadObj(
      'boat.obj',
      fakeFetch(() => {
        throw new TypeError('Failed to fetch');
      }),
    ).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(LoadError);
    expect((err as LoadError).message).toBe('Could not fetch the model at boat.obj: Failed to fetch');
  });

  test('an HTML page is a LoadError, detected by body or by content type', async () => {
    const page = '\n  <!doctype html><html><body>index</body></html>';
    const byBody = await loadObj('boat.obj', fakeFetch(() => new Response(page))).catch((e: unknown) => e);
    expect(byBody).toBeInstanceOf(LoadError);
    expect((byBody as LoadError).message).toMatch(/^The model at boat\.obj is not an OBJ file \(got an HTML page\)/);
    const byType = await loadObj(
      'boat.obj',
      fakeFetch(() => new Response(OBJ, { headers: { 'Content-Type': 'text/html; charset=utf-8' } })),
    ).catch((e: unknown) => e);
    expect(byType).toBeInstanceOf(LoadError);
    expect((byType as LoadError).message).toContain('is not an OBJ file (got an HTML page)');
  });

  test('UTF-16 text, either byte order, with a byte-order mark or without, reads as UTF-8 does', async () => {
    // Decimals, as in real files: read as UTF-8, `1.5` in UTF-16 is the tokens 1 . 5.
    const text = 'v 0 0 0\n# h\u00fclle\nv 1.5 0 0\nv 0 1 0\nf 1 2 3\n';
    const le = new Uint8Array(2 * text.length);
    for (let i = 0; i < text.length; i++) {
      le[2 * i] = text.charCodeAt(i) & 0xff;
      le[2 * i + 1] = text.charCodeAt(i) >> 8;
    }
    const be = le.map((_, i) => le[i ^ 1]);
    const cat = (...parts: number[][]) => new Uint8Array(parts.flat());
    const bodies: [string, Uint8Array<ArrayBuffer>][] = [
      ['UTF-16LE with BOM', cat([0xff, 0xfe], [...le])],
      ['UTF-16BE with BOM', cat([0xfe, 0xff], [...be])],
      ['UTF-16LE without BOM', le],
      ['UTF-16BE without BOM', be],
      ['UTF-8 with BOM', cat([0xef, 0xbb, 0xbf], [...new TextEncoder().encode(text)])],
    ];
    for (const [what, body] of bodies) {
      const mesh = await loadObj('hull.obj', fakeFetch(() => new Response(body))).catch((e: unknown) => e);
      expect(mesh, what).not.toBeInstanceOf(Error);
      expect((mesh as ObjMesh).indices.length, what).toBe(3);
      expect(at(mesh as ObjMesh, 1).p, what).toEqual([1.5, 0, 0]);
    }
  });

  test('a UTF-16 file with an error names the right line', async () => {
    const text = TRI + 'f 1 2 7\n';
    const body = new Uint8Array(2 + 2 * text.length);
    body.set([0xff, 0xfe]);
    for (let i = 0; i < text.length; i++) body[2 + 2 * i] = text.charCodeAt(i);
    const err = await loadObj('hull.obj', fakeFetch(() => new Response(body))).catch((e: unknown) => e);
    expect((err as ObjParseError).message).toBe('hull.obj:4: face index 7 is out of range (the file has 3 vertices so far)');
  });

  test('UTF-32 text is refused, naming the encoding', async () => {
    const body = new Uint8Array([0xff, 0xfe, 0, 0, 0x76, 0, 0, 0]);
    const err = await loadObj('hull.obj', fakeFetch(() => new Response(body))).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(LoadError);
    expect((err as LoadError).message).toBe('The model at hull.obj is UTF-32 text, which is not read; save it as UTF-8.');
  });

  /** A body that sends `pieces` (byte counts of OBJ text), `gapMs` apart, then ends or stalls. */
  const streamed = (pieces: number[], gapMs: number, end = true): ReadableStream<Uint8Array> => {
    const text = new TextEncoder().encode(OBJ + '#'.repeat(pieces.reduce((a, b) => a + b, 0)));
    let sent = 0;
    let k = 0;
    return new ReadableStream({
      async pull(c) {
        if (k === pieces.length) {
          if (end) c.close();
          else await new Promise(() => undefined); // never another byte
          return;
        }
        if (k > 0) await new Promise((r) => setTimeout(r, gapMs));
        const n = k === pieces.length - 1 ? text.length - sent : pieces[k];
        c.enqueue(text.slice(sent, sent + n));
        sent += n;
        k++;
      },
    });
  };

  test('a server that never answers: a LoadError naming the URL and the time, and the request aborted', async () => {
    expect(LOAD_TIMEOUT_MS).toBe(30_000);
    let signal: AbortSignal | undefined;
    const never: typeof fetch = (_input, init) => {
      signal = init?.signal ?? undefined;
      return new Promise<Response>(() => undefined); // ignores the signal, too
    };
    const t0 = performance.now();
    const err = await loadObj('https://example.test/slow.obj', { fetch: never, timeoutMs: 100 }).catch((e: unknown) => e);
    expect(performance.now() - t0).toBeLessThan(2000);
    expect(err).toBeInstanceOf(LoadError);
    expect((err as LoadError).url).toBe('https://example.test/slow.obj');
    expect((err as LoadError).message).toBe('The model at https://example.test/slow.obj did not arrive within 0.1 s.');
    expect(signal?.aborted).toBe(true);
  });

  test('a download that stalls part-way times out too, saying how much came', async () => {
    const stalls = fakeFetch(() => new Response(streamed([5000], 0, false)));
    const err = await loadObj('slow.obj', { fetch: stalls, timeoutMs: 100 }).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(LoadError);
    expect((err as LoadError).message).toBe('The model at slow.obj stopped arriving: nothing came for 0.1 s (5 KB so far).');
  });

  test('a slow download that keeps coming is not cut off; progress is told per piece, then done', async () => {
    const calls: LoadProgress[] = [];
    const pieces = [1000, 1000, 1000, 1000];
    const size = OBJ.length + 4000;
    const mesh = await loadObj('boat.obj', {
      fetch: fakeFetch(() => new Response(streamed(pieces, 60), { headers: { 'content-length': String(size) } })),
      timeoutMs: 150, // less than the whole download takes (3 gaps of 60 ms and more)
      onProgress: (p) => calls.push(p),
    });
    expect(mesh.indices.length).toBe(3);
    expect(calls.map((c) => [c.loadedBytes, c.totalBytes, c.parsing, c.done])).toEqual([
      [0, null, false, false],
      [1000, size, false, false],
      [2000, size, false, false],
      [3000, size, false, false],
      [size, size, false, false],
      [size, size, true, false], // downloaded: now the parse
      [size, size, true, true],
    ]);
    expect(calls[calls.length - 1].elapsedMs).toBeGreaterThanOrEqual(150);
  });

  test('progress ends with done after a failure too; no total without a Content-Length', async () => {
    const calls: LoadProgress[] = [];
    await loadObj('gone.obj', { fetch: fakeFetch(() => new Response('x', { status: 404 })), onProgress: (p) => calls.push(p) }).catch(() => undefined);
    expect(calls.map((c) => c.done)).toEqual([false, true]);
    calls.length = 0;
    await loadObj('boat.obj', { fetch: fakeFetch(() => new Response(streamed([10], 0))), onProgress: (p) => calls.push(p) });
    expect(calls.every((c) => c.totalBytes === null)).toBe(true);
  });

  test('timeoutMs must be a positive number', async () => {
    for (const timeoutMs of [0, -1, NaN]) {
      const err = await loadObj('boat.obj', { fetch: fakeFetch(() => new Response(OBJ)), timeoutMs }).catch((e: unknown) => e);
      expect(err, String(timeoutMs)).toBeInstanceOf(RangeError);
    }
    expect((await loadObj('boat.obj', { fetch: fakeFetch(() => new Response(OBJ)), timeoutMs: Infinity })).indices.length).toBe(3);
  });

  test('progressNotice: nothing for a quick load; past the delay, how far in MB; cleared at the end', async () => {
    const seen: (string | null)[] = [];
    const at = (loadedBytes: number, elapsedMs: number, done = false, parsing = false): LoadProgress => ({ loadedBytes, totalBytes: 50e6, elapsedMs, parsing, done });
    const quick = progressNotice((m) => seen.push(m), 30);
    quick(at(0, 0));
    quick(at(1e6, 10));
    quick(at(1e6, 12, true));
    await new Promise((r) => setTimeout(r, 60));
    expect(seen).toEqual([]);

    const slow = progressNotice((m) => seen.push(m), 30);
    slow(at(0, 0));
    await new Promise((r) => setTimeout(r, 60)); // stalled: the delay passes with no piece
    slow(at(12.34e6, 70));
    slow(at(12.35e6, 71)); // the same words: not said again
    slow(at(50e6, 90));
    slow(at(50e6, 91, false, true)); // downloaded: the parse is told too
    slow(at(50e6, 95, true));
    expect(seen).toEqual([
      'Loading the boat model… 0 KB of 50 MB',
      'Loading the boat model… 12.3 MB of 50 MB',
      'Loading the boat model… 50 MB of 50 MB',
      'Reading the boat model (50 MB)…',
      null,
    ]);
    expect([formatBytes(860_000), formatBytes(99_999), formatBytes(1_260_000)]).toEqual(['0.9 MB', '100 KB', '1.3 MB']);
  });

  test('an ObjParseError passes through, naming the file', async () => {
    const bad = fakeFetch(() => new Response('v 0 0 0\nf 1 2 3\n'));
    const err = await loadObj('/a/b/hull.obj', bad).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(ObjParseError);
    expect((err as ObjParseError).message).toBe('hull.obj:2: face index 2 is out of range (the file has 1 vertex so far)');
  });
});
