// cellular2DEdge and cellular3DEdge on the CPU: the distance from P to the border of its
// Voronoi cell, with the two passes and the rounding of glsl/cellular2DEdge.glsl and
// cellular3DEdge.glsl (normalize as v / length(v); GPUs may round it differently by an ulp).
import { f32 } from './float32.js';
import { nearestCells, cellDelta } from './nearest-cells.js';

const dot = (u, v) => u.reduce((sum, x, axis) => f32(sum + f32(x * v[axis])), 0);

/** P's distance to the bisector of a and b, given as P minus each point. */
function bisectorDistance(a, b) {
  const ab = b.map((v, axis) => f32(v - a[axis]));
  const length = f32(Math.sqrt(dot(ab, ab)));
  const mid = a.map((v, axis) => f32(0.5 * f32(v + b[axis])));
  return dot(
    mid,
    ab.map((v) => f32(v / length)),
  );
}

/** Every offset in [-2, 2]^d but the origin: the cells around the nearest point's cell. */
function* around(dimensions) {
  const count = 5 ** dimensions;
  for (let n = 0; n < count; n++) {
    const c = Array.from({ length: dimensions }, (_, axis) => (Math.floor(n / 5 ** (dimensions - 1 - axis)) % 5) - 2);
    if (c.some((v) => v !== 0)) yield c;
  }
}

/** The edge function of either dimension: p is [x, y] or [x, y, z]. */
export function cellularEdge(p, jitter) {
  jitter = f32(jitter);
  const { nearest, pi, pf } = nearestCells(p, jitter);
  const a = cellDelta(pi, pf, nearest, jitter);
  let edge = Infinity;
  for (const c of around(p.length)) {
    const b = cellDelta(pi, pf, c.map((v, axis) => v + nearest[axis]), jitter);
    edge = Math.min(edge, bisectorDistance(a, b));
  }
  return edge;
}
