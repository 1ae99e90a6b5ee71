#!/usr/bin/env node
// Turns glsl/ into the committed ES module src/generated/glsl.js (and, with --files,
// self-contained .glsl files in dist/glsl/ for the package's "./glsl/*" export).
// A file whose name is a GLSL identifier (cellular2D.glsl) is a public snippet; the
// others (cellular-hash.glsl) are helpers pulled in by `#include "name"` lines.
import { existsSync, readFileSync, readdirSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const glslDir = join(root, 'glsl');
export const generatedPath = join(root, 'src', 'generated', 'glsl.js');

const INCLUDE = /^#include "([^"]+)"\s*$/;

/** Source of one glsl/ file with its #include lines replaced, each helper once. */
function resolve(file, seen = new Set()) {
  return readFileSync(join(glslDir, file), 'utf8')
    .split('\n')
    .map((line) => {
      const match = INCLUDE.exec(line);
      if (!match) return line;
      if (seen.has(match[1])) return null;
      seen.add(match[1]);
      return resolve(match[1], seen).trimEnd();
    })
    .filter((line) => line !== null)
    .join('\n');
}

/** { name: source } for every public snippet and program template, in a stable order. */
export function collectSources() {
  const snippets = readdirSync(glslDir)
    .filter((file) => /^[A-Za-z_][A-Za-z0-9_]*\.glsl$/.test(file))
    .sort()
    .map((file) => [file.replace(/\.glsl$/, ''), resolve(file)]);
  const program = readdirSync(join(glslDir, 'program'))
    .sort()
    .map((file) => [file, resolve(join('program', file))]);
  return { snippets: Object.fromEntries(snippets), program: Object.fromEntries(program) };
}

function literal(source) {
  if (/[`\\]|\$\{/.test(source)) throw new Error('GLSL source holds a character a template literal would change');
  return '/* glsl */ `' + source + '`';
}

/** The text of src/generated/glsl.js. */
export function generatedModule() {
  const { snippets, program } = collectSources();
  const lines = ['// Generated from glsl/ by `npm run build:glsl`. Do not edit: edit glsl/ and rebuild.', ''];
  for (const [name, source] of Object.entries(snippets)) {
    lines.push(`/** @type {string} GLSL source of \`${name}\`, self-contained (helpers included, include-guarded). */`);
    lines.push(`export const ${name} = ${literal(source)};`, '');
  }
  lines.push('/** @type {Record<string, string>} Program templates used by the WebGL2 helpers (internal). */');
  lines.push('export const programTemplates = {');
  for (const [name, source] of Object.entries(program)) lines.push(`  ${JSON.stringify(name)}: ${literal(source)},`);
  lines.push('};', '');
  return lines.join('\n');
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  mkdirSync(dirname(generatedPath), { recursive: true });
  // Rewrite only on change: `npm pack` runs this while other tests may be importing the module.
  const text = generatedModule();
  if (!existsSync(generatedPath) || readFileSync(generatedPath, 'utf8') !== text) writeFileSync(generatedPath, text);
  if (process.argv.includes('--files')) {
    const out = join(root, 'dist', 'glsl');
    mkdirSync(out, { recursive: true });
    for (const [name, source] of Object.entries(collectSources().snippets)) writeFileSync(join(out, `${name}.glsl`), source);
  }
}
