#!/usr/bin/env node
// Turns glsl/ into two ES modules that git does not keep (npm install, npm test and npm pack
// run this): src/generated/glsl.js, every snippet of the catalogue, and
// src/generated/program.js, the WebGL2 helpers' program templates. With --files it also
// writes each snippet, self-contained, to dist/glsl/ for the package's "./glsl/*" export.
//
// A file whose name is a GLSL identifier (cellular2D.glsl) is a snippet; the others
// (cellular-hash.glsl) are helpers pulled in by `#include "name"` lines, each once per
// snippet. The module stores each file's text once, as constants that the snippets join,
// so a bundle holds a helper once however many snippets share it, and only the snippets
// it imports.
import { existsSync, readFileSync, readdirSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { snippetNames } from '../src/catalogue.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const glslDir = join(root, 'glsl');
const generatedDir = join(root, 'src', 'generated');

const INCLUDE = /^#include "([^"]+)"\s*$/;
const SNIPPET_FILE = /^[A-Za-z_][A-Za-z0-9_]*\.glsl$/;

/**
 * The pieces of one glsl/ file with its includes resolved, each helper once: a list of
 * { id, text } runs of the files' own lines, in order, to be joined with newlines. An
 * included file's text ends without trailing whitespace (its last piece gets its own id).
 */
function pieces(file, seen = new Set(), included = false) {
  const out = [];
  let run = [];
  const flush = () => {
    if (run.length > 0) out.push({ id: `${file}#${out.length}`, text: run.join('\n') });
    run = [];
  };
  for (const line of readFileSync(join(glslDir, file), 'utf8').split('\n')) {
    const match = INCLUDE.exec(line);
    if (!match) {
      run.push(line);
      continue;
    }
    flush();
    if (seen.has(match[1])) continue;
    seen.add(match[1]);
    out.push(...pieces(match[1], seen, true));
  }
  flush();
  const tail = out[out.length - 1];
  if (included && tail && tail.text !== tail.text.trimEnd()) out[out.length - 1] = { id: `${tail.id} trimmed`, text: tail.text.trimEnd() };
  return out;
}

/** { name: pieces } for every snippet, checked against the catalogue. */
function snippetPieces() {
  const files = readdirSync(glslDir).filter((file) => SNIPPET_FILE.test(file)).sort();
  const names = files.map((file) => file.replace(/\.glsl$/, ''));
  const missing = snippetNames.filter((name) => !names.includes(name));
  const unknown = names.filter((name) => !snippetNames.includes(name));
  if (missing.length > 0 || unknown.length > 0) {
    throw new Error(`glsl/ and src/catalogue.js disagree: no file for ${missing.join(', ') || 'none'}; not in the catalogue: ${unknown.join(', ') || 'none'}`);
  }
  return Object.fromEntries(files.map((file, n) => [names[n], pieces(file)]));
}

/** The full text of every snippet: what dist/glsl/ and the module's exports hold. */
export function snippetSources() {
  return Object.fromEntries(Object.entries(snippetPieces()).map(([name, parts]) => [name, parts.map((p) => p.text).join('\n')]));
}

function literal(source) {
  if (/[`\\]|\$\{/.test(source)) throw new Error('GLSL source holds a character a template literal would change');
  return '`' + source + '`';
}

const HEADER = '// Generated from glsl/ by scripts/build-glsl.js (npm run build:glsl). Not kept in git: edit glsl/.';

/** The text of src/generated/glsl.js: each file's text once, each snippet a join of them. */
export function snippetModule() {
  const all = snippetPieces();
  const constants = new Map();
  for (const parts of Object.values(all)) for (const { id, text } of parts) if (!constants.has(id)) constants.set(id, [`p${constants.size}`, text]);
  const lines = [HEADER, ''];
  for (const [id, [constant, text]] of constants) lines.push(`// ${id}`, `const ${constant} = ${literal(text)};`);
  lines.push('');
  for (const [name, parts] of Object.entries(all)) {
    const joined = parts.map(({ id }) => '${' + constants.get(id)[0] + '}').join('\n');
    lines.push(`/** GLSL source of \`${name}\`, self-contained (helpers included, include-guarded). */`);
    lines.push(`export const ${name} = \`${joined}\`;`, '');
  }
  return lines.join('\n');
}

/** The text of src/generated/program.js: the program templates of the WebGL2 helpers. */
export function programModule() {
  const files = readdirSync(join(glslDir, 'program')).sort();
  const lines = [HEADER, '', '/** @type {Readonly<Record<string, string>>} Program templates of the WebGL2 helpers (internal). */', 'export const programTemplates = Object.freeze({'];
  for (const file of files) lines.push(`  ${JSON.stringify(file)}: ${literal(pieces(join('program', file)).map((p) => p.text).join('\n'))},`);
  lines.push('});', '');
  return lines.join('\n');
}

/** Writes `text` to `path` only on change: tests may be importing the module while `npm pack` runs this. */
function writeIfChanged(path, text) {
  if (!existsSync(path) || readFileSync(path, 'utf8') !== text) writeFileSync(path, text);
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  mkdirSync(generatedDir, { recursive: true });
  writeIfChanged(join(generatedDir, 'glsl.js'), snippetModule());
  writeIfChanged(join(generatedDir, 'program.js'), programModule());
  if (process.argv.includes('--files')) {
    const out = join(root, 'dist', 'glsl');
    mkdirSync(out, { recursive: true });
    for (const [name, source] of Object.entries(snippetSources())) writeIfChanged(join(out, `${name}.glsl`), source);
  }
}
