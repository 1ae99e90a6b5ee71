// Float64 geometry of the feature points, for checking the float32 functions: the points
// themselves come from the float32 hash and offsets, so both sides see the same diagram.
import { f32 } from '../src/cpu/float32.js';
import { cellOf, cellHash, cellOffset } from '../src/cpu/nearest-cells.js';

/**
 * The feature points of the cells within `radius` of P's cell (in every axis), as
 * P minus each point, in float64: [{ cell, delta }].
 */
export function featureDeltas(p, jitter, radius) {
  const dimensions = p.length;
  const { pi } = cellOf(p);
  const inside = p.map((v) => f32(v) - Math.floor(f32(v))); // exact in float64
  jitter = f32(jitter);
  const list = [];
  const side = 2 * radius + 1;
  for (let n = 0; n < side ** dimensions; n++) {
    const cell = Array.from({ length: dimensions }, (_, axis) => (Math.floor(n / side ** axis) % side) - radius);
    const o = cellOffset(cellHash(pi, cell), dimensions);
    list.push({ cell, delta: inside.map((v, axis) => v - (cell[axis] + 0.5 - jitter * o[axis])) });
  }
  return list;
}

const dot = (u, v) => u.reduce((sum, x, axis) => sum + x * v[axis], 0);

/** P's distance to the bisector of a and b, given as P minus each point (float64). */
export function bisectorDistance(a, b) {
  const ab = b.map((v, axis) => v - a[axis]);
  return dot(a.map((v, axis) => 0.5 * (v + b[axis])), ab) / Math.sqrt(dot(ab, ab));
}

/**
 * The exact edge distance by brute force in float64: the nearest of all points within
 * `radius` cells, then the least bisector distance to every other of them. { edge, F }
 * with F the sorted distances of the points of the 3x3 (3x3x3) block.
 */
export function exactEdge(p, jitter, radius) {
  const points = featureDeltas(p, jitter, radius);
  let a = points[0];
  for (const q of points) if (dot(q.delta, q.delta) < dot(a.delta, a.delta)) a = q;
  let edge = Infinity;
  for (const q of points) if (q !== a) edge = Math.min(edge, bisectorDistance(a.delta, q.delta));
  const block = points.filter((q) => q.cell.every((v) => Math.abs(v) <= 1));
  return { edge, F: block.map((q) => Math.sqrt(dot(q.delta, q.delta))).sort((x, y) => x - y) };
}
