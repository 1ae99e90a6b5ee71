// Turns a GLSL info log into a message a person can act on: each error with the lines
// around it, numbered, and a marker under the failing one. Log lines this does not
// understand are kept as they are.

const CONTEXT_LINES = 3;
// "ERROR: 0:12: 'x' : undeclared identifier" (ANGLE, Mesa) or "0(12) : error ..." (others).
const LOCATION = /^(?:(?:ERROR|WARNING):\s*\d+:(\d+):|\d+\((\d+)\)\s*:)/;

/** Carets under the token the log names in quotes, or under the whole line. */
function underline(text, entry) {
  const token = /'([^']+)'/.exec(entry)?.[1];
  const at = token ? text.indexOf(token) : -1;
  if (at >= 0) return ' '.repeat(at) + '^'.repeat(token.length);
  const indent = text.length - text.trimStart().length;
  return ' '.repeat(indent) + '^'.repeat(Math.max(1, text.trim().length));
}

/**
 * @param {string} stage 'vertex' or 'fragment'
 * @param {string} name the program's name
 * @param {string} source the shader source as compiled
 * @param {string} log the info log
 */
export function formatShaderError(stage, name, source, log) {
  const lines = source.split('\n');
  const width = String(lines.length).length;
  const parts = [`the ${stage} shader of "${name}" failed to compile:`];
  for (const entry of log.split('\n').map((line) => line.trim()).filter(Boolean)) {
    parts.push(entry);
    const match = LOCATION.exec(entry);
    const at = match ? Number(match[1] ?? match[2]) : NaN;
    if (!(at >= 1 && at <= lines.length)) continue;
    for (let n = Math.max(1, at - CONTEXT_LINES); n <= Math.min(lines.length, at + CONTEXT_LINES); n++) {
      const text = lines[n - 1];
      parts.push(`${n === at ? '>' : ' '} ${String(n).padStart(width)} | ${text}`);
      if (n === at) parts.push(`  ${' '.repeat(width)} | ${underline(text, entry)}`);
    }
  }
  return parts.join('\n');
}
