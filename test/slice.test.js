// cellularSlice2D (the GPU-vs-CPU check is in gpu-vs-cpu.test.js with every variant): its
// z displacement keeps every feature point off the plane, and its search against brute force.
import { readFileSync } from 'node:fs';
import { expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { f32 } from '../src/cpu/float32.js';
import { THRESHOLD } from '../bench/accuracy.js';
import { randomPoints } from './random.js';

const COUNT = 20000;
const points = randomPoints(17, COUNT, 2, 0, 200);
const point = (n) => [points[2 * n], points[2 * n + 1]];

test.each([0.25, 0.5, 1])('jitter %d: F1 is never below the smallest z displacement, jitter/12', (jitter) => {
  // |oz| >= 1/12 for every hash, and the distance is at least |dz| = jitter * |oz|.
  const dz = f32(f32(jitter) * f32(f32(f32(3) * f32(1 / 6)) - f32(5 / 12)));
  const floor = f32(Math.sqrt(f32(dz * dz)));
  let lowest = Infinity;
  for (let n = 0; n < COUNT; n++) lowest = Math.min(lowest, cpu.cellularSlice2D(point(n), jitter)[0]);
  expect(lowest, `cellularSlice2D jitter ${jitter}: lowest F1 over ${COUNT} points ${lowest.toFixed(4)}, bound ${floor.toFixed(4)}`).toBeGreaterThanOrEqual(floor);
  // cellular2D's F1 reaches much closer to 0 on the same points: the displacement is real.
  let plainLowest = Infinity;
  for (let n = 0; n < COUNT; n++) plainLowest = Math.min(plainLowest, cpu.cellular2D(point(n), jitter)[0]);
  expect(plainLowest).toBeLessThan(floor / 2);
});

// How often the 3x3 search misses, as npm run accuracy measured it (10^6 random points).
const measured = JSON.parse(readFileSync(new URL('../bench/results/accuracy.json', import.meta.url), 'utf8'));
const slice1 = measured.results.find((row) => row.variant === 'cellularSlice2D' && row.jitter === 1);

/** The largest count a Poisson variable of this mean exceeds with probability below 10^-6. */
function poissonBound(mean) {
  let [k, term, below] = [0, Math.exp(-mean), Math.exp(-mean)];
  while (1 - below > 1e-6) {
    term *= mean / ++k;
    below += term;
  }
  return k;
}

test('the 3x3 search against brute force (5x5 cells): it never finds a nearer point, and misses no more often than npm run accuracy measured', () => {
  let missF1 = 0;
  let missF2 = 0;
  for (let n = 0; n < COUNT; n++) {
    const [f1, f2] = cpu.cellularSlice2D(point(n));
    const [t1, t2] = cpu.bruteForce('cellularSlice2D', point(n), 1);
    expect(f1).toBeGreaterThanOrEqual(t1);
    expect(f2).toBeGreaterThanOrEqual(t2);
    if (f1 - t1 > THRESHOLD) missF1++;
    if (f2 - t2 > THRESHOLD) missF2++;
  }
  // These points are a sample of the same distribution, so each count is Poisson with mean
  // COUNT x the measured rate; a count past poissonBound (0 where the rate is 0) means the
  // search got worse, or the recorded measurement is stale.
  for (const [F, miss, wrong] of [['F1', missF1, slice1.f1Wrong], ['F2', missF2, slice1.f2Wrong]]) {
    const mean = (COUNT * wrong) / slice1.points;
    expect(miss, `cellularSlice2D jitter 1: ${F} wrong at ${miss} of ${COUNT} points; accuracy.json: ${wrong} of ${slice1.points}, mean ${mean.toFixed(2)} here`).toBeLessThanOrEqual(poissonBound(mean));
  }
});

/** Kolmogorov-Smirnov distance: the largest gap between two empirical distributions. */
function ksDistance(a, b) {
  const [x, y] = [Float64Array.from(a).sort(), Float64Array.from(b).sort()];
  let [i, j, gap] = [0, 0, 0];
  while (i < x.length && j < y.length) {
    const v = Math.min(x[i], y[j]);
    while (i < x.length && x[i] <= v) i++;
    while (j < y.length && y[j] <= v) j++;
    gap = Math.max(gap, Math.abs(i / x.length - j / y.length));
  }
  return gap;
}

test('F1 is distributed much as in a planar slice of cellular3D, unlike cellular2D (F2 is not)', () => {
  // A planar slice of cellular3D at a random height per point, against the two 2D searches.
  const zs = randomPoints(23, COUNT, 1, 0, 200);
  const solid = Array.from({ length: COUNT }, (_, n) => cpu.cellular3D([...point(n), zs[n]]));
  const slice = Array.from({ length: COUNT }, (_, n) => cpu.cellularSlice2D(point(n)));
  const plain = Array.from({ length: COUNT }, (_, n) => cpu.cellular2D(point(n)));
  const mean = (v) => v.reduce((sum, x) => sum + x, 0) / v.length;
  const distances = [0, 1].map((which) => {
    const [a, b, c] = [solid, slice, plain].map((values) => values.map((F) => F[which]));
    const [toSlice, toPlain] = [ksDistance(b, a), ksDistance(c, a)];
    const summary =
      `F${which + 1}, jitter 1, ${COUNT} points: mean cellular2D ${mean(c).toFixed(4)}, cellularSlice2D ${mean(b).toFixed(4)}, cellular3D slice ${mean(a).toFixed(4)}; ` +
      `KS distance to the 3D slice: cellularSlice2D ${toSlice.toFixed(4)}, cellular2D ${toPlain.toFixed(4)}`;
    return { toSlice, toPlain, summary };
  });
  // Two samples of 20000 from one distribution would differ by less than 0.02 (p = 0.001):
  // cellularSlice2D comes close to the slice, it does not equal it.
  expect(distances[0].toSlice, `${distances[0].summary}; ${distances[1].summary}`).toBeLessThan(distances[0].toPlain / 4);
});
