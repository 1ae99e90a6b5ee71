#!/usr/bin/env node
// npm run accuracy (its configurable part): the configurable smooth F1 and F3
// (cellularPeriodic2DSmooth/3DSmooth, cellularPeriodic2DF3/3DF3) under each metric, measured
// as bench/smooth-accuracy.js and bench/f3-accuracy.js measure the plain ones, on uniform
// random points in [-1000, 1000)^n, untiled (period 289) and seed 0: the period and seed
// change which points lie where, not how far they can lie. Writes
// bench/results/configurable-accuracy.json.
// Smooth F1's truth is the same sum over the 9x9 (9x9x9) cells. F3's truth is the same search
// over the cells within R of P's, R chosen so a point beyond is farther than any F3 the
// search can return: its three points of the 2x2 (2x2x2) cells P's quadrant faces lie within
// 10/7 per axis, so F3 <= 10/7 * n^(1/p) (Chebyshev: 10/7), and a point R + 1 cells away is at
// least R + 1 - 1/2 - 3/7 away along one axis, so under every metric.
// Usage: node bench/configurable-accuracy.js [--points N]   (default 10^5 in 2D, 10^4 in 3D; smooth: a fifth of that)
import { writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as cpu from '../src/cpu/index.js';
import { smoothF1Wide, smoothErrorBound, reachesShellThree } from '../src/cpu/smooth.js';
import { nearestThree } from '../src/cpu/f3.js';
import { tiledFamily } from '../src/cpu/families.js';
import { metricCode } from '../src/cpu/metric.js';
import { random } from '../test/random.js';
import { THRESHOLD } from './accuracy.js';
import { WIDE_RADIUS } from './smooth-accuracy.js';

const HALF_WIDTH = 1000;
const JITTER = 1;
export const METRICS = [{ metric: 'euclidean' }, { metric: 'manhattan' }, { metric: 'chebyshev' }, { metric: 'minkowski', minkowski: 3 }, { metric: 'minkowski', minkowski: 1.2 }];
const SMOOTHNESS = [0.25, 1];

/** The exponent p of a metric's options (Chebyshev: infinity). */
const exponentOf = ({ metric, minkowski }) => ({ euclidean: 2, manhattan: 1, chebyshev: Infinity, minkowski })[metric];

/** The search radius that holds the true F3 under a metric (see the header). */
export function truthRadius(options, dimension) {
  const farthest = (10 / 7) * dimension ** (1 / exponentOf(options));
  return Math.max(3, Math.ceil(farthest + 0.5 + 3 / 7 - 1 + 1e-9));
}

const configuredOf = (options, dimension) => ({ family: tiledFamily(Array(dimension).fill(289), 0), metric: metricCode(options.metric, options.minkowski ?? 3) });
const pointsOf = (dimension, seed) => {
  const next = random(seed);
  return () => Array.from({ length: dimension }, () => Math.fround((next() * 2 - 1) * HALF_WIDTH));
};

/** F1, F2 and F3 error statistics of a configurable F3 under a metric. */
export function measureF3(name, dimension, options, n) {
  const configured = configuredOf(options, dimension);
  const radius = truthRadius(options, dimension);
  const point = pointsOf(dimension, 1);
  const wrong = [0, 0, 0];
  const maxError = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    const p = point();
    const got = cpu[name](p, JITTER, options);
    const truth = nearestThree(p, JITTER, radius, configured);
    for (let k = 0; k < 3; k++) {
      const error = Math.abs(got[k] - truth[k]);
      if (error > THRESHOLD) wrong[k]++;
      maxError[k] = Math.max(maxError[k], error);
    }
  }
  return { points: n, truthRadius: radius, wrong, maxError };
}

/** A configurable smooth F1's error against the wide sum under a metric, and the largest proven bound. */
export function measureSmooth(name, dimension, options, smoothness, n) {
  const configured = configuredOf(options, dimension);
  const point = pointsOf(dimension, 2);
  let wrong = 0;
  let maxError = 0;
  let maxBound = 0;
  let maxWideTail = 0;
  for (let i = 0; i < n; i++) {
    const p = point();
    const value = cpu[name](p, JITTER, { ...options, smoothness });
    const wide = smoothF1Wide(p, JITTER, smoothness, WIDE_RADIUS, configured);
    const error = Math.abs(value - wide.value);
    if (error > THRESHOLD) wrong++;
    maxError = Math.max(maxError, error);
    // The 3D form sums shell 3 where F1 may lie there; where it does not, the bound counts from shell 3.
    const lean = Math.max(...p.map((v) => Math.abs(v - Math.floor(v) - 0.5)));
    const summed = reachesShellThree(dimension, configured.metric) && smoothF1Wide(p, JITTER, smoothness, 2, configured).F1 > 3 - 3 / 7 - lean + 1e-4;
    maxBound = Math.max(maxBound, smoothErrorBound(p, JITTER, smoothness, summed ? 3 : 2, wide.F1));
    maxWideTail = Math.max(maxWideTail, smoothErrorBound(p, JITTER, smoothness, WIDE_RADIUS, wide.F1));
  }
  return { points: n, wrong, maxError, maxBound, maxWideTail };
}

const metricName = ({ metric, minkowski }) => (metric === 'minkowski' ? `minkowski p ${minkowski}` : metric);

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const at = process.argv.indexOf('--points');
  const given = at > 0 ? Number(process.argv[at + 1]) : null;
  const f3 = [];
  const smooth = [];
  for (const dimension of [2, 3]) {
    const n = given ?? (dimension === 2 ? 1e5 : 1e4);
    for (const options of METRICS) {
      const name = `cellularPeriodic${dimension}DF3`;
      const row = { variant: name, metric: metricName(options), jitter: JITTER, ...measureF3(name, dimension, options, n) };
      f3.push(row);
      console.log(`${name} ${row.metric}: ${n} points, truth radius ${row.truthRadius}; wrong (> ${THRESHOLD}) F1 ${row.wrong[0]}, F2 ${row.wrong[1]}, F3 ${row.wrong[2]}; max error ${row.maxError.map((e) => e.toExponential(2)).join(', ')}`);
      for (const smoothness of SMOOTHNESS) {
        const smoothName = `cellularPeriodic${dimension}DSmooth`;
        const s = { variant: smoothName, metric: metricName(options), jitter: JITTER, smoothness, ...measureSmooth(smoothName, dimension, options, smoothness, Math.round(n / 5)) };
        smooth.push(s);
        console.log(`${smoothName} ${s.metric} smoothness ${smoothness}: ${s.points} points, error > ${THRESHOLD} at ${s.wrong}, max error ${s.maxError.toExponential(2)}, largest proven bound ${s.maxBound.toExponential(2)} (the wide sum's own ${s.maxWideTail.toExponential(2)})`);
      }
    }
  }
  const file = join(dirname(fileURLToPath(import.meta.url)), 'results', 'configurable-accuracy.json');
  mkdirSync(dirname(file), { recursive: true });
  writeFileSync(file, JSON.stringify({ date: new Date().toISOString(), threshold: THRESHOLD, range: [-HALF_WIDTH, HALF_WIDTH], wideRadius: WIDE_RADIUS, f3, smooth }, null, 2) + '\n');
  console.log(`wrote ${file}`);
}
