import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { parseObj } from '../../src/model/obj.ts';
import { indexVertices } from '../../src/model/index-mesh.ts';

test('indexing the boat shares its vertices and draws exactly the same triangles', () => {
  const mesh = parseObj(readFileSync('public/models/boat.obj', 'utf8'), 'boat.obj');
  const { vertices, indices } = indexVertices(mesh.vertices);
  expect(indices.length).toBe(mesh.vertexCount);
  const distinct = vertices.length / 8;
  console.log(`boat: ${mesh.vertexCount} triangle corners, ${distinct} distinct vertices`);
  expect(distinct).toBeLessThan(mesh.vertexCount / 2);
  // Every corner, looked up through its index, is the original vertex bit for bit.
  let differing = 0;
  for (let v = 0; v < mesh.vertexCount; v++) {
    for (let k = 0; k < 8; k++) if (!Object.is(vertices[indices[v] * 8 + k], mesh.vertices[v * 8 + k])) differing++;
  }
  expect(differing).toBe(0);
});

test('vertices that differ in any attribute stay apart; identical ones merge', () => {
  const base = [0, 0, 0, 0, 1, 0, 0, 0];
  const other = [0, 0, 0, 0, 1, 0, 0, 1e-7]; // uv differs by a hair
  const v = new Float32Array([...base, ...other, ...base, ...base, ...other, ...other]);
  const { vertices, indices } = indexVertices(v);
  expect(vertices.length / 8).toBe(2);
  expect(Array.from(indices)).toEqual([0, 1, 0, 0, 1, 1]);
  expect(indices).toBeInstanceOf(Uint16Array);
});
