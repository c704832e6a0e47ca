import { test, expect } from '@playwright/test';
import { parseObj, type ObjMesh } from '../../src/model/obj.ts';
import { gridObj, manyGroups } from '../obj-scale.ts';

// The reader's time is linear in the file's size whatever the file holds: many groups, objects
// and materials cost about what the same faces in one group cost. Each case is timed against
// that one-group file, best of a few runs after a warm-up, interleaved, so a busy machine slows
// both alike; the bounds are ratios, plus one absolute bound for the largest case.

/** The fastest of `runs` parses of each text, interleaved, after one warm-up parse of each. */
function bestTimes(texts: string[], runs = 5): number[] {
  for (const t of texts) parseObj(t);
  const best = texts.map(() => Infinity);
  for (let r = 0; r < runs; r++) {
    texts.forEach((t, i) => {
      const t0 = performance.now();
      parseObj(t);
      best[i] = Math.min(best[i], performance.now() - t0);
    });
  }
  return best;
}

function ratio(label: string, [many, one]: number[]): number {
  console.log(`${label}: ${many.toFixed(0)} ms against ${one.toFixed(0)} ms in one group (${(many / one).toFixed(2)}×)`);
  return many / one;
}

test.describe('reading at scale', () => {
  test.describe.configure({ timeout: 300_000 });

  // One-face groups share their vertices with the earlier groups (the same indices and normal),
  // so what is written is what one group writes, and the rest is a name and a range each:
  // 1.7–2.2× one group on a quiet machine, up to 3.3× beside the browser tests (the many-group
  // side suffers more from a neighbour's load: its name table is bigger than the caches).
  // Objects and material switches have more per range (an o line takes the rest of its line; a
  // usemtl splits a group in two ranges): 2.7× and 3.5× quiet, 3.9× loaded. The aim, 3× for the
  // groups, is a speed figure and lives in `npm run bench` (its model part, on a quiet machine);
  // these bounds catch a return of the quadratic cost, which was 200× at 100 000 groups.
  const GROUPS_RATIO = 5;
  const GAP_RATIO = 6;

  test('300 000 one-face groups read in at most 2 s', () => {
    const [ms] = bestTimes([manyGroups(300_000, false)]);
    console.log(`300 000 groups: ${ms.toFixed(0)} ms`);
    expect(ms).toBeLessThanOrEqual(2000);
  });

  for (const n of [30_000, 100_000, 300_000]) {
    test(`${n} one-face groups: at most ${GROUPS_RATIO}× the same faces in one group`, () => {
      const many = manyGroups(n, false);
      const one = manyGroups(n, true);
      const mesh = parseObj(many);
      expect(mesh.groups.length).toBe(n);
      expect(mesh.groups[n - 1]).toEqual({ name: `part${n - 1}`, first: 3 * (n - 1), count: 3 });
      expect(mesh.groupBounds(`part${n >> 1}`)).toEqual({ min: [0, 0, 0], max: [1, 1, 0] });
      const times = bestTimes([many, one]);
      expect(ratio(`${n} groups`, times)).toBeLessThanOrEqual(GROUPS_RATIO);
    });
  }

  test(`300 000 one-face objects (o): at most ${GAP_RATIO}× one group`, () => {
    const times = bestTimes([manyGroups(300_000, false, 'o'), manyGroups(300_000, true, 'o')]);
    expect(ratio('300 000 objects', times)).toBeLessThanOrEqual(GAP_RATIO);
  });

  test('10⁶ identical g lines, a face after each: at most 3× one group', () => {
    const lines = ['v 0 0 0', 'v 1 0 0', 'v 0 1 0'];
    const one = [...lines, 'g hull'];
    for (let i = 0; i < 1_000_000; i++) {
      lines.push('g hull', 'f 1 2 3');
      one.push('f 1 2 3');
    }
    const same = lines.join('\n');
    const mesh = parseObj(same);
    expect(mesh.groups).toEqual([{ name: 'hull', first: 0, count: 3_000_000 }]);
    expect(mesh.vertexCount).toBe(3);
    expect(ratio('10⁶ identical g', bestTimes([same, one.join('\n')], 2))).toBeLessThanOrEqual(3);
  });

  test(`10⁵ alternating usemtl with o: at most ${GAP_RATIO}× one group, one range per object and material`, () => {
    // 200 000 ranges of one face each against one range.
    const head = ['v 0 0 0', 'v 1 0 0', 'v 0 1 0'];
    const alternating = [...head];
    const one = [...head, 'o part'];
    for (let i = 0; i < 100_000; i++) {
      alternating.push(`o part${i}`, `usemtl ${i % 2 ? 'Wood' : 'Metal'}`, 'f 1 2 3', `usemtl ${i % 2 ? 'Metal' : 'Wood'}`, 'f 1 2 3');
      one.push('f 1 2 3', 'f 1 2 3');
    }
    const text = alternating.join('\n');
    const mesh = parseObj(text);
    expect(mesh.groups.length).toBe(200_000);
    expect(mesh.groups.slice(0, 3)).toEqual([
      { name: 'part0', first: 0, count: 3, material: 'Metal' },
      { name: 'part0', first: 3, count: 3, material: 'Wood' },
      { name: 'part1', first: 6, count: 3, material: 'Wood' },
    ]);
    expect(ratio('10⁵ alternating usemtl/o', bestTimes([text, one.join('\n')]))).toBeLessThanOrEqual(GAP_RATIO);
  });

  test('a 30 MB grid reads in at most 2.5× the time per byte of a 3 MB grid (linear in size)', () => {
    const big = gridObj(30e6);
    const small = gridObj(3e6);
    expect(big.length).toBeGreaterThanOrEqual(30e6);
    const mesh: ObjMesh = parseObj(big);
    expect(mesh.groups.length).toBe(1);
    expect(mesh.vertexCount).toBeGreaterThan(180_000);
    // Four runs each: a collection inside the big file's only good run would double its time.
    const [tBig, tSmall] = bestTimes([big, small], 4);
    const perByte = tBig / big.length / (tSmall / small.length);
    console.log(`30 MB grid ${tBig.toFixed(0)} ms, 3 MB grid ${tSmall.toFixed(0)} ms: ${perByte.toFixed(2)}× the time per byte`);
    // Not 1×: the small grid's arrays fit the caches, the big one's do not (1.2–1.8× measured
    // on an idle machine). A quadratic reader would be 10× here.
    expect(perByte).toBeLessThanOrEqual(2.5);
  });
});

test.describe('the held-out fuzz shapes that did not finish: many g and o lines', () => {
  // What the seven texts had in common, made again from seeds: tens of thousands of g or o
  // lines, with a face after some, none or all of them, and usemtl between. Each must read
  // (or fail with an ObjParseError) within seconds, where they ran past 30 s.
  const shapes: [string, (i: number) => string[]][] = [
    ['g per face', (i) => [`g g${i}`, 'f 1 2 3']],
    ['o per face', (i) => [`o Object ${i}`, 'f 1 2 3']],
    ['g lines without faces, a face now and then', (i) => (i % 97 === 0 ? [`g g${i}`, 'f 1 2 3'] : [`g g${i}`])],
    ['g and usemtl alternating', (i) => [`g g${i % 5000}`, `usemtl m${i % 3}`, 'f 1 2 3 4']],
    ['o, g and usemtl with repeats', (i) => [`o o${i % 701}`, `g a${i} b c`, `usemtl m${i % 2}`, 'f -1 -2 -3']],
  ];
  for (const [label, make] of shapes) {
    test(label, () => {
      const lines = ['v 0 0 0', 'v 1 0 0', 'v 0 1 0', 'v 1 1 0'];
      for (let i = 0; i < 150_000; i++) lines.push(...make(i));
      const text = lines.join('\n');
      const t0 = performance.now();
      const mesh = parseObj(text);
      const ms = performance.now() - t0;
      console.log(`${label}: ${(text.length / 1e6).toFixed(1)} MB, ${mesh.groups.length} ranges, ${ms.toFixed(0)} ms`);
      expect(mesh.indices.length).toBeGreaterThan(0);
      expect(ms).toBeLessThan(5000);
    });
  }
});
