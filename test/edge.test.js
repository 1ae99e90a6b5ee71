// cellular2DEdge and cellular3DEdge: the true distance to the Voronoi border, against a
// float64 brute force, and the same on the GPU as on the CPU reference.
import { afterAll, describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { cellHash, cellOffset } from '../src/cpu/nearest-cells.js';
import { f32 } from '../src/cpu/float32.js';
import { webgl2 } from './gl.js';
import { randomPoints } from './random.js';
import { exactEdge } from './voronoi.js';
import { compare, describeDeltas, disposeSamplers } from './gpu-compare.js';

const TOLERANCE = 1e-5;
afterAll(disposeSamplers);

// How far the float32 edge can be from the float64 one, from the operations it performs.
// u = 2^-24 is float32's unit roundoff. Every vector below has components under 4 in size
// (points at most 3 cells from P's cell, offsets under 3/7), so one rounding costs at most
// 2u (half an ulp of [2, 4)), 4u for the difference b - a (under 8).
// - a delta P - point: fract(P) is exact; subtracting the anchor, scaling the offset by
//   jitter and adding round three times: under 5u per component (6u with 3D's fract - 0.5).
// - b - a: 2 x 6u inherited + 4u = 16u; 0.5 (a + b): (12u + 2u) / 2 = 7u per component.
// - normalize(b - a): two points of different cells are at least 1/7 apart (jitter <= 1
//   keeps each point 1/14 inside its cell), so the direction is off by at most
//   7 sqrt(d) 16u, plus 4u for the square root and division.
// - the dot product of the midpoint (length under 4 sqrt(d)) with the unit vector: the
//   midpoint's error times 1, plus 4 sqrt(d) times the direction's error, plus d roundings
//   of products and sums under 4 sqrt(d): 2u d each, doubled.
// The minimum over bisectors moves by no more than the largest single error; a near tie
// for the nearest point makes both sides nearly 0, which this bound also covers.
const u = 2 ** -24;
const edgeBound = (d) => {
  const direction = 7 * Math.sqrt(d) * 16 * u + 4 * u;
  return 7 * u * Math.sqrt(d) + 4 * Math.sqrt(d) * direction + 4 * u * d;
};

const cases = [
  ['cellular2DEdge', 'cellular2D', 2, 4000],
  ['cellular3DEdge', 'cellular3D', 3, 600],
];

describe.each(cases)('%s', (variant, plain, components, count) => {
  const points = randomPoints(components * 47, count, components, 0, 300);
  const point = (n) => points.subarray(n * components, (n + 1) * components);

  test('equals the float64 brute force over the 7x7 (7x7x7) cells around P', { timeout: 30000 }, () => {
    // Radius 3 holds every point that can shape P's cell: a border point Q at distance e
    // from P has its two nearest points within R of it, where R <= 13 sqrt(d) / 14 (< 1.7
    // in 3D) is the farthest any P can be from its nearest point, and e <= R, so those
    // points are within 2R < 3.4 of P, inside 3 cells of P's cell in every axis.
    const bound = edgeBound(components);
    for (const jitter of [0.5, 1]) {
      let worst = 0;
      for (let n = 0; n < count; n++) {
        const { edge } = exactEdge(Array.from(point(n)), jitter, 3);
        worst = Math.max(worst, Math.abs(cpu[variant](...point(n), jitter) - edge));
      }
      console.log(`${variant} jitter ${jitter}: ${count} points, max |float32 - float64 brute force| ${worst.toExponential(2)} (bound ${bound.toExponential(2)})`);
      expect(worst).toBeLessThanOrEqual(bound);
    }
  });

  test('lies between (F2 - F1) / 2 and F2, and is 0 where F1 = F2', () => {
    for (let n = 0; n < count; n++) {
      const edge = cpu[variant](...point(n), 1);
      const [f1, f2] = cpu[plain](...point(n), 1);
      // (|b - P|^2 - F1^2) / (2 |b - a|) >= (|b - P| - F1) / 2 >= (F2 - F1) / 2 for every b.
      expect(edge).toBeGreaterThanOrEqual((f2 - f1) / 2 - edgeBound(components));
      expect(edge).toBeLessThanOrEqual(f2);
    }
  });

  test.each([0, 1e4])('on the GPU matches the CPU around %d', { timeout: 30000 }, (centre) => {
    const gl = webgl2();
    for (const jitter of [0.5, 1]) {
      const near = randomPoints(components * 151 + centre + jitter * 10, components === 2 ? 4096 : 1024, components, centre, 8);
      const { maxDelta } = compare(gl, variant, near, jitter);
      console.log(describeDeltas(`${variant} around ${centre}, jitter ${jitter}`, near.length / components, maxDelta));
      expect(maxDelta.value).toBeLessThanOrEqual(TOLERANCE);
    }
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});

// Every Voronoi neighbour of every 2D feature point lies within 2 cells of its own in each
// axis, so cellular2DEdge's 5x5 second pass holds the bisector that gives the edge. The
// pattern repeats every 289 cells, so the 289 x 289 points of one period are all there is.
// Neighbours are within 2R of each other (see above); with offsets under 3j/7 that rules
// out 3 cells apart for jitter j below 0.76, and 4 or more cells apart for any jitter. For
// larger jitters this checks each pair 3 cells apart: their bisector, clipped by the points
// around them, must vanish.
test.each([0.8, 1])('at jitter %d no 2D feature point has a Voronoi neighbour 3 cells away (but some 2 away)', { timeout: 30000 }, (jitter) => {
  const N = 289;
  // The point of each cell of the period, relative to the cell's corner.
  const px = new Float64Array(N * N);
  const py = new Float64Array(N * N);
  for (let x = 0; x < N; x++) {
    for (let y = 0; y < N; y++) {
      const o = cellOffset(cellHash([0, 0], [x, y]), 2);
      px[x * N + y] = 0.5 - f32(jitter) * o[0];
      py[x * N + y] = 0.5 - f32(jitter) * o[1];
    }
  }
  const offsets = [];
  for (let i = -3; i <= 3; i++) for (let j = -3; j <= 3; j++) if (i || j) offsets.push([i, j]);
  // Pairs 3 cells apart, and 2 apart as a control: there the check must find neighbours.
  const far = offsets.filter(([i, j]) => Math.max(Math.abs(i), Math.abs(j)) >= 2);
  // The cells nearest the pair's midpoint clip its bisector soonest: try them first.
  const order = far.map(([i, j]) =>
    offsets.filter(([ci, cj]) => ci !== i || cj !== j).sort(([ai, aj], [bi, bj]) => Math.hypot(ai - i / 2, aj - j / 2) - Math.hypot(bi - i / 2, bj - j / 2)),
  );
  const neighbours = { 2: 0, 3: 0 };
  for (let x = 0; x < N; x++) {
    for (let y = 0; y < N; y++) {
      const ax = px[x * N + y];
      const ay = py[x * N + y];
      // Cell (x + i, y + j)'s point relative to a, wrapping the hash around the period.
      const relative = (i, j, axis) => {
        const k = ((x + i + N) % N) * N + ((y + j + N) % N);
        return axis ? j + py[k] - ay : i + px[k] - ax;
      };
      far.forEach(([i, j], f) => {
        // With a at the origin, the bisector of a and b is B/2 + t (-By, Bx): clip t.
        const bx = relative(i, j, 0);
        const by = relative(i, j, 1);
        let lo = -Infinity;
        let hi = Infinity;
        for (const [ci, cj] of order[f]) {
          const cx = relative(ci, cj, 0);
          const cy = relative(ci, cj, 1);
          // Nearer to a than to c: 2 x . C <= |C|^2.
          const slope = 2 * (cy * bx - cx * by);
          const room = cx * cx + cy * cy - (bx * cx + by * cy);
          if (slope > 0) hi = Math.min(hi, room / slope);
          else if (slope < 0) lo = Math.max(lo, room / slope);
          else if (room < 0) hi = -Infinity;
          if (lo >= hi) return;
        }
        neighbours[Math.max(Math.abs(i), Math.abs(j))]++;
      });
    }
  }
  console.log(`jitter ${jitter}: of ${N * N} points, Voronoi neighbours 2 cells away: ${neighbours[2]}, 3 cells away: ${neighbours[3]}`);
  expect(neighbours[2]).toBeGreaterThan(0);
  expect(neighbours[3]).toBe(0);
});
