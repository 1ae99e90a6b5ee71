#!/usr/bin/env node
// npm pack's prepack step: the GLSL files and the type declarations the package ships. The
// declarations come from TypeScript, a devDependency; in a clone where `npm ci` has not run
// yet, say so instead of failing on a missing `tsc`.
import { spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');

function run(script, args) {
  const { status } = spawnSync(process.execPath, [script, ...args], { cwd: root, stdio: 'inherit' });
  if (status !== 0) process.exit(status ?? 1);
}

let tsc;
try {
  tsc = join(dirname(createRequire(join(root, 'package.json')).resolve('typescript/package.json')), 'bin', 'tsc');
} catch {
  console.error('webgl-cellular: npm pack writes the type declarations with TypeScript, a devDependency that is not installed here.\nRun `npm ci` (or `npm install`) first, then `npm pack` again.');
  process.exit(1);
}
run(join(root, 'scripts', 'build-glsl.js'), ['--files']);
run(tsc, ['-p', join(root, 'tsconfig.json')]);
