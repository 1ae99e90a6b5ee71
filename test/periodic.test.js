// cellularPeriodic2D and cellularPeriodic3D: the GPU matches the CPU reference for every
// metric, period and seed, and the pattern repeats exactly with the period on every border.
import { afterAll, describe, expect, test } from 'vitest';
import { createCellularSampler, metrics } from '../src/index.js';
import * as cpu from '../src/cpu/index.js';
import { wrap } from '../src/cpu/tiling.js';
import { webgl2 } from './gl.js';
import { random, randomPoints } from './random.js';

const TOLERANCE = 1e-5;
const CENTRES = [0, 289, -289, 1e4, 1e5];
const SETTINGS = {
  2: [
    { period: [3, 5], seed: 0 },
    { period: [16, 16], seed: 1 },
    { period: [289, 289], seed: 9 },
    { period: [100, 37], seed: 16 },
    { period: [1, 289], seed: 7 },
  ],
  3: [
    { period: [3, 5, 7], seed: 0 },
    { period: [16, 16, 16], seed: 1 },
    { period: [289, 289, 289], seed: 9 },
    { period: [100, 37, 2], seed: 16 },
    { period: [1, 289, 64], seed: 7 },
  ],
};

const samplers = {};
afterAll(() => Object.values(samplers).forEach((s) => s.dispose()));

function sampler(variant, metric) {
  return (samplers[`${variant} ${metric}`] ??= createCellularSampler(webgl2(), { variant, configurable: true, metric }));
}

const evaluate = (p, jitter, options) => (p.length === 3 ? cpu.cellularPeriodic3D : cpu.cellularPeriodic2D)(p, jitter, options);

describe.each([
  ['cellular2D', 2, 128],
  ['cellular3D', 3, 64],
])('configurable %s on the GPU matches the CPU reference', (variant, axes, side) => {
  const cases = Object.keys(metrics).flatMap((metric) =>
    CENTRES.flatMap((centre, n) => [0.6, 1].map((jitter) => [metric, centre, jitter, SETTINGS[axes][n]])),
  );
  test.each(cases)('%s around %d, jitter %d, %o', (metric, centre, jitter, setting) => {
    const count = side * side;
    const points = randomPoints(Math.abs(centre) + jitter * 100 + axes, count, axes, centre, 8);
    const gpu = sampler(variant, metric).sample(points, { jitter, ...setting });
    expect(webgl2().getError()).toBe(0);
    let max = 0;
    for (let n = 0; n < count; n++) {
      const [f1, f2] = evaluate(Array.from(points.subarray(n * axes, (n + 1) * axes)), jitter, { ...setting, metric });
      max = Math.max(max, Math.abs(gpu[2 * n] - f1), Math.abs(gpu[2 * n + 1] - f2));
    }
    expect(max, `cellularPeriodic${axes}D ${metric} around ${centre}, jitter ${jitter}, period ${setting.period}, seed ${setting.seed}: ${count} points, max |ΔF| ${max.toExponential(2)}`).toBeLessThanOrEqual(TOLERANCE);
  });
});

test('the cell index wraps to the true integer modulus for every period', () => {
  const next = random(3);
  const limit = 2 ** 20;
  for (let period = 1; period <= 289; period++) {
    const xs = [0, -1, 1, period, -period, limit - 1, -limit + 1];
    for (let k = 0; k < 200; k++) {
      const multiple = Math.round((next() * 2 - 1) * (limit / period)) * period;
      xs.push(multiple, multiple - 1, multiple + 1, Math.round((next() * 2 - 1) * limit));
    }
    for (const x of xs.filter((x) => Math.abs(x) < limit)) {
      const expected = ((x % period) + period) % period;
      if (wrap(x, period) !== expected) throw new Error(`wrap(${x}, ${period}) = ${wrap(x, period)}, not ${expected}`);
    }
  }
});

// Tile borders: points whose coordinates lie on a 1/64 grid stay exact in float32 when a
// period is added (|P| < 2^17), so both sides of a border see the same fract(P) bit for bit.
const GRID = 64;
const PERIODS = {
  2: [[1, 1], [2, 3], [7, 7], [16, 10], [100, 37], [289, 289]],
  3: [[1, 1, 1], [2, 3, 5], [7, 16, 10], [100, 37, 289]],
};

/** Points on each border face of the tile [0, period) and the same points moved by whole periods. */
function borderPairs(period, next) {
  const pairs = [];
  for (let axis = 0; axis < period.length; axis++) {
    for (let n = 0; n < 48; n++) {
      const p = period.map((size) => Math.floor(next() * size * GRID) / GRID);
      p[axis] = n % 2 === 0 ? 0 : 1 / GRID; // on the border, or one step inside it
      for (const times of [1, -3, 7]) {
        const q = p.slice();
        q[axis] += times * period[axis];
        pairs.push([p, q]);
      }
      const corner = p.map((c, i) => c + period[i]);
      pairs.push([p, corner]);
    }
  }
  // Far from the origin too: the same tile position 10^5 / period tiles away on every axis.
  const far = period.map((size) => Math.round(1e5 / size) * size);
  for (let n = 0; n < 64; n++) {
    const p = period.map((size) => Math.floor(next() * size * GRID) / GRID);
    pairs.push([p, p.map((c, i) => c + far[i])]);
  }
  return pairs;
}

describe.each([2, 3])('%dD tiles seamlessly', (axes) => {
  const variant = axes === 2 ? 'cellular2D' : 'cellular3D';
  test.each(PERIODS[axes].flatMap((period) => Object.keys(metrics).map((metric) => [period, metric])))(
    'period %o, %s: equal values at P and P + n × period on every border',
    (period, metric) => {
      const pairs = borderPairs(period, random(period.reduce((a, b) => a * 31 + b, axes)));
      const points = new Float32Array(pairs.flat(2));
      const setting = { period, seed: 5 };
      const gpu = sampler(variant, metric).sample(points, { jitter: 1, ...setting });
      for (let n = 0; n < pairs.length; n++) {
        const [a, b] = [2 * n, 2 * n + 1];
        const here = evaluate(pairs[n][0], 1, { ...setting, metric });
        expect(evaluate(pairs[n][1], 1, { ...setting, metric })).toEqual(here);
        expect([gpu[2 * a], gpu[2 * a + 1]]).toEqual([gpu[2 * b], gpu[2 * b + 1]]);
      }
    },
  );
});

test('a period shorter than 289 changes the pattern (the tiling is not the plain repeat)', () => {
  const next = random(9);
  let differ = 0;
  for (let n = 0; n < 1000; n++) {
    const [x, y] = [next() * 20, next() * 20];
    if (cpu.cellularPeriodic2D([x, y], 1, { period: [5, 5] })[0] !== cpu.cellularPeriodic2D([x, y], 1)[0]) differ++;
  }
  expect(differ).toBeGreaterThan(900);
});
