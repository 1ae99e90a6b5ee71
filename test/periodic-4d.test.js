// cellularPeriodic4D, the configurable counterpart of cellular4D: the GPU matches the CPU
// reference under every metric, period and seed; F1 is the brute force's over the 9^4 cells
// around P (every point that could be nearer under any metric: README, Accuracy, argument 1);
// the pattern tiles with the period; bad periods, seeds and metrics are CellularErrors.
import { spawnSync } from 'node:child_process';
import { afterAll, describe, expect, test } from 'vitest';
import { createCellularRenderer, createFloatTarget, metrics } from '../src/index.js';
import { cellularPeriodic4D as glsl } from '../src/generated/glsl.js';
import * as cpu from '../src/cpu/index.js';
import { catalogue } from '../src/catalogue.js';
import { CellularError } from '../src/checks.js';
import { tiledFamily } from '../src/cpu/families.js';
import { search4D } from '../src/cpu/search4D.js';
import { outsideBound } from '../src/cpu/exact-search.js';
import { metricCode } from '../src/cpu/metric.js';
import { webgl2 } from './gl.js';
import { compare, describeDeltas, disposeSamplers, expectAgreement, pointsAround, sampler } from './gpu-compare.js';
import { SETTINGS } from './periodic-settings.js';

const TOLERANCE = 1e-5;
const CENTRES = [0, 289, -289, 1e4, 1e5];
// Minkowski at p = 1.1 as well as the default 3: below 1.73 the search may need the shell
// three cells away, below 1.16 the shell four away.
const METRICS = [...Object.keys(metrics).map((metric) => ({ metric })), { metric: 'minkowski', minkowski: 1.1 }];
const COUNT = 64 * 64;
// The widest search that can matter: every point 5 or more cells away along an axis is at
// least 5 - 13/14 = 4.07 from P, beyond F1's largest value under any metric (3.70, Manhattan).
const WIDE = Object.freeze({ from: -4, to: 4, quadrant: false, rings: 0, provenFrom: 0 });

afterAll(disposeSamplers);

const label = (options) => `${options.metric}${options.minkowski ? ` p ${options.minkowski}` : ''}`;

/** How many of the points take each shell beyond the block (2, 3 and 4 cells away), as the GLSL and the CPU decide it. */
function shellsTaken(points, jitter, options) {
  const { block } = catalogue.cellularPeriodic4D;
  const taken = [0, 0, 0];
  for (let n = 0; n < points.length / 4; n++) {
    const p = Array.from(points.subarray(4 * n, 4 * n + 4));
    const fraction = p.map((v) => Math.fround(v - Math.floor(v)));
    const [f1] = cpu.cellularPeriodic4D(p, jitter, options);
    for (let ring = 0; ring < block.rings && f1 > outsideBound(block, ring, fraction, Math.fround(jitter)); ring++) taken[ring]++;
  }
  return taken;
}

describe('configurable cellular4D (cellularPeriodic4D)', () => {
  const cases = METRICS.flatMap((options) => CENTRES.flatMap((centre, n) => [0.6, 1].map((jitter) => [label(options), centre, jitter, SETTINGS[4][n], options])));

  test.each(cases)('GPU vs CPU: %s around %d, jitter %d, %o', (name, centre, jitter, setting, options) => {
    const points = pointsAround(Math.abs(centre) + jitter * 100 + 41, 4, centre, COUNT);
    const comparison = compare(webgl2(), 'cellular4D', points, { jitter, configurable: true, ...options, ...setting });
    const what = `cellularPeriodic4D ${name} around ${centre}, jitter ${jitter}, period ${setting.period}, seed ${setting.seed}`;
    console.log(`${describeDeltas(what, comparison)}; shells 2, 3, 4 taken at ${shellsTaken(points, jitter, { ...options, ...setting }).join(', ')} points`);
    expectAgreement(comparison, what, TOLERANCE);
  });

  test.each(METRICS.map((options) => [label(options), options]))('CPU: F1 is the brute force\'s over the 9^4 cells around P, %s', (name, options) => {
    const points = pointsAround(53, 4, 0, 1024, 100);
    for (const [n, setting] of SETTINGS[4].entries()) {
      const family = tiledFamily(setting.period, setting.seed);
      const code = metricCode(options.metric, options.minkowski ?? 3);
      for (let k = n; k < 1024; k += SETTINGS[4].length) {
        const p = Array.from(points.subarray(4 * k, 4 * k + 4), Math.fround);
        const cell = p.map(Math.floor);
        const fraction = p.map((v, axis) => Math.fround(v - cell[axis]));
        for (const jitter of [0.6, 1]) {
          const F = cpu.cellularPeriodic4D(p, jitter, { ...options, ...setting });
          expect(F[0], `${name} at ${p}, jitter ${jitter}, ${JSON.stringify(setting)}`).toBe(search4D(family, code, cell, fraction, jitter, WIDE)[0]);
        }
      }
    }
  });

  test('the pattern tiles: P and P + n × period see the same F1 and F2, under every metric', () => {
    for (const options of METRICS) {
      for (const setting of SETTINGS[4]) {
        for (let k = 0; k < 32; k++) {
          // Points on a 1/64 grid stay exact when whole periods are added.
          const p = Array.from({ length: 4 }, (_, axis) => (((k * 37 + axis * 11) % 64) / 64) * Math.min(setting.period[axis], 8));
          const q = p.map((v, axis) => v + (k % 3 === 0 ? -2 : 3) * setting.period[axis]);
          const all = { ...options, ...setting };
          expect(cpu.cellularPeriodic4D(q, 1, all), `${label(options)} at ${p} and ${q}, ${JSON.stringify(setting)}`).toEqual(cpu.cellularPeriodic4D(p, 1, all));
        }
      }
    }
  });

  test('the GPU tiles too: a tile and the tile moved by whole periods give the same floats', () => {
    const setting = SETTINGS[4][0];
    const points = new Float32Array(pointsAround(61, 4, 0, 1024, 3).map((v) => Math.round(Math.abs(v) * 64) / 64));
    const moved = points.map((v, n) => v + 5 * setting.period[n % 4]);
    const gpu = sampler(webgl2(), 'cellular4D', { configurable: true, metric: 'manhattan' });
    expect(Array.from(gpu.sample(moved, { jitter: 1, ...setting }))).toEqual(Array.from(gpu.sample(points, { jitter: 1, ...setting })));
  });

  test('the WebGL2 renderer draws what the CPU computes, and a period in w repeats the picture', () => {
    const gl = webgl2();
    const setting = { period: [4, 3, 5, 2], seed: 6 };
    const renderer = createCellularRenderer(gl, { variant: 'cellular4D', output: 'F1', configurable: true, metric: 'chebyshev' });
    const target = createFloatTarget(gl, 32, 32);
    // A power-of-two scale keeps every pixel centre exact in float32.
    const view = { scale: 1 / 8, offset: [3, -2], z: 0.75, jitter: 0.9, target, ...setting };
    const draw = (w) => {
      renderer.render({ ...view, w });
      return Array.from(target.read()).filter((_, n) => n % 4 === 0);
    };
    const first = draw(0.25);
    let max = 0;
    first.forEach((value, n) => {
      const p = [((n % 32) + 0.5) / 8 + 3, (Math.floor(n / 32) + 0.5) / 8 - 2, 0.75, 0.25];
      max = Math.max(max, Math.abs(value - cpu.cellularPeriodic4D(p, 0.9, { metric: 'chebyshev', ...setting })[0]));
    });
    console.log(`cellularPeriodic4D chebyshev renderer vs CPU: 1024 pixels, max |Δ| F1 ${max.toExponential(2)}`);
    expect(max).toBeLessThanOrEqual(TOLERANCE);
    expect(draw(4.25)).toEqual(first);
    expect(draw(1.25)).not.toEqual(first);
    renderer.dispose();
    target.dispose();
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });

  test.each(['CELLULAR_MANHATTAN', 'CELLULAR_CHEBYSHEV', 'CELLULAR_MINKOWSKI'])('compiles under %s as GLSL ES 3.00 and 1.00 (glslangValidator)', (metric) => {
    const call = 'vec4(cellularPeriodic4D(vec4(1.5), vec4(3.0), 2.0, 0.8), 0.0, 1.0)';
    for (const [version, main] of [['300 es', `out vec4 color;\nvoid main() { color = ${call}; }`], ['100', `void main() { gl_FragColor = ${call}; }`]]) {
      const source = `#version ${version}\nprecision highp float;\n#define CELLULAR_METRIC ${metric}\n${glsl}\n${main}\n`;
      const { status, stdout, error } = spawnSync('glslangValidator', ['--stdin', '-S', 'frag'], { input: source, encoding: 'utf8' });
      expect(error, 'the test needs glslangValidator (Debian: glslang-tools)').toBeUndefined();
      expect(status, `${metric}, GLSL ${version}: ${stdout}`).toBe(0);
    }
  });

  test('bad periods, seeds and metrics are CellularErrors, on the CPU and in the WebGL2 sampler', () => {
    const p = [0.5, 0.5, 0.5, 0.5];
    const bad = [
      [{ period: [4, 4, 4] }, /period must be 4 integers in \[1, 289\]/],
      [{ period: [4, 4, 4, 0] }, /period\[3\]/],
      [{ period: [4, 4, 4, 290] }, /period\[3\]/],
      [{ period: [4, 4, 4, 2.5] }, /period\[3\]/],
      [{ seed: 17 }, /seed/],
      [{ seed: -1 }, /seed/],
      [{ metric: 'cosine' }, /metric/],
      [{ metric: 'minkowski', minkowski: 0.5 }, /minkowski/i],
      [{ metric: 'euclidean', minkowski: 2 }, /minkowski/i],
    ];
    for (const [options, message] of bad) {
      expect(() => cpu.cellularPeriodic4D(p, 1, options), JSON.stringify(options)).toThrow(CellularError);
      expect(() => cpu.cellularPeriodic4D(p, 1, options), JSON.stringify(options)).toThrow(message);
    }
    const gpu = sampler(webgl2(), 'cellular4D', { configurable: true });
    const points = new Float32Array(p);
    expect(() => gpu.sample(points, { period: [4, 4, 4] })).toThrow(CellularError);
    expect(() => gpu.sample(points, { period: [4, 4, 4, 300] })).toThrow(CellularError);
    expect(() => gpu.sample(points, { seed: 17 })).toThrow(CellularError);
    expect(() => sampler(webgl2(), 'cellular4D', { configurable: true, metric: 'cosine' })).toThrow(CellularError);
    expect(() => sampler(webgl2(), 'cellular4D', { configurable: true, metric: 'minkowski', minkowski: 0.5 })).toThrow(CellularError);
    expect(() => cpu.cellular4D(p, 1, { period: [4, 4, 4, 4] })).toThrow(/cellularPeriodic4D/);
  });
});
