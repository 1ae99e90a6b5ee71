#!/usr/bin/env node
// Writes the ES modules that git does not keep (npm install, npm test and npm pack run this):
// src/generated/glsl.js, every snippet of the catalogue; src/generated/glsl-min.js, the same
// without comments; src/generated/program.js, the WebGL2 helpers' program templates; and
// src/generated/cpu.js, the CPU function of every catalogue entry, made from its descriptor
// and named after it. With --files it also writes the package's GLSL files: dist/glsl/NAME.glsl
// (self-contained) and NAME.min.glsl (comment-free) for the "./glsl/*" export, and
// dist/glsl-include/, the glsl/ files as written, for resolvers of `#include "file"`.
//
// A file whose name is a GLSL identifier (cellular2D.glsl) is a snippet; the others
// (cellular-hash.glsl) are helpers pulled in by `#include "name"` lines, each once per
// snippet. The module stores each file's text once, as constants that the snippets join,
// so a bundle holds a helper once however many snippets share it, and only the snippets
// it imports.
import { existsSync, readFileSync, readdirSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { catalogue, snippetNames } from '../src/catalogue.js';
import { minifyGlsl } from './glsl-minify.js';
import { snippetDoc } from './snippet-doc.js';
import { writeWgsl } from './build-wgsl.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const glslDir = join(root, 'glsl');
const generatedDir = join(root, 'src', 'generated');

const INCLUDE = /^#include "([^"]+)"\s*$/;
const SNIPPET_FILE = /^[A-Za-z_][A-Za-z0-9_]*\.glsl$/;

/**
 * The pieces of one glsl/ file (or one file of `dir`: wgsl/ uses the same `#include` lines)
 * with its includes resolved, each helper once: a list of { id, text } runs of the files'
 * own lines, in order, to be joined with newlines. An included file's text ends without
 * trailing whitespace (its last piece gets its own id).
 */
export function pieces(file, seen = new Set(), included = false, dir = glslDir) {
  const out = [];
  let run = [];
  const flush = () => {
    if (run.length > 0) out.push({ id: `${file}#${out.length}`, text: run.join('\n') });
    run = [];
  };
  for (const line of readFileSync(join(dir, file), 'utf8').split('\n')) {
    const match = INCLUDE.exec(line);
    if (!match) {
      run.push(line);
      continue;
    }
    flush();
    if (seen.has(match[1])) continue;
    seen.add(match[1]);
    out.push(...pieces(match[1], seen, true, dir));
  }
  flush();
  const tail = out[out.length - 1];
  if (included && tail && tail.text !== tail.text.trimEnd()) out[out.length - 1] = { id: `${tail.id} trimmed`, text: tail.text.trimEnd() };
  return out;
}

/**
 * The forms a snippet ships in: its text as written, or without comments. Each form's
 * snippets are the join of its pieces, so every form keeps each helper once in a module.
 */
export const FORMS = Object.freeze({
  full: Object.freeze({ text: (source) => source, extension: '.glsl', module: 'glsl.js', what: 'self-contained' }),
  min: Object.freeze({ text: minifyGlsl, extension: '.min.glsl', module: 'glsl-min.js', what: 'comment-free' }),
});

/** { name: pieces } for every snippet, checked against the catalogue, each piece's text in `form`. */
function snippetPieces(form = 'full') {
  const files = readdirSync(glslDir).filter((file) => SNIPPET_FILE.test(file)).sort();
  const names = files.map((file) => file.replace(/\.glsl$/, ''));
  const missing = snippetNames.filter((name) => !names.includes(name));
  const unknown = names.filter((name) => !snippetNames.includes(name));
  if (missing.length > 0 || unknown.length > 0) {
    throw new Error(`glsl/ and src/catalogue.js disagree: no file for ${missing.join(', ') || 'none'}; not in the catalogue: ${unknown.join(', ') || 'none'}`);
  }
  const { text } = FORMS[form];
  const inForm = (parts) => parts.map((part) => ({ ...part, text: text(part.text) })).filter((part) => part.text !== '');
  return Object.fromEntries(files.map((file, n) => [names[n], inForm(pieces(file))]));
}

/** The text of every snippet in `form`: what dist/glsl/ and the form's module hold. */
export function snippetSources(form = 'full') {
  return Object.fromEntries(Object.entries(snippetPieces(form)).map(([name, parts]) => [name, parts.map((p) => p.text).join('\n')]));
}

function literal(source) {
  if (/[`\\]|\$\{/.test(source)) throw new Error('GLSL source holds a character a template literal would change');
  return '`' + source + '`';
}

const HEADER = '// Generated from glsl/ by scripts/build-glsl.js (npm run build:glsl). Not kept in git: edit glsl/.';

/** The text of src/generated/glsl.js (or the min form's module): each file's text once, each snippet a join of them. */
export function snippetModule(form = 'full') {
  const all = snippetPieces(form);
  const written = snippetSources('full');
  const constants = new Map();
  for (const parts of Object.values(all)) for (const { id, text } of parts) if (!constants.has(id)) constants.set(id, [`p${constants.size}`, text]);
  const lines = [HEADER, ''];
  for (const [id, [constant, text]] of constants) lines.push(`// ${id}`, `const ${constant} = ${literal(text)};`);
  lines.push('');
  for (const [name, parts] of Object.entries(all)) {
    const joined = parts.map(({ id }) => '${' + constants.get(id)[0] + '}').join('\n');
    lines.push(snippetDoc(name, written[name], readFileSync(join(glslDir, `${name}.glsl`), 'utf8'), FORMS[form].what));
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

/** The summary of a snippet: its header's first line after "webgl-cellular: NAME, ". */
function summary(name) {
  const first = readFileSync(join(glslDir, `${name}.glsl`), 'utf8').split('\n')[0];
  const prefix = `// webgl-cellular: ${name}, `;
  if (!first.startsWith(prefix)) throw new Error(`glsl/${name}.glsl must start with "${prefix}" and a one-line summary`);
  return first.slice(prefix.length);
}

// The callback of src/cpu/types.js for each result type, before its dimension.
const RESULT_KINDS = { vec3: 'ThreeDistances', float: 'Edge', cellular2DCellResult: 'Cell', cellular3DCellResult: 'Cell', cellular2DGradResult: 'Grad', cellular3DGradResult: 'Grad' };

/** The type (a callback of src/cpu/types.js) of a catalogue function on the CPU. */
function cpuType({ role, returns, hash, dimension, parameter, value }) {
  const configured = parameter === 'smoothness' ? 'Smooth' : value === 'sphere radius' ? 'SphereRadius' : returns === 'vec2' ? '' : RESULT_KINDS[returns];
  const kind = role === 'configurable' ? `Periodic${configured}` : parameter === 'smoothness' ? 'Smooth' : value === 'sphere radius' ? 'SphereRadius' : returns !== 'vec2' ? RESULT_KINDS[returns] : hash === 'pcg3d' ? 'IntegerDistances' : 'Distances';
  return `${kind}${dimension}D`;
}

/** The text of src/generated/cpu.js: one export per catalogue function. */
export function cpuModule() {
  const lines = [HEADER, "import { distanceFunction, richFunction, smoothFunction } from '../cpu/entry-points.js';", ''];
  for (const [name, info] of Object.entries(catalogue)) {
    const maker = info.parameter === 'smoothness' ? 'smoothFunction' : info.returns === 'vec2' ? 'distanceFunction' : 'richFunction';
    lines.push(`/** ${name} on the CPU: ${summary(name)} @type {import('../cpu/types.js').${cpuType(info)}} */`);
    lines.push(`export const ${name} = ${maker}('${name}');`);
  }
  return lines.join('\n') + '\n';
}

/**
 * The `#include` layout: every glsl/ file but the program templates, as written, by file
 * name. Each includes its helpers by a path relative to itself and is include-guarded, so
 * a resolver that pastes `#include "file"` in place (lygia's, or a few lines of your own)
 * gives a shader that compiles, whichever files it pulls in and however often.
 */
export function includeLayout() {
  const files = readdirSync(glslDir).filter((file) => file.endsWith('.glsl')).sort();
  const layout = Object.fromEntries(files.map((file) => [file, readFileSync(join(glslDir, file), 'utf8')]));
  for (const [file, text] of Object.entries(layout)) {
    for (const line of text.split('\n')) {
      const match = INCLUDE.exec(line);
      if (match && !Object.hasOwn(layout, match[1])) throw new Error(`glsl/${file} includes "${match[1]}", which is not beside it`);
    }
  }
  return layout;
}

/** Writes `text` to `path` only on change: tests may be importing the module while `npm pack` runs this. */
function writeIfChanged(path, text) {
  if (!existsSync(path) || readFileSync(path, 'utf8') !== text) writeFileSync(path, text);
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  mkdirSync(generatedDir, { recursive: true });
  for (const [form, { module }] of Object.entries(FORMS)) writeIfChanged(join(generatedDir, module), snippetModule(form));
  writeIfChanged(join(generatedDir, 'program.js'), programModule());
  writeIfChanged(join(generatedDir, 'cpu.js'), cpuModule());
  writeWgsl(writeIfChanged, process.argv.includes('--files'));
  if (process.argv.includes('--files')) {
    const out = join(root, 'dist', 'glsl');
    mkdirSync(out, { recursive: true });
    for (const [form, { extension }] of Object.entries(FORMS)) {
      for (const [name, source] of Object.entries(snippetSources(form))) writeIfChanged(join(out, `${name}${extension}`), source);
    }
    const includeDir = join(root, 'dist', 'glsl-include');
    mkdirSync(includeDir, { recursive: true });
    for (const [file, text] of Object.entries(includeLayout())) writeIfChanged(join(includeDir, file), text);
  }
}
