// lygia's worley2 (Patricio Gonzalez Vivo, Prosperity or Patron License: see
// node_modules/lygia/LICENSE.md), read from the installed package at bench time, never
// copied into this project. It is the outside reference the bench measures against.
import { existsSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';

const INCLUDE = /^\s*#include "([^"]+)"\s*$/;
// lygia's "exports" map hides its files from require.resolve, so look in node_modules directly.
const lygiaRoot = createRequire(import.meta.url)
  .resolve.paths('lygia')
  .map((modules) => join(modules, 'lygia'))
  .find((folder) => existsSync(join(folder, 'generative', 'worley.glsl')));
if (!lygiaRoot) throw new Error('the bench needs lygia: run npm install');

/** A lygia file with its #include lines (relative to the including file) resolved, each once. */
function resolve(path, seen) {
  if (seen.has(path)) return '';
  seen.add(path);
  return readFileSync(path, 'utf8')
    .split('\n')
    .map((line) => {
      const match = INCLUDE.exec(line);
      return match ? resolve(join(dirname(path), match[1]), seen) : line;
    })
    .join('\n');
}

/** GLSL source of lygia's generative/worley.glsl: vec2 worley2(vec2) and vec2 worley2(vec3). */
export function lygiaWorley() {
  return resolve(join(lygiaRoot, 'generative', 'worley.glsl'), new Set());
}

/** The installed lygia version. */
export function lygiaVersion() {
  return JSON.parse(readFileSync(join(lygiaRoot, 'package.json'), 'utf8')).version;
}
