// Points where a search block misses the nearest feature point: one found by an independent
// float64 brute force (the issue that made the exact functions exact), the others by this
// project's searches (the period walk's random points in flagged cells, bench/period-walk.js,
// for cellular3D; points near the block's faces above the bound for the 2x2 Exact searches).
// At each, the reference cellular3D keeps the reference code's wrong F1, and every function
// that claims exact F1 gets the true one: F1 equal to the brute force, its edge distance
// non-negative and within 1e-5 of the float64 truth, its gradient towards the true nearest point.
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { catalogue } from '../src/catalogue.js';
import { familyOf } from '../src/cpu/families.js';
import { exactSearch } from '../src/cpu/exact-search.js';
import { EUCLIDEAN } from '../src/cpu/metric.js';
import { exactEdge } from './voronoi.js';
import { MISSES_3D, MISSES_BEYOND_BLOCK } from './miss-points.js';

/** F1 over the function's block alone, as if it had no rings: what the search would give without them. */
function blockAloneF1(name, point) {
  const split = Array.isArray(point) ? { cell: point.map(Math.floor), fraction: point.map((v) => Math.fround(v - Math.floor(v))) } : point;
  return exactSearch(familyOf(name), EUCLIDEAN, split.cell, split.fraction, 1, { ...catalogue[name].block, rings: 0 })[0];
}

describe.each(MISSES_3D)('cellular3D points, jitter 1: P = %j', (P, blockF1, trueF1) => {
  test('cellular3D keeps the reference code\'s F1 from the 3x3x3 block: a cube two away is nearer', () => {
    expect(cpu.cellular3D(P, 1)[0]).toBeCloseTo(blockF1, 6);
    expect(cpu.bruteForce('cellular3D', P, 1)[0]).toBeCloseTo(trueF1, 5);
  });

  test('cellular3DCell and cellular3DGrad find the true nearest point, and their F equals the brute force', () => {
    const truth = cpu.bruteForce('cellular3D', P, 1);
    const cell = cpu.cellular3DCell(P, 1);
    const grad = cpu.cellular3DGrad(P, 1);
    expect(cell.F).toEqual(truth);
    expect(grad.F).toEqual(truth);
    // The nearest point's position is rounded to float32 at |P| (6e-5 near 1000); a wrong
    // nearest point would be a cell away.
    const spacing = 2e-4;
    expect(Math.abs(Math.hypot(...P.map((v, axis) => v - cell.nearest[axis])) - trueF1)).toBeLessThan(spacing);
    // gradF1 = (P - nearest) / F1: stepping back F1 along it from P lands on the true nearest point.
    grad.gradF1.forEach((g, axis) => expect(Math.abs(P[axis] - g * truth[0] - cell.nearest[axis])).toBeLessThan(spacing));
  });

  test('cellular3DEdge is non-negative and within 1e-5 of the float64 edge distance', () => {
    const edge = cpu.cellular3DEdge(P, 1);
    expect(edge).toBeGreaterThanOrEqual(0);
    expect(Math.abs(edge - exactEdge(P, 1, 4).edge)).toBeLessThanOrEqual(1e-5);
  });
});

describe.each(MISSES_BEYOND_BLOCK)('%s at jitter 1: P = %j', (name, P, blockF1, trueF1) => {
  test('the block alone misses a nearer point outside it; the function adds the ring and finds it', () => {
    expect(blockAloneF1(name, P)).toBeCloseTo(blockF1, 6);
    const truth = cpu.bruteForce(name, P, 1);
    expect(truth[0]).toBeCloseTo(trueF1, 6);
    expect(cpu[name](P, 1)).toEqual(truth);
  });
});

test('the least-jitter miss the full period walk recorded is a miss of cellular3D, and cellular3DCell gets it right', () => {
  const { walks } = JSON.parse(readFileSync(new URL('../bench/results/exactness.json', import.meta.url), 'utf8'));
  const { cell, P, jitter, blockF1, trueF1 } = walks.find((walk) => walk.name === 'cellular3D').firstMiss;
  // The walk's points are dyadic fractions: cell + P is exact in float32.
  const point = cell.map((c, axis) => Math.fround(c + P[axis]));
  expect(point.map((v, axis) => v - cell[axis])).toEqual(P);
  const j = Math.fround(jitter);
  const [F1] = cpu.cellular3D(point, j);
  const [T1] = cpu.bruteForce('cellular3D', point, j);
  expect(F1 - T1).toBeCloseTo(blockF1 - trueF1, 5);
  expect(cpu.cellular3DCell(point, j).F[0]).toBe(T1);
});
