// Tests what ships: `npm pack`, the tarball installed into a new project, and there used
// as a user would: plain Node ESM, the bake command, a Vite build, and TypeScript.
import { execFileSync, spawnSync } from 'node:child_process';
import { cpSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { afterAll, beforeAll, expect, test } from 'vitest';
import pngjs from 'pngjs';
import * as cpu from '../src/cpu/index.js';
import * as library from '../src/index.js';
import { catalogue, snippetNames } from '../src/catalogue.js';

const root = fileURLToPath(new URL('..', import.meta.url));
const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
const tool = (name, bin) => join(root, 'node_modules', name, 'bin', bin);
const project = mkdtempSync(join(tmpdir(), 'webgl-cellular-consumer-'));
const installed = join(project, 'node_modules', 'webgl-cellular');
let packed;

const inProject = (command, args) => spawnSync(command, args, { cwd: project, encoding: 'utf8' });

beforeAll(() => {
  const [report] = JSON.parse(execFileSync('npm', ['pack', '--json', '--pack-destination', project], { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] }));
  packed = report;
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  // The runtime dependency (pngjs) comes from npm's cache when it has it; devDependencies never install.
  execFileSync('npm', ['install', join(project, packed.filename), '--prefer-offline', '--no-audit', '--no-fund', '--ignore-scripts'], { cwd: project, stdio: 'ignore' });
}, 120_000);

afterAll(() => rmSync(project, { recursive: true, force: true }));

test('the package holds the sources, the built GLSL and types, and nothing else', () => {
  const files = packed.files.map((file) => file.path).sort();
  const listed = execFileSync('git', ['ls-files', '--cached', '--others', '--exclude-standard', 'src'], { cwd: root, encoding: 'utf8' });
  // The generated modules are built by prepack, not kept in git.
  const tracked = [...new Set([...listed.split('\n').filter(Boolean), 'src/generated/glsl.js', 'src/generated/program.js', 'src/generated/cpu.js'])];
  // Built files only for what is there now: a snippet per public glsl/ file, a declaration per module.
  const snippets = readdirSync(join(root, 'glsl')).filter((file) => /^[A-Za-z_]\w*\.glsl$/.test(file));
  const declarations = tracked.filter((file) => !file.startsWith('src/cli/')).map((file) => file.replace(/^src\/(.*)\.js$/, 'dist/types/$1.d.ts'));
  const expected = ['package.json', 'README.md', 'LICENSE', 'CHANGELOG.md', ...tracked, ...snippets.map((file) => `dist/glsl/${file}`), ...declarations];
  expect(files, `npm pack: ${packed.filename}, ${packed.files.length} files, ${packed.size} bytes packed, ${packed.unpackedSize} unpacked`).toEqual(expected.sort());
  for (const name of snippetNames) expect(files).toContain(`dist/glsl/${name}.glsl`);
  for (const target of [pkg.types, pkg.bin['webgl-cellular'], ...Object.values(pkg.exports).flatMap((entry) => (typeof entry === 'string' ? [entry] : Object.values(entry)))]) {
    if (!target.includes('*')) expect(files).toContain(target.replace(/^\.\//, ''));
  }
});

test('plain Node ESM imports the root module and the CPU reference', () => {
  const script = `
    import * as root from 'webgl-cellular';
    import { cellular2D, cellular3D } from 'webgl-cellular/cpu';
    console.log(JSON.stringify({ snippet: root.cellular2D, catalogue: Object.keys(root.catalogue), f2: cellular2D([0.3, 7.9]), f3: cellular3D([-1.5, 2.25, 300.5], 0.5) }));`;
  const { status, stdout, stderr } = inProject(process.execPath, ['--input-type=module', '-e', script]);
  expect(status, stderr).toBe(0);
  const result = JSON.parse(stdout);
  expect(result.snippet).toContain('vec2 cellular2D(vec2 P, float jitter)');
  expect(result.catalogue).toEqual(Object.keys(catalogue));
  expect(result.f2).toEqual(cpu.cellular2D([0.3, 7.9]));
  expect(result.f3).toEqual(cpu.cellular3D([-1.5, 2.25, 300.5], 0.5));
});

test('npx webgl-cellular works from the tarball, on the CPU reference when gl is absent', () => {
  const help = inProject('npx', ['--no', '--', 'webgl-cellular', '--help']);
  expect(help.status, help.stderr).toBe(0);
  expect(help.stdout).toMatch(/^Usage: webgl-cellular/);
  const bake = inProject('npx', ['--no', '--', 'webgl-cellular', '--size', '32x16', '-f', 'cellular2x2x2', 'baked.png']);
  expect(bake.status, bake.stderr).toBe(0);
  expect(bake.stderr).toContain('headless-gl (the npm package "gl") is not installed; using the CPU reference');
  const png = pngjs.PNG.sync.read(readFileSync(join(project, 'baked.png')));
  expect([png.width, png.height]).toEqual([32, 16]);
});

test('a Vite app bundles the root module, a ?raw .glsl file and the lean helpers, with only the GLSL it uses', () => {
  const app = join(project, 'app');
  cpSync(join(root, 'test', 'vite-app'), app, { recursive: true });
  const build = spawnSync(process.execPath, [tool('vite', 'vite.js'), 'build'], { cwd: app, encoding: 'utf8' });
  expect(build.status, build.stderr).toBe(0);
  const assets = join(app, 'dist', 'assets');
  const [bundle] = readdirSync(assets).filter((file) => file.endsWith('.js'));
  const code = readFileSync(join(assets, bundle), 'utf8');
  // The app draws cellular2D through the lean helpers: every other snippet's code stays out.
  expect(code).toContain('vec2 cellular2D(vec2 P, float jitter)');
  const definition = (name) => library[name].split('\n').find((line) => new RegExp(`^\\w+ ${name}\\(`).test(line));
  const bundled = snippetNames.filter((name) => name !== 'cellular2D' && code.includes(definition(name)));
  expect(bundled, `${code.length} bytes bundled`).toEqual([]);
  return import(pathToFileURL(join(assets, bundle)).href).then(() => {
    const { sameSnippet, snippetLength, outputs, drawNoise } = globalThis.webglCellularApp;
    expect(typeof drawNoise).toBe('function');
    expect(sameSnippet).toBe(true);
    expect(snippetLength).toBeGreaterThan(1000);
    expect(outputs).toContain('F1');
  });
});

// Node's resolution (the consumer's tsconfig) and a bundler's (Vite's TypeScript template).
test.each([[[]], [['--module', 'preserve', '--moduleResolution', 'bundler']]])('TypeScript checks a consumer file against the shipped declarations %j', (flags) => {
  const types = join(project, 'types');
  cpSync(join(root, 'test', 'types'), types, { recursive: true });
  const check = spawnSync(process.execPath, [tool('typescript', 'tsc'), '-p', join(types, 'tsconfig.json'), ...flags], { cwd: types, encoding: 'utf8' });
  expect(check.stdout + check.stderr).toBe('');
  expect(check.status).toBe(0);
});

test('the declarations of the public modules name no `any`', () => {
  const seen = new Map();
  const visit = (file) => {
    if (seen.has(file)) return;
    const text = readFileSync(file, 'utf8');
    seen.set(file, text);
    for (const [, from] of text.matchAll(/^export .* from "(\.[^"]+)\.js";$/gm)) visit(join(dirname(file), `${from}.d.ts`));
  };
  visit(join(installed, pkg.exports['.'].types));
  visit(join(installed, pkg.exports['./cpu'].types));
  visit(join(installed, pkg.exports['./webgl'].types));
  const code = (text) => text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
  const loose = [...seen].flatMap(([file, text]) => code(text).split('\n').filter((line) => /\bany\b/.test(line)).map((line) => `${file.slice(installed.length + 1)}: ${line.trim()}`));
  expect(seen.size).toBeGreaterThan(5);
  expect(loose).toEqual([]);
});
