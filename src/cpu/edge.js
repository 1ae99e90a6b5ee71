// cellular2DEdge and cellular3DEdge on the CPU: the distance from P to the border of its
// Voronoi cell, with the two passes and the rounding of glsl/cellular2DEdge.glsl and
// cellular3DEdge.glsl (normalize as v / length(v); GPUs may round it differently by an ulp).
import { f32 } from './float32.js';
import { nearestCells, cellDelta } from './nearest-cells.js';

/** P's distance to the bisector of a and b, given as P minus each point. */
function bisectorDistance(a, b) {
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

/** Every offset in [-2, 2]^d but the origin, in the GLSL's loop order (x outermost). */
function around(dimensions) {
  const offsets = [];
  for (let n = 0; n < 5 ** dimensions; n++) {
    const c = Array.from({ length: dimensions }, (_, axis) => (Math.floor(n / 5 ** (dimensions - 1 - axis)) % 5) - 2);
    if (c.some((v) => v !== 0)) offsets.push(c);
  }
  return offsets;
}

const AROUND = { 2: around(2), 3: around(3) };

/** The edge function of either dimension: p is [x, y] or [x, y, z]. */
export function cellularEdge(p, jitter) {
  jitter = f32(jitter);
  const { nearest, pi, pf } = nearestCells(p, jitter);
  const a = cellDelta(pi, pf, nearest, jitter);
  const cell = nearest.slice();
  let edge = Infinity;
  for (const c of AROUND[p.length]) {
    for (let axis = 0; axis < c.length; axis++) cell[axis] = nearest[axis] + c[axis];
    edge = Math.min(edge, bisectorDistance(a, cellDelta(pi, pf, cell, jitter)));
  }
  return edge;
}
