// The bake command, run as a user runs it: both render paths against the CPU reference,
// progress, and the mistakes that must end in exit code 2 with no file written.
import { spawn, spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, test } from 'vitest';
import pngjs from 'pngjs';
import * as cpu from '../src/cpu/index.js';
import { catalogue, outputs, ramps, results } from '../src/index.js';
import { colorBytes } from './color-reference.js';

const COMMAND = fileURLToPath(new URL('../src/cli/main.js', import.meta.url));
const folder = mkdtempSync(join(tmpdir(), 'webgl-cellular-cli-'));
afterAll(() => rmSync(folder, { recursive: true, force: true }));

let fileCount = 0;
const freshFolder = () => {
  const path = join(folder, String(fileCount++));
  mkdirSync(path);
  return path;
};
const run = (args, env = process.env) => spawnSync(process.execPath, [COMMAND, ...args], { encoding: 'utf8', env });
const withoutDisplay = () => Object.fromEntries(Object.entries(process.env).filter(([key]) => key !== 'DISPLAY'));

/** The PNG's samples, top row first, and its bit depth. */
function readPng(file) {
  const png = pngjs.PNG.sync.read(readFileSync(file), { skipRescale: true });
  const samples = Array.from({ length: png.width * png.height }, (_, n) => png.data[4 * n]);
  return { width: png.width, height: png.height, depth: png.depth, samples };
}

/** What the command should write: the CPU reference at each pixel centre, quantised. */
function expectedSamples({ variant, output, width, height, scale, offset, z, jitter, depth }) {
  const f32 = Math.fround;
  const max = 2 ** depth - 1;
  const samples = [];
  for (let row = 0; row < height; row++) {
    const y = f32(f32((height - 1 - row + 0.5) * f32(scale)) + f32(offset[1]));
    for (let i = 0; i < width; i++) {
      const x = f32(f32((i + 0.5) * f32(scale)) + f32(offset[0]));
      const F = cpu[variant](catalogue[variant].dimension === 3 ? [x, y, z] : [x, y], jitter);
      samples.push(Math.round(Math.min(1, Math.max(0, cpu.outputValue(output, F))) * max));
    }
  }
  return samples;
}

// Functions with a configurable form take --seed and --period; `plain` is one without.
const configurable = Object.keys(catalogue).filter((name) => catalogue[name].configurable);
const plain = Object.keys(catalogue).find((name) => !catalogue[name].configurable && catalogue[name].role !== 'configurable');

const maxDifference = (a, b) => a.reduce((worst, value, n) => Math.max(worst, Math.abs(value - b[n])), 0);

test('--help lists every function, output mapping and ramp on one screen, and exits 0', () => {
  const { status, stdout } = run(['--help']);
  expect(status).toBe(0);
  for (const name of [...Object.keys(catalogue), ...Object.keys(outputs), ...Object.keys(ramps)]) expect(stdout).toContain(name);
  const lines = stdout.trimEnd().split('\n');
  expect(lines.length, stdout).toBeLessThanOrEqual(50);
  expect(Math.max(...lines.map((line) => line.length)), stdout).toBeLessThanOrEqual(80);
});

test('--version prints the package version and nothing else', () => {
  const { version } = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8'));
  for (const flag of ['--version', '-v']) {
    const { status, stdout, stderr } = run([flag]);
    expect([status, stdout, stderr]).toEqual([0, `${version}\n`, '']);
  }
});

test("the README's option table names the options --help names", () => {
  const readme = readFileSync(new URL('../README.md', import.meta.url), 'utf8');
  const section = readme.slice(readme.indexOf('## Command line'), readme.indexOf('\n## ', readme.indexOf('## Command line') + 1));
  const options = (text) => [...new Set(text.match(/--[a-z]+/g))].sort();
  expect(options(section.slice(section.indexOf('| option |')))).toEqual(options(run(['--help']).stdout));
});

describe.each([
  ['cellular3D', 'F2-F1', 16, [3.25, -2.5]],
  ['cellular2x2', 'F1', 8, [-289.5, 17]],
])('%s %s, %d-bit', (variant, output, depth, offset) => {
  const is3D = catalogue[variant].dimension === 3;
  const bake = { variant, output, width: 61, height: 37, scale: 1 / 16, offset, z: is3D ? 0.7 : 0, jitter: 0.9, depth };
  const args = ['-f', variant, '--output', output, '--size', '61x37', '--scale', '1/16', '--offset', offset.join(','), ...(is3D ? ['-z', '0.7'] : []), '--jitter', '0.9', '--depth', String(depth)];
  const expected = expectedSamples(bake);

  test('through headless-gl matches the CPU reference within one step', () => {
    const file = join(freshFolder(), 'gl.png');
    const { status, stderr } = run([...args, file]);
    expect(status, stderr).toBe(0);
    expect(stderr).toContain('with headless-gl');
    const png = readPng(file);
    expect([png.width, png.height, png.depth]).toEqual([61, 37, depth]);
    const difference = maxDifference(png.samples, expected);
    expect(difference, `bake ${variant} ${output} on headless-gl: ${expected.length} pixels, max difference ${difference} of ${2 ** depth - 1}`).toBeLessThanOrEqual(1);
    expect(new Set(png.samples).size).toBeGreaterThan(20);
  });

  test('with --cpu equals the CPU reference exactly', () => {
    const file = join(freshFolder(), 'cpu.png');
    const { status, stderr } = run(['--cpu', ...args, file]);
    expect(status, stderr).toBe(0);
    expect(stderr).toContain('with the CPU reference');
    expect(readPng(file).samples).toEqual(expected);
  });
});

// One function of each kind (result type, dimension, hash), through the output that reads
// the most of what it returns: each kind takes its own path through both backends.
const kinds = new Map();
for (const [variant, { returns, dimension, hash, role }] of Object.entries(catalogue)) {
  const kind = `${returns} ${dimension} ${hash} ${role}`;
  if (!kinds.has(kind)) kinds.set(kind, [variant, results[returns].outputs.at(-1)]);
}
const showcase = [...kinds.values()];

test.each(showcase)('%s through %s: headless-gl and --cpu agree within one step', (variant, output) => {
  // A power-of-two scale and offsets keep every pixel centre exact: both paths see one P.
  const { dimension } = catalogue[variant];
  const args = ['-f', variant, '--output', output, '--size', '40x24', '--scale', '1/8', '--offset', '-3,5.5', ...(dimension >= 3 ? ['-z', '0.25'] : []), ...(dimension === 4 ? ['--w', '0.625'] : [])];
  const here = freshFolder();
  const gl = run([...args, join(here, 'gl.png')]);
  const onCpu = run(['--cpu', ...args, join(here, 'cpu.png')]);
  expect(gl.status, gl.stderr).toBe(0);
  expect(onCpu.status, onCpu.stderr).toBe(0);
  expect(gl.stderr).toContain('with headless-gl');
  const [a, b] = [readPng(join(here, 'gl.png')).samples, readPng(join(here, 'cpu.png')).samples];
  expect(maxDifference(a, b)).toBeLessThanOrEqual(1);
  expect(new Set(a).size).toBeGreaterThan(5);
});

/** The PNG's red, green and blue samples, top row first. */
function readRgb(file) {
  const png = pngjs.PNG.sync.read(readFileSync(file), { skipRescale: true });
  expect(png.color).toBe(true);
  return Array.from({ length: png.width * png.height }, (_, n) => [0, 1, 2].map((c) => png.data[4 * n + c])).flat();
}

test('--ramp writes an RGB image: headless-gl and --cpu both give the CPU colour stage within one step', () => {
  const bake = { variant: 'cellular3D', output: 'F2-F1', width: 24, height: 16, scale: 1 / 8, offset: [-1, 2], z: 0.5, jitter: 1 };
  const args = ['-f', 'cellular3D', '--output', 'F2-F1', '--size', '24x16', '--scale', '1/8', '--offset', '-1,2', '-z', '0.5', '--ramp', 'magma', '--contrast', '1.5', '--invert'];
  const f32 = Math.fround;
  const expected = [];
  for (let row = 0; row < bake.height; row++) {
    const y = f32(f32((bake.height - 1 - row + 0.5) * f32(bake.scale)) + bake.offset[1]);
    for (let i = 0; i < bake.width; i++) {
      const x = f32(f32((i + 0.5) * f32(bake.scale)) + bake.offset[0]);
      expected.push(...colorBytes(cpu.outputValue(bake.output, cpu.cellular3D([x, y, bake.z], bake.jitter)), { ramp: 'magma', contrast: 1.5, invert: true }));
    }
  }
  const here = freshFolder();
  for (const [name, extra] of [['gl.png', []], ['cpu.png', ['--cpu']]]) {
    const { status, stderr } = run([...extra, ...args, join(here, name)]);
    expect(status, stderr).toBe(0);
    expect(stderr).toContain(extra.length ? 'with the CPU reference' : 'with headless-gl');
    expect(maxDifference(readRgb(join(here, name)), expected), name).toBeLessThanOrEqual(1);
  }
  expect(new Set(expected).size).toBeGreaterThan(50);
});

test.each([
  [['-f', 'cellular2D', '--fractal', 'ridged', '--octaves', '5', '--gain', '0.6', '--metric', 'chebyshev', '--period', '4', '--seed', '3']],
  [['-f', 'cellularPeriodic3D', '--seed', '2', '--metric', 'manhattan', '-z', '0.5', '--output', 'F2-F1']],
  [['-f', 'cellular3DEdge', '--output', 'value', '--fractal', 'fbm', '--lacunarity', '2.5']],
  [['-f', 'cellular2DCell', '--output', 'cell value', '--metric', 'minkowski', '--minkowski', '1.5', '--period', '4,3', '--seed', '5']],
  [['-f', 'cellular3DGrad', '--output', 'shaded', '--period', '5', '--seed', '9', '-z', '0.25']],
  [['-f', 'cellular2DSmooth', '--smoothness', '0.6', '--metric', 'manhattan', '--period', '4,3', '--seed', '5']],
  [['-f', 'cellular3DF3', '--output', 'F3', '--metric', 'minkowski', '--minkowski', '1.2', '--period', '5', '--seed', '9', '-z', '0.25']],
])('%j: headless-gl and --cpu agree within one step', (extra) => {
  const args = ['--size', '32x24', '--scale', '1/8', '--offset', '-3,5', ...extra];
  const here = freshFolder();
  const gl = run([...args, join(here, 'gl.png')]);
  const onCpu = run(['--cpu', ...args, join(here, 'cpu.png')]);
  expect(gl.status, gl.stderr).toBe(0);
  expect(onCpu.status, onCpu.stderr).toBe(0);
  expect(gl.stderr).toContain('with headless-gl');
  const [a, b] = [readPng(join(here, 'gl.png')).samples, readPng(join(here, 'cpu.png')).samples];
  expect(maxDifference(a, b)).toBeLessThanOrEqual(1);
  expect(new Set(a).size).toBeGreaterThan(5);
});

test('--metric with a gradient function is a usage error (the gradient is the Euclidean one)', () => {
  const { status, stderr } = run(['-f', 'cellular3DGrad', '--metric', 'chebyshev', join(freshFolder(), 'grad.png')]);
  expect(status).toBe(2);
  expect(stderr).toContain('--metric chebyshev: cellularPeriodic3DGrad takes a period and seed but no metric');
});

test('without a display it says that gl is installed but has no display, and falls back to the CPU reference', () => {
  const file = join(freshFolder(), 'fallback.png');
  const { status, stderr } = run(['--size', '8', file], withoutDisplay());
  expect(status, stderr).toBe(0);
  expect(stderr).toMatch(/headless-gl is installed, but there is no X display to draw on .*; using the CPU reference/);
  expect(stderr).not.toMatch(/not installed/);
  expect(readPng(file).samples).toEqual(expectedSamples({ variant: 'cellular2D', output: 'F1', width: 8, height: 8, scale: 1 / 64, offset: [0, 0], z: 0, jitter: 1, depth: 8 }));
});

test('a large image reports progress on stderr, and --quiet silences it', () => {
  const loud = run(['-f', 'cellular2x2', '--size', '1100x1000', join(freshFolder(), 'large.png')]);
  expect(loud.status, loud.stderr).toBe(0);
  expect(loud.stderr.match(/\d+% \(\d+ of 1000 rows\)/g).length).toBeGreaterThanOrEqual(3);
  const quiet = run(['-q', '-f', 'cellular2x2', '--size', '1100x1000', join(freshFolder(), 'large.png')]);
  expect(quiet.status).toBe(0);
  expect(quiet.stderr).toBe('');
});

test('--quiet is silent on success on both paths, the fallback notice included, but still reports an error', () => {
  for (const [args, env] of [[['--cpu'], process.env], [[], process.env], [[], withoutDisplay()]]) {
    const here = freshFolder();
    const { status, stdout, stderr } = run(['-q', ...args, '--size', '16', join(here, 'quiet.png')], env);
    expect([status, stdout, stderr], args.join(' ')).toEqual([0, '', '']);
    expect(readdirSync(here)).toEqual(['quiet.png']);
  }
  const failed = run(['-q', '--size', '0', join(freshFolder(), 'x.png')]);
  expect(failed.status).toBe(2);
  expect(failed.stderr).toMatch(/--size must be/);
});

describe('bad arguments exit with code 2, a clear message, and no file', () => {
  test.each([
    [['--size', '0'], /--size must be an integer in \[1, 16384\], got "0"/],
    [['--size', '12x'], /--size must be a number/],
    [['--function', 'cellular5D'], /unknown --function "cellular5D"; use one of cellular2D, /],
    [['--output', 'F4'], /unknown --output "F4"; use one of F1, /],
    [['-f', 'cellular2DEdge', '--output', 'F1'], /--output "F1" cannot show cellular2DEdge \(it returns float\); use one of value/],
    [['--jitter', '1.5'], /--jitter must be in \[0, 1\], got "1.5"/],
    [['--scale', '-1'], /--scale must be positive/],
    [['--scale', '1/0'], /--scale must be a number, got "1\/0"/],
    [['--offset', '1'], /--offset takes 2 comma-separated numbers, got "1"/],
    [['--range', '1,0'], /--range needs MIN < MAX/],
    [['--depth', '12'], /--depth must be 8 or 16, got "12"/],
    [['-f', plain, '--seed', '7'], new RegExp(`${plain} takes no --seed`)],
    [['-f', plain, '--period', '4'], new RegExp(`${plain} takes no --period`)],
    [['--frobnicate'], /^webgl-cellular: unknown option --frobnicate\n/],
    [['--sclae', '1/8'], /unknown option --sclae; did you mean --scale\?/],
    [['-x'], /unknown option -x\n/],
    [['--size', '--cpu'], /--size needs a value: N or WxH/],
    [['--cpu=yes'], /--cpu is a switch and takes no value, got "yes"/],
    [['-f', 'cellular2D', '-z', '1'], /-z is the z coordinate of a 3D function, and cellular2D is 2D; the 3D functions: cellular3D, /],
    [['-f', 'cellular3D', '-z', '1e9'], /-z 1000000000: beyond 8388608 \(2\^23\) float32 keeps no fraction of z/],
    [['-f', 'cellular3D', '--w', '1'], /--w is the fourth coordinate of a 4D function, and cellular3D is 3D; the 4D functions: cellular4D/],
    [['-f', 'cellular4D', '--w', '-1e9'], /--w -1000000000: beyond 8388608 \(2\^23\) float32 keeps no fraction of w/],
    [['-f', 'cellular4D', '--w', 'x'], /--w must be a number, got "x"/],
    [['-f', 'cellular2DInt', '--seed', '2147483648'], /--seed must be an integer in \[-2147483648, 2147483647\], got "2147483648"/],
    [['-f', 'cellular2DInt', '--seed', '1.5'], /--seed must be an integer in \[-2147483648, 2147483647\], got "1.5"/],
    [['-f', 'cellular2DInt', '--period', '4'], /cellular2DInt takes no --period/],
    [['-f', 'cellular2x2x2', '--seed', '3'], /cellular2x2x2 takes no --seed; functions that do: .*cellular2DInt.*cellular3DInt.*cellular4D/],
    [['--offset', '1e30,0'], /--offset 1e\+30,0 puts this image at \|P\| up to 1e\+30: beyond 8388608 \(2\^23\) float32 keeps no fraction.*within ±262144 /],
    [['--offset', '0,300000'], /float32, which the GPU and the CPU reference compute in, steps by 2\^-5 there, coarser than a pixel \(--scale 0.015625\).*within ±262144 /],
    [['--scale', '1/1024', '--offset', '20000,0'], /within ±16384 /],
    [['-f', plain, '--metric', 'manhattan'], new RegExp(`${plain} takes no --metric`)],
    [['--metric', 'hamming'], /unknown --metric "hamming"; use one of euclidean, manhattan, chebyshev/],
    [['--minkowski', '0.5'], /--minkowski must be in \[1, 64\], got "0.5"/],
    [['--metric', 'chebyshev', '--minkowski', '3'], /--minkowski is the exponent of the Minkowski metric and cannot go with --metric chebyshev/],
    [['-f', plain, '--minkowski', '3'], new RegExp(`${plain} takes no --minkowski`)],
    [['-f', 'cellular2D', '--smoothness', '0.5'], /cellular2D takes no --smoothness; the smooth F1 functions do: cellular2DSmooth, cellular3DSmooth/],
    [['-f', 'cellular2DSmooth', '--smoothness', '1.5'], /--smoothness must be in \[0, 1\], got "1.5"/],
    [['--octaves', '3'], /--octaves belongs to a fractal sum; add --fractal fbm or ridged/],
    [['--fractal', 'turbulence'], /unknown --fractal "turbulence"; use one of fbm, ridged/],
    [['--fractal', 'fbm', '--octaves', '13'], /--octaves must be an integer in \[1, 12\], got "13"/],
    [['--fractal', 'fbm', '--gain', '0'], /--gain must be greater than 0, got "0"/],
    [['--contrast', '2'], /--contrast shapes a colour ramp; add --ramp grey, /],
    [['--ramp', 'rainbow'], /unknown --ramp "rainbow"; use one of grey, viridis, /],
    [['--ramp', 'magma', '--range', '0,2'], /--range maps values to grey; with --ramp/],
    [['--ramp', 'magma', '--contrast', '-1'], /--contrast must be at least 0, got "-1"/],
  ])('%j', (args, message) => {
    const here = freshFolder();
    const { status, stderr } = run([...args, join(here, 'out.png')]);
    expect(stderr).toMatch(message);
    expect(stderr).toContain('webgl-cellular --help');
    expect(status).toBe(2);
    expect(readdirSync(here)).toEqual([]);
  });

  test.each([
    [[], /no output file/],
    [['a.png', 'b.png'], /one output file, got 2/],
    [['picture.jpg'], /must end in \.png/],
    [[join(folder, 'missing', 'out.png')], /the folder .*missing does not exist/],
  ])('output %j', (args, message) => {
    const { status, stderr } = run(args);
    expect(stderr).toMatch(message);
    expect(status).toBe(2);
  });
});

describe.skipIf(configurable.length === 0)('--seed and --period', () => {
  const variant = configurable[0];
  const bakeTile = (extra) => {
    const file = join(freshFolder(), 'tile.png');
    const { status, stderr } = run(['-f', variant, '--size', '128', '--scale', '1/16', '--offset', '-3,5', ...extra, file]);
    expect(status, stderr).toBe(0);
    return readPng(file).samples;
  };

  test('--period 4 repeats the image every 4 cells (64 pixels), across and down', () => {
    const samples = bakeTile(['--period', '4']);
    for (let row = 0; row < 128; row++) {
      for (let i = 0; i < 64; i++) expect(samples[row * 128 + i]).toBe(samples[row * 128 + i + 64]);
    }
    for (let n = 0; n < 64 * 128; n++) expect(samples[n]).toBe(samples[n + 64 * 128]);
  });

  test('a seed is a different pattern, the same on the GPU and the CPU', () => {
    const seeded = bakeTile(['--seed', '5', '--period', '4']);
    expect(maxDifference(bakeTile(['--cpu', '--seed', '5', '--period', '4']), seeded)).toBeLessThanOrEqual(1);
    expect(maxDifference(bakeTile(['--seed', '6', '--period', '4']), seeded)).toBeGreaterThan(50);
  });

  test.each([
    [['--seed', '17'], /--seed must be an integer in \[0, 16\], got "17"/],
    [['--period', '0'], /--period must be an integer in \[1, 289\], got "0"/],
    [['--period', '2,3,4,5'], /--period takes 1 or \d comma-separated numbers/],
  ])('%j exits 2', (args, message) => {
    const { status, stderr } = run(['-f', variant, ...args, join(freshFolder(), 'out.png')]);
    expect(stderr).toMatch(message);
    expect(status).toBe(2);
  });
});

// The options of what issue 13 added: --w of the 4D functions, any int32 --seed of the
// integer-hash functions, --fractal over a 4D function and the 4D configurable form's
// --period, --seed and --metric: each the same on both paths,
// and each changing the picture.
describe.each([
  ['cellular4D', ['-z', '0.25', '--w', '0.5'], ['-z', '0.25', '--w', '0.75']],
  ['cellular4D', ['--w', '-3.5', '--fractal', 'ridged', '--octaves', '3'], ['--w', '-3.25', '--fractal', 'ridged', '--octaves', '3']],
  ['cellular4D', ['--w', '0.5', '--period', '4,3,5,2', '--seed', '3', '--metric', 'manhattan'], ['--w', '0.5', '--period', '4,3,5,2', '--seed', '4', '--metric', 'manhattan']],
  ['cellular4D', ['--w', '0.5', '--period', '3', '--minkowski', '1.5'], ['--w', '3.5', '--period', '3,3,3,289', '--minkowski', '1.5']],
  ['cellular2DInt', ['--seed', '-2147483648'], ['--seed', '2147483647']],
  ['cellular2x2ExactInt', ['--seed', '12345', '--jitter', '1'], ['--seed', '12346', '--jitter', '1']],
  ['cellular3DInt', ['--seed', '-1', '-z', '0.5'], ['--seed', '2147483647', '-z', '0.5']],
])('%s %j', (variant, extra, other) => {
  const bake = (args) => {
    const file = join(freshFolder(), 'out.png');
    const { status, stderr } = run(['-f', variant, '--size', '48x32', '--scale', '1/8', '--offset', '-3,5', ...args, file]);
    expect(status, stderr).toBe(0);
    return { samples: readPng(file).samples, stderr };
  };

  test('headless-gl and --cpu agree within one step; the other value draws another picture', () => {
    const gl = bake(extra);
    expect(gl.stderr).toContain('with headless-gl');
    const difference = maxDifference(gl.samples, bake(['--cpu', ...extra]).samples);
    expect(difference, `${variant} ${extra.join(' ')}: max difference ${difference} of 255`).toBeLessThanOrEqual(1);
    expect(maxDifference(bake(other).samples, gl.samples)).toBeGreaterThan(50);
  });
});

test('a failed write leaves nothing behind and exits 1', () => {
  const here = freshFolder();
  mkdirSync(join(here, 'taken.png'));
  const { status, stderr } = run(['--cpu', '--size', '4', join(here, 'taken.png')]);
  expect(status).toBe(1);
  expect(stderr).toMatch(/taken\.png/);
  expect(readdirSync(here)).toEqual(['taken.png']);
});

test('a bake stopped by a signal leaves no file', async () => {
  const here = freshFolder();
  const child = spawn(process.execPath, [COMMAND, '--cpu', '-f', 'cellular2x2', '--size', '3000', join(here, 'big.png')]);
  await new Promise((resolve) => child.stderr.on('data', (text) => /%/.test(text) && resolve()));
  child.kill('SIGTERM');
  const code = await new Promise((resolve) => child.on('exit', (status, signal) => resolve(status ?? signal)));
  expect(code).toBe(143);
  expect(readdirSync(here)).toEqual([]);
});
