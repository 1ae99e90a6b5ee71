// webgl-cellular/cpu: every function of the catalogue on the CPU, with float32 semantics,
// by the same name; the brute force that gives the true F1 and F2 of any of them; a float64
// fast path; fractal sums; and the output mappings. Works in Node and browsers. Each
// function is a thin wrapper made from its catalogue descriptor (entry-points.js).
import { distanceFunction, richFunction } from './entry-points.js';
import { fractal } from './fractal.js';

/** @typedef {[number, number]} Point2 P as [x, y] */
/** @typedef {[number, number, number]} Point3 P as [x, y, z] */
/** @typedef {{ cell: [number, number], fraction: [number, number] }} CellPoint2 P as an int32 cell and a fraction: P = cell + fraction */
/** @typedef {{ cell: [number, number, number], fraction: [number, number, number] }} CellPoint3 */
/** @typedef {import('../catalogue.js').CellularMetric} CellularMetric */

/**
 * @typedef {object} PeriodicOptions
 * @property {number[]} [period] integers in limits.period, one per axis; untiled (limits.period.max) by default
 * @property {number} [seed] an integer in limits.seed: which of 17 uncorrelated patterns; defaults.seed by default
 * @property {CellularMetric} [metric] defaults.metric by default
 */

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
 * @callback Distances2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the function's catalogue defaultJitter if left out
 * @returns {[number, number]} [F1, F2], float32 values
 */
/**
 * @callback Distances3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the function's catalogue defaultJitter if left out
 * @returns {[number, number]} [F1, F2], float32 values
 */
/**
 * @callback IntegerDistances2D
 * @param {Point2 | CellPoint2} point [x, y] (|x|, |y| < 2^31), or an int32 cell and a fraction
 * @param {number} [jitter] in limits.jitter; the function's catalogue defaultJitter if left out
 * @returns {[number, number]} [F1, F2], float32 values
 */
/**
 * @callback IntegerDistances3D
 * @param {Point3 | CellPoint3} point [x, y, z] (each below 2^31 in size), or an int32 cell and a fraction
 * @param {number} [jitter] in limits.jitter; the function's catalogue defaultJitter if left out
 * @returns {[number, number]} [F1, F2], float32 values
 */
/**
 * @callback Periodic2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options]
 * @returns {[number, number]} [F1, F2] under the metric, float32 values
 */
/**
 * @callback Periodic3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options]
 * @returns {[number, number]} [F1, F2] under the metric, float32 values
 */
/**
 * @callback Cell2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @returns {CellularCellResult}
 */
/**
 * @callback Cell3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @returns {CellularCellResult}
 */
/**
 * @callback Edge2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @returns {number} the distance from P to the border of its Voronoi cell
 */
/**
 * @callback Edge3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @returns {number} the distance from P to the border of its Voronoi cell
 */
/**
 * @callback Grad2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @returns {CellularGradResult}
 */
/**
 * @callback Grad3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @returns {CellularGradResult}
 */

// The source document's four.
/** cellular2D on the CPU: F1 and F2 over a 3x3 cell search, as the GLSL computes them. @type {Distances2D} */
export const cellular2D = distanceFunction('cellular2D');
/** cellular2x2 on the CPU: F1 and F2 over a 2x2 cell search (F2 approximate). @type {Distances2D} */
export const cellular2x2 = distanceFunction('cellular2x2');
/** cellular3D on the CPU: F1 and F2 over a 3x3x3 cell search. @type {Distances3D} */
export const cellular3D = distanceFunction('cellular3D');
/** cellular2x2x2 on the CPU: F1 and F2 over a 2x2x2 cell search (F2 approximate). @type {Distances3D} */
export const cellular2x2x2 = distanceFunction('cellular2x2x2');

// Cell identity, edge distance and gradients over cellular2D's and cellular3D's points.
/** cellular2DCell on the CPU: cellular2D with the nearest two feature points and their cells' values. @type {Cell2D} */
export const cellular2DCell = richFunction('cellular2DCell');
/** cellular3DCell on the CPU: cellular3D with the nearest two feature points and their cells' values. @type {Cell3D} */
export const cellular3DCell = richFunction('cellular3DCell');
/** cellular2DEdge on the CPU: the distance from P to the border of its Voronoi cell. @type {Edge2D} */
export const cellular2DEdge = richFunction('cellular2DEdge');
/** cellular3DEdge on the CPU: the distance from P to the border of its Voronoi cell. @type {Edge3D} */
export const cellular3DEdge = richFunction('cellular3DEdge');
/** cellular2DGrad on the CPU: cellular2D with the analytic gradients of F1 and F2. @type {Grad2D} */
export const cellular2DGrad = richFunction('cellular2DGrad');
/** cellular3DGrad on the CPU: cellular3D with the analytic gradients of F1 and F2. @type {Grad3D} */
export const cellular3DGrad = richFunction('cellular3DGrad');

// The 2×2 (2×2×2) searches picked by P's quadrant (octant), F1 exact up to their default jitter.
/** cellular2x2Exact on the CPU: cellular2D's points over the 2x2 block picked by P's quadrant. @type {Distances2D} */
export const cellular2x2Exact = distanceFunction('cellular2x2Exact');
/** cellular2x2x2Exact on the CPU: cellular3D's points over the 2x2x2 block picked by P's octant. @type {Distances3D} */
export const cellular2x2x2Exact = distanceFunction('cellular2x2x2Exact');

// The integer-hash family: pcg3d of the int32 cell, exact far from the origin.
/** cellular2DInt on the CPU: 3x3 search, pcg3d hash. @type {IntegerDistances2D} */
export const cellular2DInt = distanceFunction('cellular2DInt');
/** cellular2x2Int on the CPU: 2x2 search, pcg3d hash. @type {IntegerDistances2D} */
export const cellular2x2Int = distanceFunction('cellular2x2Int');
/** cellular3DInt on the CPU: 3x3x3 search, pcg3d hash. @type {IntegerDistances3D} */
export const cellular3DInt = distanceFunction('cellular3DInt');
/** cellular2x2x2Int on the CPU: 2x2x2 search, pcg3d hash. @type {IntegerDistances3D} */
export const cellular2x2x2Int = distanceFunction('cellular2x2x2Int');
/** cellular2x2ExactInt on the CPU: cellular2x2Exact's search over pcg3d points. @type {IntegerDistances2D} */
export const cellular2x2ExactInt = distanceFunction('cellular2x2ExactInt');
/** cellular2x2x2ExactInt on the CPU: cellular2x2x2Exact's search over pcg3d points. @type {IntegerDistances3D} */
export const cellular2x2x2ExactInt = distanceFunction('cellular2x2x2ExactInt');

/** cellularSlice2D on the CPU: cellular2D's points, each displaced in z, 3D distances. @type {Distances2D} */
export const cellularSlice2D = distanceFunction('cellularSlice2D');

/** cellularPeriodic2D on the CPU: cellular2D's search, tiling with a period, under a seed and a metric. @type {Periodic2D} */
export const cellularPeriodic2D = distanceFunction('cellularPeriodic2D');
/** cellularPeriodic3D on the CPU: cellular3D's search, tiling with a period, under a seed and a metric. @type {Periodic3D} */
export const cellularPeriodic3D = distanceFunction('cellularPeriodic3D');

/** cellular2DBruteForce on the CPU: the true F1 and F2 of cellular2D's points (5x5 cells). @type {Distances2D} */
export const cellular2DBruteForce = distanceFunction('cellular2DBruteForce');
/** cellular3DBruteForce on the CPU: the true F1 and F2 of cellular3D's points (5x5x5 cells). @type {Distances3D} */
export const cellular3DBruteForce = distanceFunction('cellular3DBruteForce');

/**
 * @typedef {object} FractalOptions
 * @property {number} [octaves] an integer in limits.octaves; defaults.octaves if left out
 * @property {number} [lacunarity] frequency factor between octaves; defaults.lacunarity if left out
 * @property {number} [gain] weight factor between octaves; defaults.gain if left out
 */

/**
 * cellularFbm on the CPU: the weighted mean of `basis` at point × lacunarity^k, weights gain^k.
 * @param {(point: number[]) => number} basis e.g. (p) => cellular2D(p)[0]
 * @param {Point2 | Point3} point
 * @param {FractalOptions} [options]
 * @returns {number} in the basis's range
 */
export function cellularFbm(basis, point, options = {}) {
  return fractal(basis, point, options, false, 'cellularFbm');
}

/**
 * cellularRidged on the CPU: as cellularFbm, each octave folded into (1 - clamp(v, 0, 1))².
 * @param {(point: number[]) => number} basis
 * @param {Point2 | Point3} point
 * @param {FractalOptions} [options]
 * @returns {number} in [0, 1]
 */
export function cellularRidged(basis, point, options = {}) {
  return fractal(basis, point, options, true, 'cellularRidged');
}

export { bruteForce } from './entry-points.js';
export { fastCellular2D, fastCellular2x2, fastCellular3D, fastCellular2x2x2, fastFunctions, FAST_AGREEMENT } from './fast.js';
export { outputValue } from './outputs.js';
