// tsc keeps the sources' ".ts" import specifiers in the .d.ts files it emits; consumers resolve
// declaration imports through ".js", so rewrite relative specifiers in dist/types.
import { readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

function walk(dir) {
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) walk(p);
    else if (p.endsWith('.d.ts')) {
      const s = readFileSync(p, 'utf8');
      const t = s.replace(/(from\s+['"]|import\(\s*['"])(\.{1,2}\/[^'"]+?)\.ts(['"])/g, '$1$2.js$3');
      if (t !== s) writeFileSync(p, t);
    }
  }
}
walk(process.argv[2] ?? 'dist/types');
