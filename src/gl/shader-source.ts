/**
 * Shader sources are real files (docs/conventions.md, 4). `#include "name.glsl"` pulls in a shared chunk;
 * the expansion keeps a map from each line of the assembled source back to its file and line,
 * so a compile error names the file the author edits, not "line 1" of a joined string.
 */
export interface ShaderFile {
  readonly name: string;
  readonly source: string;
}

export interface AssembledSource {
  readonly text: string;
  /** For line n (1-based) of `text`, where it came from. */
  readonly origin: ReadonlyArray<{ file: string; line: number }>;
}

const INCLUDE = /^\s*#include\s+"([^"]+)"\s*$/;

/** Expands `#include` lines (once per chunk) and `#define`s injected after `#version`. */
export function assemble(
  file: ShaderFile,
  chunks: Readonly<Record<string, string>>,
  defines: Readonly<Record<string, string | number>> = {},
): AssembledSource {
  const out: string[] = [];
  const origin: { file: string; line: number }[] = [];
  const seen = new Set<string>();
  const lines = file.source.split(/\r\n|\n|\r/);
  if (!/^#version 300 es\s*$/.test(lines[0] ?? '')) {
    throw new Error(`${file.name}:1: a shader must start with "#version 300 es"`);
  }
  out.push(lines[0]);
  origin.push({ file: file.name, line: 1 });
  for (const [k, v] of Object.entries(defines)) {
    out.push(`#define ${k} ${v}`);
    origin.push({ file: `${file.name} (defines)`, line: 0 });
  }
  const expand = (name: string, src: string[], from: number): void => {
    for (let i = from; i < src.length; i++) {
      const m = INCLUDE.exec(src[i]);
      if (m) {
        const chunk = m[1];
        const text = chunks[chunk];
        if (text === undefined) throw new Error(`${name}:${i + 1}: no shader chunk "${chunk}" to include`);
        if (!seen.has(chunk)) {
          seen.add(chunk);
          expand(chunk, text.split(/\r\n|\n|\r/), 0);
        }
        continue;
      }
      out.push(src[i]);
      origin.push({ file: name, line: i + 1 });
    }
  };
  expand(file.name, lines, 1);
  return { text: out.join('\n'), origin };
}

/**
 * Turns a driver's info log into "file:line  message" lines with ±6 lines of the offending
 * file around each, the failing one marked (docs/conventions.md, 5).
 */
export function formatCompileLog(
  log: string,
  assembled: AssembledSource,
  sources: Readonly<Record<string, string>>,
): { text: string; file: string; line: number | null } {
  const parts: string[] = [];
  let firstFile = '';
  let firstLine: number | null = null;
  for (const raw of log.split('\n')) {
    const entry = raw.trim();
    if (!entry || entry === '\u0000') continue;
    const m = /^(?:ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$/.exec(entry);
    if (!m) {
      parts.push(entry);
      continue;
    }
    const at = assembled.origin[Number(m[1]) - 1];
    if (!at) {
      parts.push(entry);
      continue;
    }
    if (!firstFile) {
      firstFile = at.file;
      firstLine = at.line;
    }
    parts.push(`${at.file}:${at.line}  ${m[2]}`);
    const src = sources[at.file];
    if (src !== undefined && at.line > 0) {
      const lines = src.split(/\r\n|\n|\r/);
      const from = Math.max(1, at.line - 6);
      const to = Math.min(lines.length, at.line + 6);
      const width = String(to).length;
      for (let n = from; n <= to; n++) {
        const mark = n === at.line ? '>' : ' ';
        parts.push(`  ${mark} ${String(n).padStart(width)}| ${lines[n - 1]}`);
      }
    }
  }
  return { text: parts.join('\n'), file: firstFile, line: firstLine };
}
