// OBJ texts for the reader's scale tests (unit and browser): made here, never committed.

/** `n` one-face groups (`kw` lines, distinct names) on three shared vertices, or the same faces in one group. */
export function manyGroups(n: number, oneGroup: boolean, kw: 'g' | 'o' = 'g'): string {
  const out = ['v 0 0 0', 'v 1 0 0', 'v 0 1 0'];
  for (let i = 0; i < n; i++) {
    if (!oneGroup || i === 0) out.push(`${kw} part${i}`);
    out.push('f 1 2 3');
  }
  return out.join('\n') + '\n';
}

/**
 * A boat-sized grid (8 m long, 3 m wide, a shallow dish whose keel is 0.4 m down) of quads,
 * each vertex with `v`, `vt` and `vn`, of at least `bytes` characters. `parts` names the grid
 * `outer_hull` and adds a small `clip_plane`, so the page needs no clip plane of its own.
 */
export function gridObj(bytes: number, parts = false): string {
  // About 80 characters per vertex (v, vt, vn) and as many per quad.
  const cells = Math.ceil(Math.sqrt(bytes / 160));
  const nx = Math.max(2, Math.round(cells * 0.6));
  const nz = Math.max(2, Math.ceil(bytes / 160 / nx));
  const lines: string[] = [];
  for (let j = 0; j <= nz; j++) {
    for (let i = 0; i <= nx; i++) {
      const u = i / nx;
      const w = j / nz;
      const x = (u - 0.5) * 3;
      const z = (w - 0.5) * 8;
      const y = -0.4 + 0.4 * (4 * (u - 0.5) ** 2);
      lines.push(`v ${x.toFixed(6)} ${y.toFixed(6)} ${z.toFixed(6)}`, `vt ${u.toFixed(6)} ${w.toFixed(6)}`, `vn ${(-0.5 * (u - 0.5)).toFixed(6)} 0.970000 0.000000`);
    }
  }
  if (parts) lines.push('g outer_hull');
  const at = (i: number, j: number) => j * (nx + 1) + i + 1;
  for (let j = 0; j < nz; j++) {
    for (let i = 0; i < nx; i++) {
      const c = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
      lines.push(`f ${c.map((k) => `${k}/${k}/${k}`).join(' ')}`);
    }
  }
  if (parts) lines.push('g clip_plane', 'v -1 0 -3', 'v 1 0 -3', 'v 1 0 3', 'v -1 0 3', 'f -4 -3 -2 -1');
  return lines.join('\n') + '\n';
}
