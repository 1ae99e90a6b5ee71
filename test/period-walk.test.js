// The period walk (bench/period-walk.js), which backs every "exact" claim of the classic
// searches: the 2D walks whole (they take a second), the 3D ones on a subset, and the walk's
// float64 misses checked against the float32 CPU reference, which is written separately.
// npm run accuracy runs the full walks (bench/exactness.js); the README's figures come from there.
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { layouts, walkPeriod, walkedFunctions } from '../bench/period-walk.js';
import { catalogue } from '../src/catalogue.js';
import { random } from './random.js';
import { MISSES_3D } from './miss-points.js';

const recorded = JSON.parse(readFileSync(new URL('../bench/results/exactness.json', import.meta.url), 'utf8'));
const recordedWalk = (name) => recorded.walks.find((walk) => walk.name === name);

test.each(['cellular2D', 'cellularSlice2D'])('%s: F1 is exact at every jitter over the whole 289 x 289 period', { timeout: 60_000 }, (name) => {
  const walk = walkPeriod(name);
  expect(walk.cells).toBe(289 * 289);
  expect(walk.flagged, 'some cells need a closer look').toBeGreaterThan(0);
  expect(walk.unresolved).toBe(0);
  expect(walk.firstMiss).toBeNull();
  expect(walk.provenUpTo).toBe(1);
});

test('cellular2x2: F1 misses at every jitter above 0 (its points lean toward one corner of their cell)', { timeout: 60_000 }, () => {
  const walk = walkPeriod('cellular2x2');
  expect(walk.firstMiss.jitter).toBeLessThan(1e-6);
  // At jitter 0.5 the misses are real: the float32 functions show them at the walk's points.
  const misses = [];
  walkPeriod('cellular2x2', { sample: { jitter: 0.5, points: 4, random: random(2) }, onMiss: (miss) => misses.push(miss) });
  expect(misses.length).toBeGreaterThan(100);
  for (const { cell, P, blockF1, trueF1 } of misses.slice(0, 50)) {
    const point = cell.map((c, axis) => Math.fround(c + P[axis]));
    if (blockF1 - trueF1 < 1e-4) continue; // float32 P moves the point by up to 3e-5
    expect(cpu.cellular2x2(point, 0.5)[0] - cpu.bruteForce('cellular2x2', point, 0.5)[0]).toBeGreaterThan(0);
  }
});

describe.each(['cellular3D', 'cellular2x2x2'])('%s on a subset of the period', (name) => {
  // Two slabs of cells, x = 17 and x = 200: 167,042 of the 24,137,569.
  function* slabs() {
    for (const x of [17, 200]) for (let y = 0; y < 289; y++) for (let z = 0; z < 289; z++) yield [x, y, z];
  }

  test('no walked cell misses below the jitter the full walk proves', { timeout: 120_000 }, () => {
    const walk = walkPeriod(name, { cells: slabs(), jitterCap: recordedWalk(name).provenUpTo });
    expect(walk.firstMiss).toBeNull();
    expect(walk.unresolved).toBe(0);
  });

  test('the misses it samples at jitter 1 are misses of the float32 CPU reference too', { timeout: 120_000 }, () => {
    // One slab, x = 40, where these 64 points a flagged cell find cellular3D's rare misses (about 1 point in 1.6 million).
    function* slab() {
      for (let y = 0; y < 289; y++) for (let z = 0; z < 289; z++) yield [40, y, z];
    }
    const misses = [];
    walkPeriod(name, { cells: slab(), sample: { jitter: 1, points: 64, random: random(11) }, onMiss: (miss) => misses.push(miss) });
    expect(misses.length).toBeGreaterThan(0);
    let checked = 0;
    for (const { cell, P, blockF1, trueF1 } of misses.slice(0, 200)) {
      if (blockF1 - trueF1 < 1e-3) continue; // float32 P at 289 cells moves the points by up to 3e-5
      const point = cell.map((c, axis) => Math.fround(c + 289 + P[axis]));
      const [F1] = cpu[name](point, 1);
      expect(F1 - cpu.bruteForce(name, point, 1)[0]).toBeGreaterThan(0);
      checked++;
    }
    expect(checked).toBeGreaterThan(0);
  });
});

test('the walk finds the independent check\'s cellular3D miss, with the same F1s', () => {
  const [P, blockF1, trueF1] = MISSES_3D[0];
  const cell = P.map((v) => Math.floor(v) % 289);
  const misses = [];
  walkPeriod('cellular3D', { cells: [cell], onMiss: (miss) => misses.push(miss) });
  expect(misses.length).toBeGreaterThan(0);
  // The float64 model at P itself: the sampling mode, with P's fraction as its "random" point.
  const fraction = P.map((v) => v - Math.floor(v));
  let next = 0;
  const found = [];
  walkPeriod('cellular3D', { cells: [cell], sample: { jitter: 1, points: 1, random: () => fraction[next++] }, onMiss: (miss) => found.push(miss) });
  expect(found.length).toBe(1);
  expect(found[0].blockF1).toBeCloseTo(blockF1, 5);
  expect(found[0].trueF1).toBeCloseTo(trueF1, 5);
});

test('every walked layout names catalogue functions that share its points and block', () => {
  for (const [name, functions] of Object.entries(walkedFunctions)) {
    for (const f of functions) {
      expect(catalogue[f].dimension).toBe(layouts[name].dimension);
      expect(catalogue[f].block.from).toBe(layouts[name].block.from);
      expect(catalogue[f].block.to).toBe(layouts[name].block.to);
      expect(catalogue[f].block.rings, `${f} widens, so the walk is not what makes it exact`).toBe(0);
    }
  }
});

test('the recorded full walks agree with the proofs: the 2x2x2 search is exact at least up to 42/107', () => {
  expect(recordedWalk('cellular2x2x2').provenUpTo).toBeGreaterThanOrEqual(42 / 107);
  expect(recordedWalk('cellular3D').provenUpTo).toBeGreaterThan(0.8);
  expect(recordedWalk('cellular3D').firstMiss.jitter).toBeLessThan(1);
});
