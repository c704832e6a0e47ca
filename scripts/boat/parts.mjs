/**
 * The boat's group names: the contract between public/models/boat.obj and the renderer, read
 * from the app's own table (`PART` in src/model/parts.ts), so the two cannot drift apart.
 */
import { readFileSync } from 'node:fs';

const source = readFileSync(new URL('../../src/model/parts.ts', import.meta.url), 'utf8');
const table = /export const PART = \{([\s\S]*?)\} as const;/.exec(source);
if (!table) throw new Error('scripts/boat/parts.mjs: no `export const PART = { … } as const;` in src/model/parts.ts');

/** Part key → group name (outerHull → 'outer_hull'), in the table's order. */
export const PART = Object.fromEntries([...table[1].matchAll(/^\s*(\w+): '([^']+)',?\s*$/gm)].map((m) => [m[1], m[2]]));

/** Every group name, in file order. */
export const PARTS = Object.values(PART);
