// Which cells of cellular2D's 3x3 (cellular3D's 3x3x3) block hold the nearest and
// second-nearest feature points, and the vector from a given cell's point to P: the CPU side
// of glsl/cellular-nearest2D.glsl and cellular-nearest3D.glsl. The deltas round exactly as
// search.js does, so the F1 and F2 found here are cellular2D's and cellular3D's, bit for bit.
import { f32, fract, mod289, permute } from './float32.js';
import { centredOffset2D, offset3D } from './feature-points.js';

const offset = new Float64Array(3);

/** P's cell mod289(floor(P)), and P inside it: fract(P) in 2D, fract(P) - 0.5 in 3D, as the GLSL. */
export function cellOf(p) {
  const anchor = p.length === 2 ? 0 : 0.5;
  const coords = p.map(f32);
  return { pi: coords.map((v) => mod289(Math.floor(v))), pf: coords.map((v) => f32(fract(v) - anchor)) };
}

/** The hash of the cell at offset c from the cell pi, as cellular2D and cellular3D compute it. */
export function cellHash(pi, c) {
  let h = permute(f32(pi[0] + c[0]));
  for (let axis = 1; axis < pi.length; axis++) h = permute(f32(f32(h + pi[axis]) + c[axis]));
  return h;
}

/** The feature point's offset from its cell centre, before jitter, for the hash h. */
export function cellOffset(h, dimensions) {
  if (dimensions === 2) centredOffset2D(h, offset);
  else offset3D(h, offset);
  return dimensions === 2 ? [offset[0], offset[1]] : [offset[0], offset[1], offset[2]];
}

/**
 * P minus the feature point of the cell at offset c. In 2D pf is fract(P) and the anchor
 * (c + 0.5) is subtracted here; in 3D pf is already fract(P) - 0.5, as in the GLSL.
 */
export function cellDelta(pi, pf, c, jitter) {
  const o = cellOffset(cellHash(pi, c), pi.length);
  const anchor = pi.length === 2 ? 0.5 : 0;
  for (let axis = 0; axis < o.length; axis++) o[axis] = f32(f32(pf[axis] - (c[axis] + anchor)) + f32(jitter * o[axis]));
  return o;
}

const squaredLength = (d) => d.reduce((sum, v) => f32(sum + f32(v * v)), 0);

/**
 * F1² and F2² over the 3x3 (3x3x3) block around P, and the offsets of the cells that give
 * them, with the GLSL's tie rule: a later cell replaces an earlier one only when strictly nearer.
 * @returns {{ dist: [number, number], nearest: number[], second: number[], pi: number[], pf: number[] }}
 */
export function nearestCells(p, jitter) {
  const dimensions = p.length;
  const { pi, pf } = cellOf(p);
  jitter = f32(jitter);
  const dist = [Infinity, Infinity];
  let nearest = null;
  let second = null;
  const visit = (c) => {
    const d = squaredLength(cellDelta(pi, pf, c, jitter));
    if (d < dist[0]) {
      [dist[0], dist[1], second, nearest] = [d, dist[0], nearest, c];
    } else if (d < dist[1]) {
      dist[1] = d;
      second = c;
    }
  };
  // The GLSL's order: 2D by columns (x outer); 3D by z layers, then y rows, then x.
  if (dimensions === 2) for (let i = -1; i <= 1; i++) for (let j = -1; j <= 1; j++) visit([i, j]);
  else for (let k = -1; k <= 1; k++) for (let j = -1; j <= 1; j++) for (let i = -1; i <= 1; i++) visit([i, j, k]);
  return { dist, nearest, second, pi, pf };
}
