// webgl-cellular/cpu: the cellular functions on the CPU, with float32 semantics, and
// an exact brute-force search over the same feature points. Works in Node and browsers.
import { search2D, search3D } from './search.js';
import { centredOffset2D, shiftedOffset2D } from './feature-points.js';
import { periodicSearch2D, periodicSearch3D } from './periodic.js';
import { sliceSearch2D } from './slice.js';
import { fractal } from './fractal.js';
import { cellularCell } from './cell.js';
import { cellularEdge } from './edge.js';
import { cellularGrad } from './gradient.js';

/**
 * cellular2D on the CPU: F1 and F2 over a 3x3 cell search, as the GLSL computes them.
 * @param {number} x
 * @param {number} y
 * @param {number} [jitter=1] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellular2D(x, y, jitter = 1) {
  return search2D(x, y, jitter, centredOffset2D, -1, 1);
}

/**
 * cellular2x2 on the CPU: F1 and F2 over a 2x2 cell search (F2 approximate).
 * @param {number} x
 * @param {number} y
 * @param {number} [jitter=0.8] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellular2x2(x, y, jitter = 0.8) {
  return search2D(x, y, jitter, shiftedOffset2D, 0, 1);
}

/**
 * cellular3D on the CPU: F1 and F2 over a 3x3x3 cell search.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=1] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellular3D(x, y, z, jitter = 1) {
  return search3D(x, y, z, jitter, 0.5, -1, 1);
}

/**
 * cellular2x2x2 on the CPU: F1 and F2 over a 2x2x2 cell search (F2 approximate).
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=0.8] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellular2x2x2(x, y, z, jitter = 0.8) {
  return search3D(x, y, z, jitter, 0, 0, 1);
}

/**
 * cellular2x2Exact on the CPU: cellular2D's feature points over the 2x2 block picked by
 * P's quadrant; F1 is exact for jitter <= 7/12.
 * @param {number} x
 * @param {number} y
 * @param {number} [jitter=7/12] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellular2x2Exact(x, y, jitter = 7 / 12) {
  return search2D(x, y, jitter, centredOffset2D, 0, 1, true);
}

/**
 * cellular2x2x2Exact on the CPU: cellular3D's feature points over the 2x2x2 block picked
 * by P's octant; F1 is exact for jitter <= 42/107.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=42/107] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellular2x2x2Exact(x, y, z, jitter = 42 / 107) {
  return search3D(x, y, z, jitter, 0.5, 0, 1, true);
}

// The cell and gradient functions search cellular2D's and cellular3D's feature points.
const LAYOUTS_2D = {
  cellular2D: centredOffset2D,
  cellular2x2: shiftedOffset2D,
  cellular2x2Exact: centredOffset2D,
  cellular2DCell: centredOffset2D,
  cellular2DGrad: centredOffset2D,
};
const ANCHORS_3D = { cellular3D: 0.5, cellular2x2x2: 0, cellular2x2x2Exact: 0.5, cellular3DCell: 0.5, cellular3DGrad: 0.5 };

function unknownLayout(layout, allowed) {
  return new Error(`webgl-cellular: unknown layout ${JSON.stringify(layout)}; use one of ${Object.keys(allowed).join(', ')}`);
}

/**
 * The true F1 and F2 of a 2D function's feature points: a brute-force search of the 5x5
 * cells around P, with the same float32 distances as the fast search.
 * @param {number} x
 * @param {number} y
 * @param {number} [jitter=1] in [0, 1]
 * @param {'cellular2D' | 'cellular2x2' | 'cellular2x2Exact' | 'cellular2DCell' | 'cellular2DGrad' | 'cellularSlice2D'} [layout='cellular2D']
 *   whose feature points to use
 * @returns {[number, number]} [F1, F2]
 */
export function exactCellular2D(x, y, jitter = 1, layout = 'cellular2D') {
  // cellularSlice2D's points also sit off the plane: its own distances, over the same cells.
  if (layout === 'cellularSlice2D') return sliceSearch2D(x, y, jitter, -2, 2);
  if (!Object.hasOwn(LAYOUTS_2D, layout)) throw unknownLayout(layout, { ...LAYOUTS_2D, cellularSlice2D: sliceSearch2D });
  return search2D(x, y, jitter, LAYOUTS_2D[layout], -2, 2);
}

/**
 * The true F1 and F2 of a 3D function's feature points: a brute-force search of the
 * 5x5x5 cells around P, with the same float32 distances as the fast search.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=1] in [0, 1]
 * @param {'cellular3D' | 'cellular2x2x2' | 'cellular2x2x2Exact' | 'cellular3DCell' | 'cellular3DGrad'} [layout='cellular3D']
 *   whose feature points to use
 * @returns {[number, number]} [F1, F2]
 */
export function exactCellular3D(x, y, z, jitter = 1, layout = 'cellular3D') {
  if (!Object.hasOwn(ANCHORS_3D, layout)) throw unknownLayout(layout, ANCHORS_3D);
  return search3D(x, y, z, jitter, ANCHORS_3D[layout], -2, 2);
}

/**
 * @typedef {object} PeriodicOptions
 * @property {number[]} [period] integers in [1, 289], one per axis; 289 (untiled) by default
 * @property {number} [seed=0] an integer in [0, 16]: which of 17 uncorrelated patterns
 * @property {'euclidean' | 'manhattan' | 'chebyshev'} [metric='euclidean']
 */

function checkPeriodic({ period, seed }, axes) {
  if (period !== undefined && !(Array.isArray(period) && period.length === axes && period.every((p) => Number.isInteger(p) && p >= 1 && p <= 289))) {
    throw new Error(`webgl-cellular: period must be ${axes} integers in [1, 289], got ${JSON.stringify(period)}`);
  }
  if (seed !== undefined && !(Number.isInteger(seed) && seed >= 0 && seed <= 16)) {
    throw new Error(`webgl-cellular: seed must be an integer in [0, 16], got ${JSON.stringify(seed)}`);
  }
}

/**
 * cellularPeriodic2D on the CPU: cellular2D's 3x3 search, tiling with `period`, under a seed
 * and a metric, as the GLSL computes it.
 * @param {number} x
 * @param {number} y
 * @param {number} [jitter=1] in [0, 1]
 * @param {PeriodicOptions} [options]
 * @returns {[number, number]} [F1, F2] under the metric, float32 values
 */
export function cellularPeriodic2D(x, y, jitter = 1, options = {}) {
  checkPeriodic(options, 2);
  return periodicSearch2D(x, y, jitter, options, -1, 1);
}

/**
 * The true F1 and F2 of cellularPeriodic2D's feature points under its metric (5x5 cells).
 * @param {number} x
 * @param {number} y
 * @param {number} [jitter=1]
 * @param {PeriodicOptions} [options]
 * @returns {[number, number]}
 */
export function exactCellularPeriodic2D(x, y, jitter = 1, options = {}) {
  checkPeriodic(options, 2);
  return periodicSearch2D(x, y, jitter, options, -2, 2);
}

/**
 * cellularPeriodic3D on the CPU: cellular3D's 3x3x3 search, tiling with `period`, under a
 * seed and a metric, as the GLSL computes it.

/**
 * @typedef {object} CellularCellResult
 * @property {[number, number]} F [F1, F2], equal to the plain function's bit for bit
 * @property {number[]} nearest the nearest feature point, in P's coordinates
 * @property {number[]} second the second-nearest feature point, in P's coordinates
 * @property {[number, number]} value per-cell values in [0, 1) of the nearest and second cells
 */

/**
 * @typedef {object} CellularGradResult
 * @property {[number, number]} F [F1, F2], equal to the plain function's bit for bit
 * @property {number[]} gradF1 the gradient of F1, a unit vector (zero where F1 = 0)
 * @property {number[]} gradF2 the gradient of F2, a unit vector (zero where F2 = 0)
 */

/**
 * cellular2DCell on the CPU: cellular2D with the nearest two feature points and their cells' values.
 * @param {number} x
 * @param {number} y
 * @param {number} [jitter=1] in [0, 1]
 * @returns {CellularCellResult}
 */
export const cellular2DCell = (x, y, jitter = 1) => cellularCell([x, y], jitter);

/**
 * cellular3DCell on the CPU: cellular3D with the nearest two feature points and their cells' values.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=1] in [0, 1]
 * @param {PeriodicOptions} [options]
 * @returns {[number, number]} [F1, F2] under the metric, float32 values
 */
export function cellularPeriodic3D(x, y, z, jitter = 1, options = {}) {
  checkPeriodic(options, 3);
  return periodicSearch3D(x, y, z, jitter, options, -1, 1);
}

/**
 * The true F1 and F2 of cellularPeriodic3D's feature points under its metric (5x5x5 cubes).
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=1]
 * @param {PeriodicOptions} [options]
 * @returns {[number, number]}
 */
export function exactCellularPeriodic3D(x, y, z, jitter = 1, options = {}) {
  checkPeriodic(options, 3);
  return periodicSearch3D(x, y, z, jitter, options, -2, 2);
}

/**
 * cellularSlice2D on the CPU: cellular2D's points, each displaced in z, 3D distances.
 * @param {number} x
 * @param {number} y
 * @param {number} [jitter=1] in [0, 1]
 * @returns {[number, number]} [F1, F2], float32 values
 */
export function cellularSlice2D(x, y, jitter = 1) {
  return sliceSearch2D(x, y, jitter, -1, 1);
}

/**
 * @typedef {object} FractalOptions
 * @property {number} [octaves=4] an integer in [1, 12]
 * @property {number} [lacunarity=2] frequency factor between octaves
 * @property {number} [gain=0.5] weight factor between octaves
 */

/**
 * cellularFbm on the CPU: the weighted mean of `basis` at point × lacunarity^k, weights gain^k.
 * @param {(...coordinates: number[]) => number} basis e.g. (x, y) => cellular2D(x, y, 1)[0]
 * @param {number[]} point [x, y] or [x, y, z]
 * @param {FractalOptions} [options]
 * @returns {number} in the basis's range
 */
export function cellularFbm(basis, point, options = {}) {
  return fractal(basis, point, options, false);
}

/**
 * cellularRidged on the CPU: as cellularFbm, each octave folded into (1 - clamp(v, 0, 1))².
 * @param {(...coordinates: number[]) => number} basis
 * @param {number[]} point [x, y] or [x, y, z]
 * @param {FractalOptions} [options]
 * @returns {number} in [0, 1]
 */
export function cellularRidged(basis, point, options = {}) {
  return fractal(basis, point, options, true);
}

/**
 * cellular3DCell on the CPU: cellular3D with the nearest two feature points and their cells' values.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=1] in [0, 1]
 * @returns {CellularCellResult}
 */
export const cellular3DCell = (x, y, z, jitter = 1) => cellularCell([x, y, z], jitter);

/**
 * cellular2DEdge on the CPU: the distance from P to the border of its Voronoi cell.
 * @param {number} x
 * @param {number} y
 * @param {number} [jitter=1] in [0, 1]
 * @returns {number}
 */
export const cellular2DEdge = (x, y, jitter = 1) => cellularEdge([x, y], jitter);

/**
 * cellular3DEdge on the CPU: the distance from P to the border of its Voronoi cell.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=1] in [0, 1]
 * @returns {number}
 */
export const cellular3DEdge = (x, y, z, jitter = 1) => cellularEdge([x, y, z], jitter);

/**
 * cellular2DGrad on the CPU: cellular2D with the analytic gradients of F1 and F2.
 * @param {number} x
 * @param {number} y
 * @param {number} [jitter=1] in [0, 1]
 * @returns {CellularGradResult}
 */
export const cellular2DGrad = (x, y, jitter = 1) => cellularGrad([x, y], jitter);

/**
 * cellular3DGrad on the CPU: cellular3D with the analytic gradients of F1 and F2.
 * @param {number} x
 * @param {number} y
 * @param {number} z
 * @param {number} [jitter=1] in [0, 1]
 * @returns {CellularGradResult}
 */
export const cellular3DGrad = (x, y, z, jitter = 1) => cellularGrad([x, y, z], jitter);

// The integer-hash family: cellular2DInt, cellular2DIntCell, exactCellular2DInt and kin.
export * from './integer-hash.js';

export { fastCellular2D, fastCellular2x2, fastCellular3D, fastCellular2x2x2, FAST_AGREEMENT } from './fast.js';

export { outputs } from './outputs.js';
