// Which cells of cellular2D's 3x3 (cellular3D's 3x3x3) block hold the nearest and
// second-nearest feature points, and the vector from a given cell's point to P: the CPU side
// of glsl/cellular-nearest2D.glsl and cellular-nearest3D.glsl. The winners come from the one
// cell search (search.js), with the GLSL's tie rule; the deltas round exactly as it does.
import { f32, fract, mod289, permute } from './float32.js';
import { familyOf, TABLE_ORIGIN } from './families.js';
import { exactSearch } from './exact-search.js';
import { EUCLIDEAN } from './metric.js';

// The cell, edge and gradient functions all search these points.
const FAMILY = familyOf('cellular2D');

/** P's cell mod289(floor(P)), and P inside it: fract(P) in 2D, fract(P) - 0.5 in 3D, as the GLSL. */
export function cellOf(p) {
  const anchor = p.length === 2 ? 0 : 0.5;
  const coords = Array.from(p, f32);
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
  const n = h + TABLE_ORIGIN;
  const xy = [FAMILY.offsetX[n], FAMILY.offsetY[n]];
  return dimensions === 2 ? xy : [...xy, FAMILY.offsetZ[n]];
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

/**
 * F1 and F2 over the 3x3 (3x3x3) block around P, widened where the block asks (cellular3D's
 * is), and the offsets of the cells that give them, with the GLSL's tie rule: a later cell
 * replaces an earlier one only when strictly nearer.
 * @param {ArrayLike<number>} p [x, y] or [x, y, z]
 * @param {number} jitter
 * @param {Readonly<import('../catalogue.js').CellularBlock>} block the calling function's
 * @returns {{ F: [number, number], nearest: number[], second: number[], pi: number[], pf: number[] }}
 */
export function nearestCells(p, jitter, block) {
  const dimensions = p.length;
  const { pi, pf } = cellOf(p);
  const coords = Array.from(p, f32);
  const cell = coords.map(Math.floor);
  const fraction = coords.map(fract);
  const winners = new Int32Array(2 * dimensions);
  const F = exactSearch(FAMILY, EUCLIDEAN, cell, fraction, jitter, block, winners);
  return { F, nearest: Array.from(winners.subarray(0, dimensions)), second: Array.from(winners.subarray(dimensions)), pi, pf };
}
