// cellularPeriodic2DSmooth/3DSmooth and cellularPeriodic2DF3/3DF3, the configurable
// counterparts of the smooth F1 and F3 functions: the GPU matches the CPU reference under
// every metric, period and seed; smoothness 0 is the configurable pair's F1 and F3's F1 and F2
// are its F1 and F2, bit for bit; F1 is the brute force's; the values tile with the period;
// the smooth error stays within its per-metric bound against a wide sum; bad options are
// CellularErrors. cellularPeriodic2DSphereRadius/3DSphereRadius (period and seed, Euclidean
// only): the GPU matches the CPU, the radius is half the distance from the nearest point to
// its nearest neighbour over a wide search, it tiles, and another metric is refused.
import { afterAll, describe, expect, test } from 'vitest';
import { metrics } from '../src/index.js';
import * as cpu from '../src/cpu/index.js';
import { webgl2 } from './gl.js';
import { compare, describeDeltas, disposeSamplers, expectAgreement, pointsAround, sampler } from './gpu-compare.js';
import { CellularError } from '../src/checks.js';
import { SETTINGS } from './periodic-settings.js';
import { smoothF1Wide, smoothErrorBound, reachesShellThree } from '../src/cpu/smooth.js';
import { tiledFamily } from '../src/cpu/families.js';
import { cellDelta, cellOf } from '../src/cpu/nearest-cells.js';
import { offsetsWithin } from '../src/cpu/smooth.js';
import { metricCode } from '../src/cpu/metric.js';
import { randomPoints } from './random.js';

const TOLERANCE = 1e-5;
const CENTRES = [0, 289, -289, 1e4, 1e5];
// Minkowski at p = 1.2 as well as the default 3: below 1.37 the 3D searches take the shell three cubes away.
const METRICS = [...Object.keys(metrics).map((metric) => ({ metric })), { metric: 'minkowski', minkowski: 1.2 }];
const label = (options) => `${options.metric}${options.minkowski ? ` p ${options.minkowski}` : ''}`;

afterAll(disposeSamplers);

const CASES = [
  ['cellular2DSmooth', 'cellularPeriodic2DSmooth', 2, 64 * 64],
  ['cellular3DSmooth', 'cellularPeriodic3DSmooth', 3, 32 * 32],
  ['cellular2DF3', 'cellularPeriodic2DF3', 2, 128 * 128],
  ['cellular3DF3', 'cellularPeriodic3DF3', 3, 64 * 64],
];

describe.each(CASES)('configurable %s (%s)', (variant, drawn, axes, count) => {
  const smooth = drawn.endsWith('Smooth');
  const cases = METRICS.flatMap((options) => CENTRES.flatMap((centre, n) => [0.6, 1].map((jitter) => [options, centre, jitter, SETTINGS[axes][n]])));

  test.each(cases)('GPU vs CPU: %o around %d, jitter %d, %o', (options, centre, jitter, setting) => {
    const points = pointsAround(Math.abs(centre) + jitter * 100 + axes + 41, axes, centre, count);
    const smoothness = smooth ? (centre === 0 ? 1 : Math.abs(centre) === 289 ? 0.35 : 0.7) : undefined;
    const comparison = compare(webgl2(), variant, points, { jitter, configurable: true, ...options, ...setting, smoothness });
    const what = `${drawn} ${label(options)} around ${centre}, jitter ${jitter}, period ${setting.period}, seed ${setting.seed}${smooth ? `, smoothness ${smoothness}` : ''}`;
    console.log(describeDeltas(what, comparison));
    expectAgreement(comparison, what, TOLERANCE);
  });

  const distances = smooth ? drawn.replace('Smooth', '') : drawn.replace('F3', '');
  test.each(METRICS)(`CPU: ${smooth ? 'smoothness 0 is' : 'F1 and F2 are'} ${distances}'s bit for bit, F1 the brute force's, %o`, (options) => {
    const points = pointsAround(axes * 7 + 13, axes, 0, axes === 2 ? 2048 : 512, 100);
    for (let k = 0; k < points.length / axes; k++) {
      const all = { ...options, ...SETTINGS[axes][k % SETTINGS[axes].length] };
      const p = Array.from(points.subarray(k * axes, (k + 1) * axes));
      const pair = cpu[distances](p, 1, all);
      if (smooth) expect(cpu[drawn](p, 1, { ...all, smoothness: 0 }), `${drawn} at ${p}`).toBe(pair[0]);
      else {
        const F = cpu[drawn](p, 1, all);
        expect(F.slice(0, 2), `${drawn} at ${p}`).toEqual(pair);
        expect(F[2]).toBeGreaterThanOrEqual(F[1]);
      }
      expect(pair[0]).toBe(cpu.bruteForce(distances, p, 1, all)[0]);
    }
  });

  test('the values tile: P and P + n × period give the same result', () => {
    for (const setting of SETTINGS[axes]) {
      for (let k = 0; k < 32; k++) {
        // Points on a 1/64 grid stay exact when a period is added.
        const p = Array.from({ length: axes }, (_, axis) => (((k * 37 + axis * 11) % 64) / 64) * Math.min(setting.period[axis], 8));
        const q = p.map((v, axis) => v + (k % 3 === 0 ? -2 : 3) * setting.period[axis]);
        const options = { ...setting, metric: k % 2 ? 'manhattan' : 'euclidean', ...(smooth ? { smoothness: 0.5 } : {}) };
        expect(cpu[drawn](q, 1, options), `${drawn} at ${p} and ${q}`).toEqual(cpu[drawn](p, 1, options));
      }
    }
  });

  test('bad options are CellularErrors, on the CPU and in the WebGL2 sampler', () => {
    const p = Array(axes).fill(0.5);
    const bad = [{ period: Array(axes).fill(0) }, { period: Array(axes).fill(2.5) }, { seed: 17 }, { seed: -1 }, { metric: 'taxicab' }, { metric: 'minkowski', minkowski: 0.5 }, { bogus: 1 }, ...(smooth ? [{ smoothness: 1.5 }, { smoothness: -0.1 }] : [{ smoothness: 0.5 }])];
    for (const options of bad) expect(() => cpu[drawn](p, 1, options), JSON.stringify(options)).toThrow(CellularError);
    const gpu = sampler(webgl2(), variant, { configurable: true });
    expect(() => gpu.sample(new Float32Array(axes), { jitter: 1, seed: 17 })).toThrow(CellularError);
    expect(() => gpu.sample(new Float32Array(axes), { jitter: 1, period: Array(axes).fill(290) })).toThrow(CellularError);
    if (smooth) expect(() => gpu.sample(new Float32Array(axes), { jitter: 1, smoothness: 2 })).toThrow(CellularError);
    expect(() => sampler(webgl2(), variant, { configurable: true, metric: 'taxicab' })).toThrow(CellularError);
  });
});

// Smooth F1's bound under each metric: every metric is at least the one-axis distance, so the
// plain functions' bound holds with the metric's F1 (from shell 4 out where the 3D form summed shell 3).
const WIDE = 4;
const ROUNDING = 1e-6;
describe.each([
  ['cellularPeriodic2DSmooth', 2, 1500],
  ['cellularPeriodic3DSmooth', 3, 200],
])('%s against a wide sum', (drawn, axes, count) => {
  test.each(METRICS.flatMap((options) => [0.25, 1].map((smoothness) => [options, smoothness])))('%o, smoothness %d, jitter 1: within the per-point bound', (options, smoothness) => {
    const setting = SETTINGS[axes][3];
    const configured = { family: tiledFamily(setting.period, setting.seed), metric: metricCode(options.metric, options.minkowski ?? 3) };
    const points = randomPoints(axes * 100 + smoothness * 10 + count, count, axes, 0, 300);
    let worstError = 0;
    let worstBound = 0;
    let shells = 0;
    for (let n = 0; n < count; n++) {
      const p = Array.from(points.subarray(n * axes, (n + 1) * axes));
      const wide = smoothF1Wide(p, 1, smoothness, WIDE, configured);
      // The 3D form sums shell 3 where the 5-wide nearest exceeds its bound (cellular-outside.glsl);
      // there the cells left out start at shell 4. Counted as summed only well clear of the bound:
      // the shell-3 bound is the larger, so it serves wherever the choice is unsure.
      const lean = Math.max(...p.map((v) => Math.abs(v - Math.floor(v) - 0.5)));
      const summed = reachesShellThree(axes, configured.metric) && smoothF1Wide(p, 1, smoothness, 2, configured).F1 > 3 - 3 / 7 - lean + 1e-4;
      if (summed) shells++;
      const bound = smoothErrorBound(p, 1, smoothness, summed ? 3 : 2, wide.F1);
      const error = cpu[drawn](p, 1, { ...options, ...setting, smoothness }) - wide.value;
      expect(error, `at ${p}`).toBeGreaterThanOrEqual(-ROUNDING);
      expect(error, `at ${p}`).toBeLessThanOrEqual(bound + smoothErrorBound(p, 1, smoothness, WIDE, wide.F1) + ROUNDING);
      worstError = Math.max(worstError, Math.abs(error));
      worstBound = Math.max(worstBound, bound);
    }
    console.log(`${drawn} ${label(options)} smoothness ${smoothness}: ${count} points, max |block − 9-wide| ${worstError.toExponential(2)}, largest proven bound ${worstBound.toExponential(2)}; shell 3 summed at ${shells}`);
  });
});

// The n-sphere radius tiled and seeded: Euclidean only, so every centre and jitter with its own period and seed.
describe.each([
  ['cellular2DSphereRadius', 'cellularPeriodic2DSphereRadius', 2, 128 * 128],
  ['cellular3DSphereRadius', 'cellularPeriodic3DSphereRadius', 3, 32 * 32],
])('configurable %s (%s)', (variant, drawn, axes, count) => {
  const cases = CENTRES.flatMap((centre, n) => [0.6, 1].map((jitter) => [centre, jitter, SETTINGS[axes][n]]));
  test.each(cases)('GPU vs CPU around %d, jitter %d, %o', (centre, jitter, setting) => {
    const points = pointsAround(Math.abs(centre) + jitter * 100 + axes + 53, axes, centre, count);
    const comparison = compare(webgl2(), variant, points, { jitter, configurable: true, ...setting });
    const what = `${drawn} around ${centre}, jitter ${jitter}, period ${setting.period}, seed ${setting.seed}`;
    console.log(describeDeltas(what, comparison));
    expectAgreement(comparison, what, TOLERANCE);
  });

  test('CPU: the radius is half the distance from the nearest point to its nearest neighbour among the 7-wide (7x7x7) cells about it', () => {
    const points = pointsAround(axes * 7 + 17, axes, 0, axes === 2 ? 1024 : 256, 100);
    const around = offsetsWithin(axes, 3).filter((c) => c.some((v) => v !== 0));
    let worst = 0;
    for (let k = 0; k < points.length / axes; k++) {
      const setting = SETTINGS[axes][k % SETTINGS[axes].length];
      const jitter = k % 2 ? 1 : 0.6;
      const family = tiledFamily(setting.period, setting.seed);
      const p = Array.from(points.subarray(k * axes, (k + 1) * axes));
      const { pi, pf } = cellOf(p, family);
      const cell = cpu[drawn.replace('SphereRadius', 'Cell')](p, jitter, setting);
      const A = cell.nearest.map((v, axis) => Math.floor(v) - Math.floor(p[axis]));
      const a = cellDelta(pi, pf, A, Math.fround(jitter), family);
      const nearestOther = Math.min(...around.map((c) => Math.hypot(...cellDelta(pi, pf, c.map((v, axis) => v + A[axis]), Math.fround(jitter), family).map((b, axis) => b - a[axis]))));
      worst = Math.max(worst, Math.abs(cpu[drawn](p, jitter, setting) - nearestOther / 2));
    }
    expect(worst, `${drawn}: max |radius - wide search| ${worst.toExponential(2)}`).toBeLessThan(1e-6);
  });

  test('the radius tiles: P and P + n × period give the same value', () => {
    for (const setting of SETTINGS[axes]) {
      for (let k = 0; k < 32; k++) {
        const p = Array.from({ length: axes }, (_, axis) => (((k * 37 + axis * 11) % 64) / 64) * Math.min(setting.period[axis], 8));
        const q = p.map((v, axis) => v + (k % 3 === 0 ? -2 : 3) * setting.period[axis]);
        expect(cpu[drawn](q, 1, setting), `${drawn} at ${p} and ${q}`).toBe(cpu[drawn](p, 1, setting));
      }
    }
  });

  test('a metric other than Euclidean, and a bad period or seed, are CellularErrors, on the CPU and in the WebGL2 helpers', () => {
    const p = Array(axes).fill(0.5);
    for (const metric of ['manhattan', 'chebyshev', 'minkowski']) {
      expect(() => cpu[drawn](p, 1, { metric }), metric).toThrow(/exactness proof is the Euclidean distance's; metric must be "euclidean"/);
      expect(() => sampler(webgl2(), variant, { configurable: true, metric }), metric).toThrow(CellularError);
    }
    for (const options of [{ period: Array(axes).fill(0) }, { seed: 17 }, { smoothness: 0.5 }]) expect(() => cpu[drawn](p, 1, options), JSON.stringify(options)).toThrow(CellularError);
    expect(() => cpu[drawn](p, 1, { metric: 'euclidean', period: Array(axes).fill(4), seed: 3 })).not.toThrow();
  });
});

// The slice tiled and seeded: Euclidean only; F1 proven exact by the ring two cells away.
describe('configurable cellularSlice2D (cellularPeriodicSlice2D)', () => {
  const drawn = 'cellularPeriodicSlice2D';
  const cases = CENTRES.flatMap((centre, n) => [0.6, 1].map((jitter) => [centre, jitter, SETTINGS[2][n]]));
  test.each(cases)('GPU vs CPU around %d, jitter %d, %o', (centre, jitter, setting) => {
    const points = pointsAround(Math.abs(centre) + jitter * 100 + 67, 2, centre, 128 * 128);
    const comparison = compare(webgl2(), 'cellularSlice2D', points, { jitter, configurable: true, ...setting });
    const what = `${drawn} around ${centre}, jitter ${jitter}, period ${setting.period}, seed ${setting.seed}`;
    console.log(describeDeltas(what, comparison));
    expectAgreement(comparison, what, TOLERANCE);
  });

  test('CPU: F1 is the brute force\'s at every jitter tried', () => {
    const points = pointsAround(71, 2, 0, 4096, 100);
    for (let k = 0; k < 4096; k++) {
      const setting = SETTINGS[2][k % SETTINGS[2].length];
      const jitter = [0.3, 0.6, 1][k % 3];
      const p = Array.from(points.subarray(2 * k, 2 * k + 2));
      expect(cpu[drawn](p, jitter, setting)[0], `at ${p}`).toBe(cpu.bruteForce(drawn, p, jitter, setting)[0]);
    }
  });

  test('the values tile, and a metric or a bad period or seed is a CellularError', () => {
    for (const setting of SETTINGS[2]) {
      for (let k = 0; k < 32; k++) {
        const p = Array.from({ length: 2 }, (_, axis) => (((k * 37 + axis * 11) % 64) / 64) * Math.min(setting.period[axis], 8));
        const q = p.map((v, axis) => v + (k % 3 === 0 ? -2 : 3) * setting.period[axis]);
        expect(cpu[drawn](q, 1, setting), `at ${p} and ${q}`).toEqual(cpu[drawn](p, 1, setting));
      }
    }
    for (const metric of ['manhattan', 'chebyshev', 'minkowski']) {
      expect(() => cpu[drawn]([0.5, 0.5], 1, { metric }), metric).toThrow(/exactness proof is the Euclidean distance's/);
      expect(() => sampler(webgl2(), 'cellularSlice2D', { configurable: true, metric }), metric).toThrow(CellularError);
    }
    for (const options of [{ period: [0, 3] }, { seed: 17 }]) expect(() => cpu[drawn]([0.5, 0.5], 1, options)).toThrow(CellularError);
  });
});
