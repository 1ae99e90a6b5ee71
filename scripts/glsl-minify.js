// The comment-free form of a GLSL text: comments, blank lines and the spaces no token needs
// are dropped; names are kept, so the minified snippet is called exactly as the full one.
// Each preprocessor line stays on a line of its own with its spacing collapsed (a space
// decides whether `#define F (x)` is a function-like macro), and each code line stays a line,
// so a compiler's line numbers still point somewhere near the code.

const WORD = /^[A-Za-z0-9_.]+/;
// GLSL's operators of two or three characters, longest first: the tokens a removed space could fuse.
const OPERATORS = ['<<=', '>>=', '++', '--', '<<', '>>', '<=', '>=', '==', '!=', '&&', '||', '^^', '+=', '-=', '*=', '/=', '%=', '&=', '|=', '^='];
const FUSES = new Set([...OPERATORS.map((op) => op.slice(0, 2)), '//', '/*']);

/** The tokens of one line of code: words (names, numbers, swizzles) and operators. */
function tokens(line) {
  const out = [];
  let rest = line;
  while (rest.length > 0) {
    const space = /^\s+/.exec(rest);
    if (space) {
      rest = rest.slice(space[0].length);
      continue;
    }
    const token = WORD.exec(rest)?.[0] ?? OPERATORS.find((op) => rest.startsWith(op)) ?? rest[0];
    out.push(token);
    rest = rest.slice(token.length);
  }
  return out;
}

const isWord = (token) => WORD.test(token);

/** A line of code with a space only where two tokens would otherwise read as one. */
function tightLine(line) {
  let text = '';
  let previous = null;
  for (const token of tokens(line)) {
    const needsSpace = previous !== null && ((isWord(previous) && isWord(token)) || FUSES.has(previous.at(-1) + token[0]));
    text += (needsSpace ? ' ' : '') + token;
    previous = token;
  }
  return text;
}

/**
 * @param {string} source GLSL text (no string literals: GLSL has none)
 * @returns {string} the same program without comments and needless spaces
 */
export function minifyGlsl(source) {
  const uncommented = source.replace(/\/\*[\s\S]*?\*\//g, ' ').replace(/\/\/.*$/gm, '');
  const lines = [];
  for (const raw of uncommented.split('\n')) {
    const line = raw.trim();
    if (line === '') continue;
    lines.push(line.startsWith('#') ? line.replace(/\s+/g, ' ') : tightLine(line));
  }
  return lines.join('\n');
}
