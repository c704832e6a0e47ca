import { readFileSync } from 'node:fs';
import type { Plugin } from 'vite';

/**
 * Removes what the GPU never reads from the shaders: `//` comments, indentation and trailing
 * blanks. Every line stays where it was (an emptied line is kept), so the `#include` line map
 * still names the right file and line in a compile error. Outside preprocessor lines GLSL ES
 * has no string literals, so there a `//` always starts a comment; a `#` line (an `#include`
 * path might hold `//`) is only trimmed. The shaders hold no block comments and no `\` line
 * continuations (the unit test checks), which this would not handle. They are about half
 * comment: this takes 4–5 KB off the gzipped page and library alike.
 */
export function stripGlsl(source: string): string {
  return source
    .split('\n')
    .map((line) => (line.trimStart().startsWith('#') ? line : line.replace(/\/\/.*$/, '')).trim())
    .join('\n');
}

/** For `vite build` only: `npm start` serves the shaders as written. */
export function glslStrip(): Plugin {
  return {
    name: 'wakefield-glsl-strip',
    apply: 'build',
    enforce: 'pre',
    load(id) {
      const [path, query] = id.split('?');
      if (query !== 'raw' || !/\/shaders\/[^/]+\.(glsl|vert|frag)$/.test(path)) return null;
      this.addWatchFile(path);
      return `export default ${JSON.stringify(stripGlsl(readFileSync(path, 'utf8')))};`;
    },
  };
}
