import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { parseObj } from '../../src/model/obj.ts';
import { findParts, missingPartsNotice, partOf, PART, PARTS } from '../../src/model/parts.ts';
import { sheerPlane } from '../../src/model/sheer-plane.ts';
import { blenderStyle, noParts } from '../boat-variants.ts';

const BOAT = readFileSync('public/models/boat.obj', 'utf8');


test.describe('boat parts', () => {
  test('names are matched case-insensitively and through exporters\u2019 suffixes', () => {
    const cases: [string, string | null][] = [
      ['outer_hull', PART.outerHull],
      ['OUTER_HULL', PART.outerHull],
      ['Outer Hull', PART.outerHull],
      ['OuterHull', PART.outerHull],
      ['outerhull', PART.outerHull],
      ['outer_hull.003', PART.outerHull],
      ['Outer-Hull_Mesh.012', PART.outerHull],
      ['Motor', PART.motor],
      ['Motor.001', PART.motor],
      ['Motor_Cube.002', PART.motor],
      ['motor001', PART.motor],
      ['Tiller_Motor.001', PART.tiller], // a duplicate of the motor, renamed: the object's name counts
      ['Clip', PART.clipPlane],
      ['Clip_Plane.001', PART.clipPlane],
      ['ClipPlane', PART.clipPlane],
      ['propeller', PART.propeller],
      ['Inner_Hull', PART.innerHull],
      ['Trim', PART.trim],
      ['trimaran', null],
      ['Boat_Motor', null],
      ['hull', null],
      ['Metal', null],
      ['default', null],
      ['', null],
      ['...', null],
    ];
    for (const [name, part] of cases) expect(partOf(name), name).toBe(part);
  });

  test('the boat has every part; its hull is the outer hull', () => {
    const mesh = parseObj(BOAT, 'boat.obj');
    const parts = findParts(mesh);
    expect(parts.missing).toEqual([]);
    expect(parts.ofGroup).toEqual(mesh.groups.map((g) => g.name));
    expect(parts.hullGroups.map((i) => mesh.groups[i].name)).toEqual([PART.outerHull]);
    expect(parts.bounds(PART.outerHull)).toEqual(mesh.groupBounds('outer_hull'));
    expect(parts.hullBounds).toEqual(mesh.groupBounds('outer_hull'));
    expect(missingPartsNotice(mesh.name, parts)).toBeNull();
  });

  test('a Blender-style export of the boat has every part, with the same bounds', () => {
    const plain = parseObj(BOAT, 'boat.obj');
    const mesh = parseObj(blenderStyle(BOAT), 'boat-blender.obj');
    expect(mesh.groups.map((g) => `${g.name}/${g.material}`)).toEqual([
      'Outer_Hull.001/Paint',
      'InnerHull.003/Varnish',
      'Trim_Cube.002/Varnish',
      'Motor.001/Metal',
      'Tiller_Cylinder.004/Metal',
      'Propeller.001/Metal',
      'Clip_Plane.001/Metal',
    ]);
    const parts = findParts(mesh);
    expect(parts.missing).toEqual([]);
    for (const part of PARTS) expect(parts.bounds(part), part).toEqual(plain.groupBounds(part));
    // The same triangles in the same order: the renderer draws the same picture.
    expect(Array.from(mesh.indices)).toEqual(Array.from(plain.indices));
    expect(mesh.vertices).toEqual(plain.vertices);
  });

  test('a model with no parts: every part is missing, and the notice names them', () => {
    const mesh = parseObj(noParts(BOAT), 'hull.obj');
    const parts = findParts(mesh);
    expect(parts.missing).toEqual(PARTS);
    expect(parts.ofGroup.every((p) => p === null)).toBe(true);
    expect(parts.bounds(PART.outerHull)).toBeNull();
    // The largest group in plan stands for the hull: the first, the outer hull renamed.
    expect(parts.hullGroups.map((i) => mesh.groups[i].name)).toEqual(['Object_0']);
    // So the water feels the hull, not the motor reaching deeper and further aft.
    expect(parts.hullBounds).toEqual(parseObj(BOAT).groupBounds('outer_hull'));
    const notice = missingPartsNotice(mesh.name, parts)!;
    expect(notice).toContain('hull.obj');
    for (const part of PARTS) expect(notice).toContain(part);
    expect(notice).toContain('one rigid hull');
  });

  test('a model lacking some parts: the notice names those only', () => {
    const mesh = parseObj('v 0 0 0\nv 1 0 0\nv 0 1 0\no Outer_Hull\nf 1 2 3\no Motor.001\nf 1 2 3\n', 'two.obj');
    const parts = findParts(mesh);
    expect(parts.missing).toEqual([PART.innerHull, PART.trim, PART.tiller, PART.propeller, PART.clipPlane]);
    expect(missingPartsNotice(mesh.name, parts)).toBe(
      "The model two.obj lacks the parts inner_hull, trim, tiller, propeller, clip_plane (no group is named so); a clip plane was made from the hull's outline.",
    );
  });

  test('bounds(part) covers every group recognised as that part', () => {
    const mesh = parseObj('v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\no motor\nf 1 2 3\no Motor.001\nf 2 3 4\n');
    expect(findParts(mesh).bounds(PART.motor)).toEqual({ min: [0, 0, 0], max: [5, 5, 5] });
  });
});

test.describe('a clip plane made from the sheer', () => {
  test('for the boat, it spans the same opening as the model\u2019s own clip plane, facing up', () => {
    const mesh = parseObj(BOAT, 'boat.obj');
    const parts = findParts(mesh);
    const plane = sheerPlane(mesh, parts.hullGroups)!;
    expect(plane).not.toBeNull();
    const n = plane.vertices.length / 8;
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < n; i++) {
      for (let k = 0; k < 3; k++) {
        min[k] = Math.min(min[k], plane.vertices[8 * i + k]);
        max[k] = Math.max(max[k], plane.vertices[8 * i + k]);
      }
      expect(Array.from(plane.vertices.subarray(8 * i + 3, 8 * i + 6))).toEqual([0, 1, 0]);
    }
    const own = mesh.groupBounds('clip_plane')!;
    const hull = mesh.groupBounds('outer_hull')!;
    console.log(`made: x ${min[0].toFixed(3)}..${max[0].toFixed(3)} y ${min[1].toFixed(3)}..${max[1].toFixed(3)} z ${min[2].toFixed(3)}..${max[2].toFixed(3)}; ${n} vertices`);
    // Its outline is the sheer: as wide and long as the model's own plane (which sits 2 cm
    // inside the rail) give or take the rail, and never outside the hull.
    for (const k of [0, 2]) {
      expect(min[k]).toBeGreaterThanOrEqual(hull.min[k] - 1e-6);
      expect(max[k]).toBeLessThanOrEqual(hull.max[k] + 1e-6);
      expect(Math.abs(min[k] - own.min[k])).toBeLessThan(0.05);
      expect(Math.abs(max[k] - own.max[k])).toBeLessThan(0.05);
    }
    // At the sheer's heights: from its lowest (the transom) to the stem head.
    expect(min[1]).toBeCloseTo(own.min[1], 1);
    expect(max[1]).toBeCloseTo(hull.max[1], 2);
    // Every triangle faces up, and together they cover the opening's area.
    let area = 0;
    for (let t = 0; t < plane.indices.length; t += 3) {
      const [a, b, c] = [0, 1, 2].map((j) => 8 * plane.indices[t + j]);
      const ux = plane.vertices[b] - plane.vertices[a];
      const uz = plane.vertices[b + 2] - plane.vertices[a + 2];
      const vx = plane.vertices[c] - plane.vertices[a];
      const vz = plane.vertices[c + 2] - plane.vertices[a + 2];
      const up = uz * vx - ux * vz; // y of u × v
      expect(up).toBeGreaterThanOrEqual(0);
      area += up / 2;
    }
    let ownArea = 0;
    const clip = mesh.groups.find((g) => g.name === 'clip_plane')!;
    for (let t = clip.first; t < clip.first + clip.count; t += 3) {
      const [a, b, c] = [0, 1, 2].map((j) => 8 * mesh.indices[t + j]);
      const v = mesh.vertices;
      ownArea += Math.abs((v[b + 2] - v[a + 2]) * (v[c] - v[a]) - (v[b] - v[a]) * (v[c + 2] - v[a + 2])) / 2;
    }
    console.log(`plan area: made ${area.toFixed(3)} m², the model's own ${ownArea.toFixed(3)} m²`);
    expect(area).toBeGreaterThan(ownArea);
    expect(area).toBeLessThan(ownArea * 1.1);
  });

  test('a hull of fewer than three points in plan gets none', () => {
    const mesh = parseObj('v 0 0 0\nv 0 1 0\nv 0 2 0\nf 1 2 3\n');
    expect(sheerPlane(mesh, [0])).toBeNull();
  });
});
