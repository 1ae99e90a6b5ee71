// The WGSL twins beyond the plain F1/F2 functions, in Chromium's WebGPU against the CPU
// reference, at the jitters, centres and point counts of the GLSL tests that compare the
// same functions (named per block): cell identity, gradients, edges, the integer-hash family
// given as cell + fraction and its hash words, the configurable functions with every
// metric, period and seed, the brute forces, and the fractal sums. Each case prints its
// max |Δ|; where a GLSL test asserts bit for bit, so does this one.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { catalogue, metrics, takesCells, takesIntSeed } from '../src/index.js';
import * as cpu from '../src/cpu/index.js';
import { pcg3d } from '../src/cpu/pcg.js';
import { f32 } from '../src/cpu/float32.js';
import { combineWgsl, fractalWgsl } from '../src/generated/wgsl.js';
import { takesRing } from './ring-taken.js';
import { random, randomPoints } from './random.js';
import { cellsAround, describeDeltas, expectAgreement, measure, pointsAround } from './gpu-compare.js';
import { openWebGPUPage, webgpuAgree, webgpuRun, webgpuSample } from './webgpu-page.js';
import { PERIODS, SETTINGS, borderPairs } from './periodic-settings.js';
import { TIE, swappedTies } from './near-ties.js';
import { FAR_METRICS, shellLowest, shellSmooth } from './far-shells.js';

const TOLERANCE = 1e-5;
let browser;
beforeAll(async () => {
  browser = await openWebGPUPage();
});
afterAll(() => browser?.close());

/** Samples `variant` in WGSL, measures it against the CPU, prints and asserts the max |Δ|. */
const agree = (variant, input, options, label) => webgpuAgree(browser.page, variant, input, options, label, TOLERANCE);

// cell.test.js and gradient.test.js: 4,096 points a case, jitters 0.5 and 1, and F equal to
// the plain function's bit for bit wherever no ring is taken.
const plainOf = { cellular2DCell: 'cellular2D', cellular3DCell: 'cellular3D', cellular2DGrad: 'cellular2D', cellular3DGrad: 'cellular3D' };
describe.each(Object.keys(plainOf))('%s in WGSL', (variant) => {
  const plain = plainOf[variant];
  const components = catalogue[variant].dimension;
  test.each([0, -289, 1e4, 1e5])(`matches the CPU around %d, and F equals the WGSL ${plain} bit for bit`, async (centre) => {
    for (const jitter of [0.5, 1]) {
      const near = pointsAround(components * 131 + Math.abs(centre) + jitter * 10, components, centre, 4096);
      const { gpu, floats, count } = await agree(variant, near, { jitter }, `${variant} around ${centre}, jitter ${jitter}`);
      const plainGpu = await webgpuSample(browser.page, plain, near, { jitter });
      let differing = 0;
      for (let n = 0; n < count; n++) {
        if (takesRing(variant, near.subarray(n * components, (n + 1) * components), jitter)) continue;
        if (gpu[n * floats.length] !== plainGpu[2 * n] || gpu[n * floats.length + 1] !== plainGpu[2 * n + 1]) differing++;
      }
      expect(differing, `${variant} around ${centre}, jitter ${jitter}: F differs from the WGSL ${plain} at ${differing} of ${count} points`).toBe(0);
    }
  });
});

// edge.test.js: 4,096 (2D) and 1,024 (3D) points a case, jitters 0.5 and 1.
describe.each(['cellular2DEdge', 'cellular3DEdge'])('%s in WGSL', (variant) => {
  const components = catalogue[variant].dimension;
  test.each([0, -289, 1e4, 1e5])('matches the CPU around %d', async (centre) => {
    for (const jitter of [0.5, 1]) {
      const near = pointsAround(components * 151 + Math.abs(centre) + jitter * 10, components, centre, components === 2 ? 4096 : 1024);
      await agree(variant, near, { jitter }, `${variant} around ${centre}, jitter ${jitter}`);
    }
  });
});

// integer-hash.test.js: cells around 0, ±10^6, ±10^9 and 2^31 - 5, 16,384 points a case.
const integerVariants = Object.keys(catalogue).filter(takesCells);
describe.each(integerVariants)('%sFromCell(cell, fraction) in WGSL', (variant) => {
  const { dimension: components, defaultJitter } = catalogue[variant];
  const cases = [0, 1e6, -1e6, 1e9, -1e9, 2 ** 31 - 5].flatMap((centre) => [...new Set([0, 0.5, defaultJitter, 1])].map((jitter) => [centre, jitter]));
  test.each(cases)('matches the CPU around cell %d, jitter %d', async (centre, jitter) => {
    const input = cellsAround(Math.abs(centre % 9973) + jitter * 100 + components, components, centre, 128 * 128, 4);
    await agree(variant, input, { jitter }, `${variant} around cell ${centre}, jitter ${jitter}`);
  });
});

// integer-hash.test.js's seeds: any int32 reaches the WGSL Seeded forms bit for bit as on the
// CPU, as cells around 10^9 and points around 0 (16,384 each); seed 0 is the unseeded pattern.
const SEEDS = [1, -1, 123456789, 2 ** 31 - 1, -(2 ** 31)];
describe.each(integerVariants.filter(takesIntSeed))('%sSeeded in WGSL', (variant) => {
  const { dimension: components, defaultJitter } = catalogue[variant];
  const cases = SEEDS.flatMap((seed) => [...new Set([0.5, defaultJitter, 1])].map((jitter) => [seed, jitter]));
  test.each(cases)('matches the CPU at seed %d, jitter %d', async (seed, jitter) => {
    const label = `${variant} seed ${seed}, jitter ${jitter}`;
    await agree(variant, cellsAround(Math.abs(seed % 9973) + jitter * 100, components, 1e9, 128 * 128, 4), { jitter, seed }, `${label}, cells around 10^9`);
    await agree(variant, pointsAround(Math.abs(seed % 997) + jitter * 10, components, 0, 128 * 128), { jitter, seed }, `${label}, points around 0`);
  });
  test('seed 0 is the unseeded pattern, bit for bit', async () => {
    const input = pointsAround(5, components, 0, 128 * 128);
    const plain = await webgpuSample(browser.page, variant, input, { jitter: defaultJitter });
    const zero = await webgpuSample(browser.page, variant, input, { jitter: defaultJitter, seed: 0 });
    const seeded = await webgpuSample(browser.page, variant, input, { jitter: defaultJitter, seed: 1 });
    expect(Array.from(zero)).toEqual(Array.from(plain));
    expect(Array.from(seeded)).not.toEqual(Array.from(plain));
  });
});

test('pcg3d in WGSL equals the CPU hash in all 32 bits, at cells around 0 and ±10^9', async () => {
  const code = `${combineWgsl('cellular3DInt')}
@group(0) @binding(0) var<storage, read> cells: array<i32>;
@group(0) @binding(1) var<storage, read_write> words: array<u32>;
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3u) {
  let n = id.x;
  if (n >= arrayLength(&cells) / 3u) { return; }
  var x = vec3u(u32(cells[3u * n]));
  var y = vec3u(u32(cells[3u * n + 1u]));
  var z = vec3u(u32(cells[3u * n + 2u]));
  cellularPcg3Dv3(&x, &y, &z);
  words[3u * n] = x.x;
  words[3u * n + 1u] = y.x;
  words[3u * n + 2u] = z.x;
}`;
  const cells = [];
  for (const origin of [[-32, -32, 0], [1e9, -1e9, 7], [-1e9, 1e9, -1e9]]) {
    for (let y = 0; y < 64; y++) for (let x = 0; x < 64; x++) cells.push(origin[0] + x, origin[1] + y, origin[2]);
  }
  const count = cells.length / 3;
  const words = new Uint32Array(await webgpuRun(browser.page, code, new Int32Array(cells), count, cells.length * 4));
  const out = new Uint32Array(3);
  let wrong = 0;
  for (let n = 0; n < count; n++) {
    pcg3d(cells[3 * n], cells[3 * n + 1], cells[3 * n + 2], out);
    for (let w = 0; w < 3; w++) if (words[3 * n + w] !== out[w]) wrong++;
  }
  expect(wrong, `pcg3d: ${cells.length} hash words compared, ${wrong} differ between WGSL and the CPU`).toBe(0);
});

// periodic.test.js: the untiled default setting at the default count, then every metric,
// centre and jitter with its own period and seed, 16,384 (2D) and 4,096 (3D) points.
const CENTRES = [0, 289, -289, 1e4, 1e5];
describe.each([
  ['cellular2D', 2, 128 * 128],
  ['cellular3D', 3, 64 * 64],
])('configurable %s in WGSL', (variant, axes, count) => {
  test.each(CENTRES.flatMap((centre) => [0, 0.5, 1].map((jitter) => [centre, jitter])))('matches the CPU around %d, jitter %d, default setting', async (centre, jitter) => {
    const points = pointsAround(Math.abs(centre) * 7 + jitter * 1000 + axes, axes, centre);
    await agree(variant, points, { jitter, configurable: true }, `cellularPeriodic${axes}D around ${centre}, jitter ${jitter}, default setting`);
  });
  const cases = Object.keys(metrics).flatMap((metric) => CENTRES.flatMap((centre, n) => [0.6, 1].map((jitter) => [metric, centre, jitter, SETTINGS[axes][n]])));
  test.each(cases)('matches the CPU: %s around %d, jitter %d, %o', async (metric, centre, jitter, setting) => {
    const points = pointsAround(Math.abs(centre) + jitter * 100 + axes, axes, centre, count);
    const label = `cellularPeriodic${axes}D ${metric} around ${centre}, jitter ${jitter}, period ${setting.period}, seed ${setting.seed}`;
    await agree(variant, points, { jitter, configurable: true, metric, ...setting }, label);
  });
});

// periodic-4d.test.js: cellularPeriodic4D under every metric (and Minkowski p = 1.1, where the
// shells three and four away may be checked), every centre and jitter with its own period and
// seed, 4,096 points; and the same floats at P and P + n × period.
describe('configurable cellular4D in WGSL', () => {
  const options4D = [...Object.keys(metrics).map((metric) => ({ metric })), { metric: 'minkowski', minkowski: 1.1 }];
  const cases = options4D.flatMap((options) => CENTRES.flatMap((centre, n) => [0.6, 1].map((jitter) => [`${options.metric}${options.minkowski ? ` p ${options.minkowski}` : ''}`, centre, jitter, SETTINGS[4][n], options])));
  test.each(cases)('matches the CPU: %s around %d, jitter %d, %o', async (name, centre, jitter, setting, options) => {
    const points = pointsAround(Math.abs(centre) + jitter * 100 + 41, 4, centre, 64 * 64);
    await agree('cellular4D', points, { jitter, configurable: true, ...options, ...setting }, `cellularPeriodic4D ${name} around ${centre}, jitter ${jitter}, period ${setting.period}, seed ${setting.seed}`);
  });
  test.each(Object.keys(metrics))('tiles under %s: equal floats at P and P + 5 × period', async (metric) => {
    const setting = SETTINGS[4][0];
    const points = new Float32Array(pointsAround(61, 4, 0, 1024, 3).map((v) => Math.round(Math.abs(v) * 64) / 64));
    const moved = points.map((v, n) => v + 5 * setting.period[n % 4]);
    const sample = (input) => webgpuSample(browser.page, 'cellular4D', input, { jitter: 1, configurable: true, metric, ...setting });
    expect(Array.from(await sample(moved))).toEqual(Array.from(await sample(points)));
  });
});

// periodic-cell.test.js: the configurable cell functions under every metric (Minkowski: the
// nearest two may swap at a near tie, as in the GLSL test), and the gradients, edges and
// n-sphere radii and the slice (Euclidean only; periodic-rest.test.js), every centre and jitter with its own period and seed.
describe.each([
  ['cellular2DCell', 2, 128 * 128],
  ['cellular3DCell', 3, 64 * 64],
  ['cellular2DGrad', 2, 128 * 128],
  ['cellular3DGrad', 3, 64 * 64],
  ['cellular2DEdge', 2, 128 * 128],
  ['cellular3DEdge', 3, 32 * 32],
  ['cellular2DSphereRadius', 2, 128 * 128],
  ['cellular3DSphereRadius', 3, 32 * 32],
  ['cellularSlice2D', 2, 128 * 128],
])('configurable %s in WGSL', (variant, axes, count) => {
  const taken = catalogue[catalogue[variant].configurable].euclideanOnly ? ['euclidean'] : Object.keys(metrics);
  const cases = taken.flatMap((metric) => CENTRES.flatMap((centre, n) => [0.6, 1].map((jitter) => [metric, centre, jitter, SETTINGS[axes][n]])));
  test.each(cases)('matches the CPU: %s around %d, jitter %d, %o', async (metric, centre, jitter, setting) => {
    const points = pointsAround(Math.abs(centre) + jitter * 100 + axes + 11, axes, centre, count);
    const label = `${catalogue[variant].configurable} ${metric} around ${centre}, jitter ${jitter}, period ${setting.period}, seed ${setting.seed}`;
    if (metric !== 'minkowski') {
      await agree(variant, points, { jitter, configurable: true, metric, ...setting }, label);
      return;
    }
    const options = { jitter, configurable: true, metric, minkowski: 3, ...setting };
    const comparison = measure(await webgpuSample(browser.page, variant, points, options), variant, points, options);
    console.log(describeDeltas(`WGSL ${label}`, comparison));
    expectAgreement(comparison, `WGSL ${label}`, TOLERANCE, ['F1', 'F2']);
    const swapped = swappedTies(comparison, points, axes, catalogue[variant].configurable, { jitter, metric, minkowski: 3, ...setting });
    console.log(`WGSL ${label}: cells named the other way round at ${swapped.count} near ties (F2 - F1 <= ${TIE})`);
    expect(swapped.other, label).toBe(0);
  });
});

// periodic-rest.test.js: the configurable smooth F1 and F3 under every metric (Minkowski
// p = 3 and 1.2), every centre and jitter with its own period and seed; values only, so no tie rule.
describe.each([
  ['cellular2DSmooth', 2, 64 * 64],
  ['cellular3DSmooth', 3, 32 * 32],
  ['cellular2DF3', 2, 128 * 128],
  ['cellular3DF3', 3, 64 * 64],
])('configurable %s in WGSL', (variant, axes, count) => {
  const taken = [...Object.keys(metrics).map((metric) => ({ metric })), { metric: 'minkowski', minkowski: 1.2 }];
  const cases = taken.flatMap((options) => CENTRES.flatMap((centre, n) => [0.6, 1].map((jitter) => [options, centre, jitter, SETTINGS[axes][n]])));
  test.each(cases)('matches the CPU: %o around %d, jitter %d, %o', async (options, centre, jitter, setting) => {
    const points = pointsAround(Math.abs(centre) + jitter * 100 + axes + 41, axes, centre, count);
    const smoothness = catalogue[variant].parameter ? (centre === 0 ? 1 : Math.abs(centre) === 289 ? 0.35 : 0.7) : undefined;
    const label = `${catalogue[variant].configurable} ${options.metric}${options.minkowski ? ` p ${options.minkowski}` : ''} around ${centre}, jitter ${jitter}, period ${setting.period}, seed ${setting.seed}${smoothness === undefined ? '' : `, smoothness ${smoothness}`}`;
    await agree(variant, points, { jitter, configurable: true, ...options, ...setting, smoothness }, label);
  });
});

// periodic.test.js: the pattern at P and at P + n × period is the same, bit for bit.
describe.each([2, 3])('%dD tiles seamlessly in WGSL', (axes) => {
  const variant = axes === 2 ? 'cellular2D' : 'cellular3D';
  test.each(PERIODS[axes].flatMap((period) => Object.keys(metrics).map((metric) => [period, metric])))(
    'period %o, %s: equal values at P and P + n × period on every border',
    async (period, metric) => {
      const pairs = borderPairs(period, random(period.reduce((a, b) => a * 31 + b, axes)));
      const points = new Float32Array(pairs.flat(2));
      const gpu = await webgpuSample(browser.page, variant, points, { jitter: 1, configurable: true, metric, period, seed: 5 });
      let differing = 0;
      for (let n = 0; n < pairs.length; n++) if (gpu[4 * n] !== gpu[4 * n + 2] || gpu[4 * n + 1] !== gpu[4 * n + 3]) differing++;
      expect(differing, `${pairs.length} pairs, ${differing} differ`).toBe(0);
    },
  );
});

// brute-force-glsl.test.js: the noise functions' centres and jitters, the default count.
const bruteForces = Object.keys(catalogue).filter((name) => catalogue[name].role === 'brute force');
describe.each(bruteForces)('%s in WGSL', (variant) => {
  const { dimension: components, defaultJitter } = catalogue[variant];
  const cases = CENTRES.flatMap((centre) => [...new Set([0, 0.5, defaultJitter, 1])].map((jitter) => [centre, jitter]));
  test.each(cases)('matches the CPU around %d, jitter %d', async (centre, jitter) => {
    const points = pointsAround(Math.abs(centre) * 7 + jitter * 1000 + components, components, centre);
    await agree(variant, points, { jitter }, `${variant} around ${centre}, jitter ${jitter}`);
  });
});

// fractal.test.js: fbm and ridged over several bases and settings (64 × 64 points), and one
// octave equal to its basis bit for bit.
/** A compute shader of `fractal` (fbm or ridged) at each point, over `basis`, or the default basis. */
function fractalShader(fractal, dimension, { octaves, lacunarity, gain, jitter }, basis) {
  const name = fractal === 'fbm' ? 'cellularFbm' : 'cellularRidged';
  const vec = `vec${dimension}f`;
  const read = Array.from({ length: dimension }, (_, k) => `points[${dimension}u * n + ${k}u]`).join(', ');
  const call = `${name}${dimension}D(${vec}(${read}), ${jitter.toFixed(9)}, ${octaves}, ${lacunarity.toFixed(9)}, ${gain.toFixed(9)})`;
  return `${basis ? fractalWgsl(name, basis) : combineWgsl(name)}
@group(0) @binding(0) var<storage, read> points: array<f32>;
@group(0) @binding(1) var<storage, read_write> values: array<f32>;
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3u) {
  let n = id.x;
  if (n >= arrayLength(&values)) { return; }
  values[n] = ${call};
}`;
}

const BASES = {
  default: { wgsl: null, cpu2: (p, j) => cpu.cellular2D(p, j)[0], cpu3: (p, j) => cpu.cellular3D(p, j)[0] },
  'F2-F1 of cellular2x2 / cellular3D': {
    wgsl: `${combineWgsl('cellular2x2', 'cellular3D')}
fn cellularFractalBasis2D(P: vec2f, jitter: f32) -> f32 { let F = cellular2x2(P, jitter); return F.y - F.x; }
fn cellularFractalBasis3D(P: vec3f, jitter: f32) -> f32 { let F = cellular3D(P, jitter); return F.y - F.x; }`,
    cpu2: (p, j) => {
      const [a, b] = cpu.cellular2x2(p, j);
      return f32(b - a);
    },
    cpu3: (p, j) => {
      const [a, b] = cpu.cellular3D(p, j);
      return f32(b - a);
    },
  },
  'edge / cell value': {
    wgsl: `${combineWgsl('cellular2DEdge', 'cellular3DCell')}
fn cellularFractalBasis2D(P: vec2f, jitter: f32) -> f32 { return cellular2DEdge(P, jitter); }
fn cellularFractalBasis3D(P: vec3f, jitter: f32) -> f32 { return cellular3DCell(P, jitter).value.x; }`,
    cpu2: (p, j) => cpu.cellular2DEdge(p, j),
    cpu3: (p, j) => cpu.cellular3DCell(p, j).value[0],
  },
};
const FRACTAL_CASES = [
  ['fbm', 2, 'default', { jitter: 1, octaves: 4, lacunarity: 2, gain: 0.5 }],
  ['fbm', 2, 'F2-F1 of cellular2x2 / cellular3D', { jitter: 0.8, octaves: 12, lacunarity: 1.9, gain: 0.7 }],
  ['ridged', 3, 'F2-F1 of cellular2x2 / cellular3D', { jitter: 1, octaves: 5, lacunarity: 1.7, gain: 0.65 }],
  ['fbm', 3, 'default', { jitter: 0.6, octaves: 3, lacunarity: 2.5, gain: 0.4 }],
  ['ridged', 2, 'edge / cell value', { jitter: 1, octaves: 4, lacunarity: 2, gain: 0.5 }],
  ['fbm', 3, 'edge / cell value', { jitter: 1, octaves: 3, lacunarity: 2, gain: 0.6 }],
];

test.each(FRACTAL_CASES)('%s %dD over the %s basis, %o, matches the CPU', async (fractal, dimension, basisName, params) => {
  const count = 64 * 64;
  const points = randomPoints(dimension * 37 + params.octaves, count, dimension, 3, 8);
  const basis = BASES[basisName];
  const shader = fractalShader(fractal, dimension, params, basis.wgsl);
  const values = new Float32Array(await webgpuRun(browser.page, shader, points, count, count * 4));
  const sum = fractal === 'fbm' ? cpu.cellularFbm : cpu.cellularRidged;
  const jitter = f32(params.jitter);
  const cpuBasis = (p) => basis[`cpu${dimension}`](p, jitter);
  const { octaves, lacunarity, gain } = params;
  let max = 0;
  for (let n = 0; n < count; n++) {
    const expected = sum(cpuBasis, Array.from(points.subarray(n * dimension, (n + 1) * dimension)), { octaves, lacunarity, gain });
    max = Math.max(max, Math.abs(values[n] - expected));
  }
  const label = `WGSL ${fractal} ${dimension}D over ${basisName}, ${params.octaves} octaves: ${count} points, max |Δ| ${max.toExponential(2)}`;
  console.log(label);
  expect(max, label).toBeLessThanOrEqual(TOLERANCE);
});

test.each(['fbm', 'ridged'])('%s of one octave is its basis, bit for bit, in WGSL', async (fractal) => {
  const count = 64 * 64;
  const points = randomPoints(5, count, 2, 3, 8);
  const params = { jitter: 1, octaves: 1, lacunarity: 2, gain: 0.5 };
  const summed = new Float32Array(await webgpuRun(browser.page, fractalShader(fractal, 2, params, BASES['F2-F1 of cellular2x2 / cellular3D'].wgsl), points, count, count * 4));
  const plain = await webgpuSample(browser.page, 'cellular2x2', points, { jitter: 1 });
  let differing = 0;
  for (let n = 0; n < count; n++) {
    const value = f32(plain[2 * n + 1] - plain[2 * n]);
    const expected = fractal === 'fbm' ? value : f32(f32(1 - Math.min(Math.max(value, 0), 1)) ** 2);
    if (summed[n] !== expected) differing++;
  }
  expect(differing, `${fractal} of one octave differs from its basis at ${differing} of ${count} points`).toBe(0);
});

// forced-rings.test.js's far shells alone, in the WGSL twins: the function's text with the
// result reset just before that shell's loop and the loop forced, so what comes back is the
// shell's own lowest values (smooth F1 over its points), against the CPU over those cells.
const WGSL_SHELL_3D = 'let shell = (metric == CELLULAR_MANHATTAN || metric == CELLULAR_MINKOWSKI) && ring && compared.x > cellularOutsideBlock3D(Pc, 1.0, jitter);';
const WGSL_SHELL3_4D = 'let shell3 = wide && ring && compared.x > cellularOutsideBlock4D(Pc, 1.0, jitter);';
const WGSL_SHELL4_4D = 'let shell4 = shell3 && compared.x > cellularOutsideBlock4D(Pc, 2.0, jitter);';
describe.each([
  ['cellular3D', 'the shell three away', [[WGSL_SHELL_3D, 'let shell = true; compared = vec2f(10000.0);']], shellLowest('cellularPeriodic3D', 3, 2)],
  ['cellular4D', 'the shell three away', [[WGSL_SHELL3_4D, 'let shell3 = true; compared = vec2f(10000.0);'], [WGSL_SHELL4_4D, 'let shell4 = false;']], shellLowest('cellularPeriodic4D', 3, 2)],
  ['cellular4D', 'the shell four away', [[WGSL_SHELL3_4D, 'let shell3 = false;'], [WGSL_SHELL4_4D, 'let shell4 = true; compared = vec2f(10000.0);']], shellLowest('cellularPeriodic4D', 4, 2)],
  [
    'cellular3DF3',
    'the shell three away',
    [['let shell = (metric == CELLULAR_MANHATTAN || metric == CELLULAR_MINKOWSKI) && ring && F.x > cellularOutsideBlock3D(Pc, 1.0, jitter);', 'let shell = true; F = vec3f(10000.0);']],
    shellLowest('cellularPeriodic3DF3', 3, 3),
  ],
  [
    'cellular3DSmooth',
    'the shell three away',
    [['let shell = (metric == CELLULAR_MANHATTAN || metric == CELLULAR_MINKOWSKI) && nearest > cellularOutsideBlock3D(Pc, 1.0, jitter);', 'let shell = true; nearest = 100.0; sum = 0.0;']],
    shellSmooth('cellularPeriodic3DSmooth', 3),
  ],
])('configurable %s in WGSL, %s alone', (variant, shell, replacements, reference) => {
  const drawn = catalogue[variant].configurable;
  const { dimension, returns } = catalogue[drawn];
  const stride = { vec2: 2, vec3: 3, float: 1 }[returns];
  const source = replacements.reduce((text, [from, to]) => {
    if (!text.includes(from)) throw new Error(`${drawn}: no line "${from}" to patch`);
    return text.replace(from, to);
  }, combineWgsl(drawn));
  test.each(FAR_METRICS.map((options) => [`${options.metric}${options.minkowski ? ` p ${options.minkowski}` : ''}`, options]))('matches the CPU over that shell\'s cells, %s', async (name, options) => {
    for (const n of [0, 3]) {
      const setting = SETTINGS[dimension][n];
      for (const jitter of [0.6, 1]) {
        const count = dimension === 3 ? 1024 : 256;
        const points = pointsAround(n * 31 + jitter * 10 + dimension, dimension, n === 0 ? 0 : 1e4, count);
        const smoothness = drawn.endsWith('Smooth') ? 0.6 : undefined;
        const vec = `vec${dimension}f`;
        const read = Array.from({ length: dimension }, (_, k) => `points[${dimension}u * n + ${k}u]`).join(', ');
        const metricArgs = `${options.metric === 'manhattan' ? 'CELLULAR_MANHATTAN' : 'CELLULAR_MINKOWSKI'}, ${f32(options.minkowski ?? 3).toPrecision(9)}`;
        const own = smoothness === undefined ? '' : `${smoothness.toFixed(9)}, `;
        const call = `${drawn}(${vec}(${read}), ${vec}(${setting.period.map((v) => v.toFixed(1)).join(', ')}), ${setting.seed.toFixed(1)}, ${own}${jitter.toFixed(9)}, ${metricArgs})`;
        const write = stride === 1 ? '  values[n] = r;' : Array.from({ length: stride }, (_, k) => `  values[${stride}u * n + ${k}u] = r[${k}];`).join('\n');
        const code = `${source}
@group(0) @binding(0) var<storage, read> points: array<f32>;
@group(0) @binding(1) var<storage, read_write> values: array<f32>;
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3u) {
  let n = id.x;
  if (n >= ${count}u) { return; }
  let r = ${call};
${write}
}`;
        const gpu = new Float32Array(await webgpuRun(browser.page, code, points, count, count * stride * 4));
        const comparison = measure(gpu, variant, points, { jitter, configurable: true, ...options, ...setting, smoothness }, reference);
        const label = `WGSL ${drawn} ${name} ${shell} alone, period ${setting.period}, seed ${setting.seed}, jitter ${jitter}`;
        console.log(describeDeltas(label, comparison));
        expectAgreement(comparison, label, TOLERANCE);
      }
    }
  });
});
