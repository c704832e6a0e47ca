/**
 * The OBJ writer. v / vt / vn lines are deduplicated by their printed text; each group's new
 * lines are written right after its `g` line, and indices are global, as OBJ requires. A face
 * corner that rounding merges into an earlier one of the same face is left out, and a face left
 * with fewer than three corners is dropped (and counted).
 */

/** x with d decimals, trailing zeros and a bare point removed, and no negative zero. */
export function fmt(x, d) {
  let s = x.toFixed(d);
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  if (s === '-0') s = '0';
  return s;
}

/**
 * The OBJ text of `groups` ([{ name, meshes }], in file order) after the `header` lines, and the
 * number of faces dropped.
 */
export function writeObj(groups, header) {
  const out = [...header];
  const maps = { v: new Map(), vt: new Map(), vn: new Map() };
  const index = (kind, text, pending) => {
    const map = maps[kind];
    let i = map.get(text);
    if (i === undefined) {
      i = map.size + 1;
      map.set(text, i);
      pending.push(`${kind} ${text}`);
    }
    return i;
  };
  let dropped = 0;
  for (const { name, meshes } of groups) {
    const vl = [];
    const tl = [];
    const nl = [];
    const fl = [];
    for (const m of meshes) {
      for (const f of m.F) {
        const corners = [];
        const seen = new Set();
        for (const i of f) {
          const p = m.P[i];
          const t = m.T[i];
          const n = m.N[i];
          const vi = index('v', `${fmt(p[0], 4)} ${fmt(p[1], 4)} ${fmt(p[2], 4)}`, vl);
          if (seen.has(vi)) continue; // collapsed by rounding
          seen.add(vi);
          const ti = index('vt', `${fmt(t[0], 4)} ${fmt(t[1], 4)}`, tl);
          const ni = index('vn', `${fmt(n[0], 3)} ${fmt(n[1], 3)} ${fmt(n[2], 3)}`, nl);
          corners.push(`${vi}/${ti}/${ni}`);
        }
        if (corners.length < 3) {
          dropped++;
          continue;
        }
        fl.push(`f ${corners.join(' ')}`);
      }
    }
    out.push(`g ${name}`, ...vl, ...tl, ...nl, ...fl);
  }
  return { text: out.join('\n') + '\n', dropped };
}
