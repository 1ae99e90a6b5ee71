// Every code block of the README runs, as a reader would run it, against the package
// installed from its own tarball in a fresh project:
//   js    as an ES module there, with what the text around it assumes as globals (a canvas
//         and its WebGL2 context from headless-gl, `time`, a three.js `scene`); each GLSL
//         string it leaves in a top-level constant is compiled
//   glsl  inside a fragment shader with the snippets it calls and the names it assumes
//   sh    each command: `npx webgl-cellular` bakes for real; `npm install webgl-cellular` is
//         the tarball's install; `npm install --save-dev gl` links the repository's gl, then
//         a bake must draw on it; a clone's `npm install`, `npm test` and `npm run NAME`
//         must name scripts that exist (they are this suite, or start a server)
// A block no runner knows fails, so a new kind of example needs a runner here.
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { afterAll, beforeAll, expect, test } from 'vitest';
import pngjs from 'pngjs';
import { linkFromRepository, packedProject, root } from './packed-project.js';
import { createProgramFromSources } from '../src/webgl/program.js';
import { vertexSource } from '../src/webgl/sources.js';
import { webgl2 } from './gl.js';

const readme = readFileSync(join(root, 'README.md'), 'utf8');
const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
const blocks = [...readme.matchAll(/^```(\w*)\n([\s\S]*?)^```$/gm)].map(([, lang, code], n, all) => ({
  name: `block ${n + 1} (${lang}, README line ${readme.slice(0, all[n].index).split('\n').length})`,
  lang,
  code,
}));

let project;
let installed;
let dispose;

beforeAll(() => {
  ({ project, installed, dispose } = packedProject('webgl-cellular-readme-'));
  // The three.js example imports three, as its reader has installed it.
  linkFromRepository(project, 'three');
}, 170_000);

afterAll(() => dispose?.());

// Runs one js block in the project: the block's top-level names are exported, and each GLSL
// string among them is compiled in the same WebGL2 context the block drew with.
const HARNESS = `
import { pathToFileURL } from 'node:url';
const { default: createGL } = await import(pathToFileURL(process.env.GL_MODULE).href);
const gl = createGL(64, 64, { createWebGL2Context: true });
Object.assign(globalThis, { gl, time: 0.75, innerWidth: 64, innerHeight: 64, canvas: { width: 64, height: 64, getContext: (kind) => (kind === 'webgl2' ? gl : null) } });
try { globalThis.scene = new (await import('three')).Scene(); } catch {}
const block = await import(pathToFileURL(process.argv[2]).href);
function compile(text) {
  const shader = gl.createShader(gl.FRAGMENT_SHADER);
  gl.shaderSource(shader, text);
  gl.compileShader(shader);
  const ok = gl.getShaderParameter(shader, gl.COMPILE_STATUS);
  const log = gl.getShaderInfoLog(shader);
  gl.deleteShader(shader);
  return ok ? 'compiled' : 'failed: ' + log;
}
const head = '#version 300 es\\nprecision highp float;\\nprecision highp int;\\n';
const report = {};
for (const [name, value] of Object.entries(block)) {
  if (typeof value !== 'string') report[name] = typeof value === 'number' ? (Number.isFinite(value) ? 'number' : 'not finite') : typeof value;
  else if (value.startsWith('#version')) report[name] = compile(value);
  else if (value.includes('mainImage')) report[name] = compile(head + 'uniform vec3 iResolution;\\nuniform float iTime;\\n' + value + '\\nout vec4 c;\\nvoid main() { mainImage(c, gl_FragCoord.xy); }');
  else report[name] = compile(head + value + '\\nout vec4 c;\\nvoid main() { c = vec4(0.0); }');
}
report['gl error'] = gl.getError();
console.log(JSON.stringify(report));
`;

/** The top-level names a module declares: const, let, function, and destructured [a, b] or { a, b }. */
function declaredNames(code) {
  const names = [];
  for (const [, simple, list] of code.matchAll(/^(?:const|let|var|function|class)\s+(?:(\w+)|[[{]([^\]}]+)[\]}])/gm)) {
    if (simple) names.push(simple);
    else names.push(...list.split(',').map((part) => part.split(':').at(-1).trim()).filter(Boolean));
  }
  return names;
}

function runJs(block, n) {
  const names = declaredNames(block.code);
  const file = join(project, `readme-block-${n}.mjs`);
  writeFileSync(file, `${block.code}\nexport { ${names.join(', ')} };\n`);
  writeFileSync(join(project, 'harness.mjs'), HARNESS);
  const env = { ...process.env, GL_MODULE: join(root, 'node_modules', 'gl', 'index.js') };
  const { status, stdout, stderr } = spawnSync(process.execPath, ['harness.mjs', file], { cwd: project, encoding: 'utf8', env });
  expect(status, `${block.name}\n${stderr}`).toBe(0);
  const report = JSON.parse(stdout.trim().split('\n').at(-1));
  expect(report['gl error'], `${block.name}: GL error after it ran`).toBe(0);
  for (const name of names) expect(report[name], `${block.name}: ${name}`).toMatch(/^(compiled|number|object|function|string)$/);
  expect(names.length, `${block.name} declares nothing to check`).toBeGreaterThan(0);
}

// What a GLSL block assumes from the shader around it.
const GLSL_CONTEXT = { uv: 'vec2 uv = gl_FragCoord.xy / 64.0;', yourPalette: null };
const GLSL_HELPERS = { yourPalette: 'vec3 yourPalette(float t) { return vec3(t, 1.0 - t, 0.5); }' };

function runGlsl(block) {
  const called = [...new Set(block.code.match(/\bcellular\w+(?=\()/g))];
  const snippets = called.map((name) => readFileSync(join(installed, 'dist', 'glsl', `${name}.glsl`), 'utf8'));
  const helpers = Object.keys(GLSL_HELPERS).filter((name) => block.code.includes(name)).map((name) => GLSL_HELPERS[name]);
  const context = Object.entries(GLSL_CONTEXT).filter(([name, line]) => line && new RegExp(`\\b${name}\\b`).test(block.code)).map(([, line]) => line);
  const fragment = ['#version 300 es', 'precision highp float;', ...snippets, ...helpers, 'out vec4 color;', 'void main() {', ...context, block.code, '  color = vec4(1.0);', '}'].join('\n');
  const gl = webgl2();
  const program = createProgramFromSources(gl, { vertex: vertexSource, fragment, name: block.name });
  gl.deleteProgram(program);
  expect(gl.getError()).toBe(gl.NO_ERROR);
}

/** Runs one command of an sh block, or checks what it names where running it here makes no sense. */
function runCommand(command, blockName) {
  const words = command.split(/\s+/);
  const label = `${blockName}: ${command}`;
  if (command === 'npm install webgl-cellular') {
    expect(existsSync(join(installed, 'package.json')), label).toBe(true);
  } else if (command === 'npm install --save-dev gl') {
    expect(pkg.peerDependenciesMeta.gl.optional, label).toBe(true);
    linkFromRepository(project, 'gl');
    const bake = spawnSync('npx', ['--no', '--', 'webgl-cellular', '--size', '8', 'gl-check.png'], { cwd: project, encoding: 'utf8' });
    expect(bake.status, bake.stderr).toBe(0);
    expect(bake.stderr, `${label}: then the command draws on the GPU`).toContain('with headless-gl');
  } else if (words[0] === 'npx' && words[1] === 'webgl-cellular') {
    const { status, stderr } = spawnSync('npx', ['--no', '--', ...words.slice(1)], { cwd: project, encoding: 'utf8' });
    expect(status, `${label}\n${stderr}`).toBe(0);
    const png = pngjs.PNG.sync.read(readFileSync(join(project, words.at(-1))));
    expect(png.width * png.height, label).toBeGreaterThan(0);
  } else if (command === 'npm install' || command === 'npm test') {
    expect(pkg.scripts[command === 'npm test' ? 'test' : 'prepare'], label).toBeTruthy();
  } else if (words[0] === 'npm' && words[1] === 'run') {
    expect(Object.keys(pkg.scripts), label).toContain(words[2]);
  } else {
    throw new Error(`${label}: no runner for this command; add one to test/readme-examples.test.js`);
  }
}

function runSh(block) {
  for (const line of block.code.split('\n')) {
    const command = line.replace(/\s+#.*$/, '').trim();
    for (const part of command.split('&&').map((p) => p.trim()).filter(Boolean)) runCommand(part, block.name);
  }
}

const RUNNERS = { js: runJs, glsl: runGlsl, sh: runSh };

test('the README has code blocks, each of a kind this file runs', () => {
  expect(blocks.length).toBeGreaterThan(5);
  for (const block of blocks) expect(Object.keys(RUNNERS), block.name).toContain(block.lang);
});

test.each(blocks.map((block, n) => [block.name, block, n]))('%s runs', (_, block, n) => {
  RUNNERS[block.lang](block, n);
});
