// The integer-hash family on the CPU: each function as a cell index plus a fraction
// (cellular2DIntCell) and as a plain point (cellular2DInt), and its exact brute force.
import { f32 } from './float32.js';
import { searchInt2D, searchInt3D, centred, shifted } from './integer-search.js';

// The plain entry points split P as the GLSL does: ivec(floor(P)) and fract(P).
const cellOf = (x) => Math.floor(f32(x)) | 0;
const fractionOf = (x) => f32(f32(x) - Math.floor(f32(x)));

/**
 * cellular2DInt on the CPU at P = cell + fraction: 3x3 search, pcg3d hash.
 * @param {number} cellX int32 cell index
 * @param {number} cellY
 * @param {number} fx fraction in [0, 1)
 * @param {number} fy
 * @param {number} [jitter=1] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellular2DIntCell(cellX, cellY, fx, fy, jitter = 1) {
  return searchInt2D(cellX, cellY, fx, fy, jitter, centred, -1, 1);
}

/**
 * cellular2x2Int on the CPU at P = cell + fraction: 2x2 search, pcg3d hash.
 * @param {number} cellX int32 cell index
 * @param {number} cellY
 * @param {number} fx fraction in [0, 1)
 * @param {number} fy
 * @param {number} [jitter=0.8] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellular2x2IntCell(cellX, cellY, fx, fy, jitter = 0.8) {
  return searchInt2D(cellX, cellY, fx, fy, jitter, shifted, 0, 1);
}

/**
 * cellular2x2ExactInt on the CPU at P = cell + fraction: F1 exact for jitter <= 7/12.
 * @param {number} cellX int32 cell index
 * @param {number} cellY
 * @param {number} fx fraction in [0, 1)
 * @param {number} fy
 * @param {number} [jitter=7/12] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellular2x2ExactIntCell(cellX, cellY, fx, fy, jitter = 7 / 12) {
  return searchInt2D(cellX, cellY, fx, fy, jitter, centred, 0, 1, true);
}

/**
 * cellular3DInt on the CPU at P = cell + fraction: 3x3x3 search, pcg3d hash.
 * @param {number} cellX int32 cell index
 * @param {number} cellY
 * @param {number} cellZ
 * @param {number} fx fraction in [0, 1)
 * @param {number} fy
 * @param {number} fz
 * @param {number} [jitter=1] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellular3DIntCell(cellX, cellY, cellZ, fx, fy, fz, jitter = 1) {
  return searchInt3D(cellX, cellY, cellZ, fx, fy, fz, jitter, 0.5, -1, 1);
}

/**
 * cellular2x2x2Int on the CPU at P = cell + fraction: 2x2x2 search, pcg3d hash.
 * @param {number} cellX int32 cell index
 * @param {number} cellY
 * @param {number} cellZ
 * @param {number} fx fraction in [0, 1)
 * @param {number} fy
 * @param {number} fz
 * @param {number} [jitter=0.8] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellular2x2x2IntCell(cellX, cellY, cellZ, fx, fy, fz, jitter = 0.8) {
  return searchInt3D(cellX, cellY, cellZ, fx, fy, fz, jitter, 0, 0, 1);
}

/**
 * cellular2x2x2ExactInt on the CPU at P = cell + fraction: F1 exact for jitter <= 42/107.
 * @param {number} cellX int32 cell index
 * @param {number} cellY
 * @param {number} cellZ
 * @param {number} fx fraction in [0, 1)
 * @param {number} fy
 * @param {number} fz
 * @param {number} [jitter=42/107] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellular2x2x2ExactIntCell(cellX, cellY, cellZ, fx, fy, fz, jitter = 42 / 107) {
  return searchInt3D(cellX, cellY, cellZ, fx, fy, fz, jitter, 0.5, 0, 1, true);
}

/**
 * cellular2DInt on the CPU at a point, split as the GLSL's vec2 entry point splits it.
 * @param {number} x |x| < 2^31
 * @param {number} y
 * @param {number} [jitter=1] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export const cellular2DInt = (x, y, jitter = 1) => cellular2DIntCell(cellOf(x), cellOf(y), fractionOf(x), fractionOf(y), jitter);

/**
 * cellular2x2Int on the CPU at a point.
 * @param {number} x |x| < 2^31
 * @param {number} y
 * @param {number} [jitter=0.8] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export const cellular2x2Int = (x, y, jitter = 0.8) => cellular2x2IntCell(cellOf(x), cellOf(y), fractionOf(x), fractionOf(y), jitter);

/**
 * cellular2x2ExactInt on the CPU at a point.
 * @param {number} x |x| < 2^31
 * @param {number} y
 * @param {number} [jitter=7/12] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export const cellular2x2ExactInt = (x, y, jitter = 7 / 12) =>
  cellular2x2ExactIntCell(cellOf(x), cellOf(y), fractionOf(x), fractionOf(y), jitter);

/**
 * cellular3DInt on the CPU at a point.
 * @param {number} x |x| < 2^31
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=1] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export const cellular3DInt = (x, y, z, jitter = 1) =>
  cellular3DIntCell(cellOf(x), cellOf(y), cellOf(z), fractionOf(x), fractionOf(y), fractionOf(z), jitter);

/**
 * cellular2x2x2Int on the CPU at a point.
 * @param {number} x |x| < 2^31
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=0.8] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export const cellular2x2x2Int = (x, y, z, jitter = 0.8) =>
  cellular2x2x2IntCell(cellOf(x), cellOf(y), cellOf(z), fractionOf(x), fractionOf(y), fractionOf(z), jitter);

/**
 * cellular2x2x2ExactInt on the CPU at a point.
 * @param {number} x |x| < 2^31
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=42/107] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export const cellular2x2x2ExactInt = (x, y, z, jitter = 42 / 107) =>
  cellular2x2x2ExactIntCell(cellOf(x), cellOf(y), cellOf(z), fractionOf(x), fractionOf(y), fractionOf(z), jitter);

const LAYOUTS_2D = { cellular2DInt: centred, cellular2x2Int: shifted, cellular2x2ExactInt: centred };
const ANCHORS_3D = { cellular3DInt: 0.5, cellular2x2x2Int: 0, cellular2x2x2ExactInt: 0.5 };

function checkLayout(layout, allowed) {
  if (!Object.hasOwn(allowed, layout)) {
    throw new Error(`webgl-cellular: unknown layout ${JSON.stringify(layout)}; use one of ${Object.keys(allowed).join(', ')}`);
  }
}

/**
 * The true F1 and F2 of an integer-hash 2D function's feature points at a point: a brute
 * force over the 5x5 cells around P, with the same float32 distances as the fast search.
 * @param {number} x |x| < 2^31
 * @param {number} y
 * @param {number} [jitter=1] in [0, 1]
 * @param {'cellular2DInt' | 'cellular2x2Int' | 'cellular2x2ExactInt'} [layout='cellular2DInt']
 * @returns {[number, number]} [F1, F2]
 */
export function exactCellular2DInt(x, y, jitter = 1, layout = 'cellular2DInt') {
  checkLayout(layout, LAYOUTS_2D);
  return searchInt2D(cellOf(x), cellOf(y), fractionOf(x), fractionOf(y), jitter, LAYOUTS_2D[layout], -2, 2);
}

/**
 * The true F1 and F2 of an integer-hash 3D function's feature points at a point: a brute
 * force over the 5x5x5 cubes around P.
 * @param {number} x |x| < 2^31
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=1] in [0, 1]
 * @param {'cellular3DInt' | 'cellular2x2x2Int' | 'cellular2x2x2ExactInt'} [layout='cellular3DInt']
 * @returns {[number, number]} [F1, F2]
 */
export function exactCellular3DInt(x, y, z, jitter = 1, layout = 'cellular3DInt') {
  checkLayout(layout, ANCHORS_3D);
  return searchInt3D(cellOf(x), cellOf(y), cellOf(z), fractionOf(x), fractionOf(y), fractionOf(z), jitter, ANCHORS_3D[layout], -2, 2);
}
