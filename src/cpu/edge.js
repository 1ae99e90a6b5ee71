// cellular2DEdge and cellular3DEdge on the CPU: the distance from P to the border of its
// Voronoi cell, with the two passes and the rounding of glsl/cellular2DEdge.glsl and
// cellular3DEdge.glsl (normalize as v / length(v); GPUs may round it differently by an ulp).
import { f32, THREE_SEVENTHS } from './float32.js';
import { nearestCells, cellDelta } from './nearest-cells.js';

/** P's distance to the bisector of a and b, given as P minus each point. */
export function bisectorDistance(a, b) {
  let lengthSquared = 0;
  for (let axis = 0; axis < a.length; axis++) lengthSquared = f32(lengthSquared + f32(f32(b[axis] - a[axis]) ** 2));
  const length = f32(Math.sqrt(lengthSquared));
  let distance = 0;
  for (let axis = 0; axis < a.length; axis++) {
    const mid = f32(0.5 * f32(a[axis] + b[axis]));
    distance = f32(distance + f32(mid * f32(f32(b[axis] - a[axis]) / length)));
  }
  return distance;
}

/** The offsets whose largest coordinate is `from` to `to` in size, in the GLSL's loop order. */
function shell(dimensions, from, to) {
  const side = 2 * to + 1;
  const offsets = [];
  for (let n = 0; n < side ** dimensions; n++) {
    const c = Array.from({ length: dimensions }, (_, axis) => (Math.floor(n / side ** (dimensions - 1 - axis)) % side) - to);
    if (Math.max(...c.map(Math.abs)) >= from) offsets.push(c);
  }
  return offsets;
}

const BLOCK = { 2: shell(2, 0, 2), 3: shell(3, 0, 2) };
const RING = { 2: shell(2, 3, 3), 3: shell(3, 3, 3) };

/**
 * The edge function of either dimension: p is [x, y] or [x, y, z]. `ring` 'always' searches
 * the cells 3 away whether or not the bound asks for them (for tests).
 * @param {ArrayLike<number>} p
 * @param {number} jitter
 * @param {Readonly<import('../catalogue.js').CellularBlock>} block the function's search block for the nearest point
 * @param {'when needed' | 'always'} [ring]
 * @param {Readonly<import('./families.js').CellFamily>} [family] a configurable edge function's tiled, seeded points
 * @returns {{ edge: number, ring: boolean }} the distance, and whether the ring was searched
 */
export function edgeSearch(p, jitter, block, ring = 'when needed', family = undefined) {
  jitter = f32(jitter);
  const { F, nearest, pi, pf } = nearestCells(p, jitter, block, family);
  const F1 = F[0];
  const a = cellDelta(pi, pf, nearest, jitter, family);
  let edge = 100;
  for (const c of BLOCK[p.length]) {
    if (c.some((v, axis) => v !== nearest[axis])) edge = Math.min(edge, bisectorDistance(a, cellDelta(pi, pf, c, jitter, family)));
  }
  const needed = f32(F1 + f32(2 * edge)) > f32(2.5 - f32(THREE_SEVENTHS * jitter));
  if (needed || ring === 'always') {
    for (const c of RING[p.length]) edge = Math.min(edge, bisectorDistance(a, cellDelta(pi, pf, c, jitter, family)));
  }
  // Each bisector distance is >= 0 for the true nearest point; the clamp takes off rounding's -1e-8 on a border.
  return { edge: Math.max(edge, 0), ring: needed };
}

/** The edge function of either dimension: p is [x, y] or [x, y, z]. */
export const cellularEdge = (p, jitter, block, configured = undefined) => edgeSearch(p, jitter, block, 'when needed', configured?.family).edge;
