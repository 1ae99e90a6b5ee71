// The types of the CPU reference's functions (JSDoc only): the point shapes, the options,
// the rich results, and one callback per kind of function, which src/generated/cpu.js
// gives each catalogue function.

/** @typedef {[number, number]} Point2 P as [x, y] */
/** @typedef {[number, number, number]} Point3 P as [x, y, z] */
/** @typedef {[number, number, number, number]} Point4 P as [x, y, z, w] */
/** @typedef {{ cell: [number, number], fraction: [number, number] }} SplitPoint2 P as an int32 cell and a fraction: P = cell + fraction */
/** @typedef {{ cell: [number, number, number], fraction: [number, number, number] }} SplitPoint3 */
/** @typedef {import('../catalogue.js').CellularMetric} CellularMetric */

/**
 * @typedef {object} PeriodicOptions
 * @property {[number, number] | [number, number, number] | [number, number, number, number]} [period] integers in limits.period, one per axis; untiled (limits.period.max) by default
 * @property {number} [seed] an integer in limits.seed: which of 17 uncorrelated patterns; defaults.seed by default
 * @property {CellularMetric} [metric] defaults.metric by default
 * @property {number} [minkowski] the Minkowski metric's exponent p, in limits.minkowski; defaults.minkowski by default; only with metric 'minkowski'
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
 * @callback Distances4D
 * @param {Point4} point
 * @param {number} [jitter] in limits.jitter; the function's catalogue defaultJitter if left out
 * @returns {[number, number]} [F1, F2], float32 values
 */
/**
 * @callback IntegerDistances2D
 * @param {Point2 | SplitPoint2} point [x, y] (|x|, |y| < 2^31), or an int32 cell and a fraction
 * @param {number} [jitter] in limits.jitter; the function's catalogue defaultJitter if left out
 * @param {{ seed?: number }} [options] seed: any int32 (limits.intSeed), 0 if left out
 * @returns {[number, number]} [F1, F2], float32 values
 */
/**
 * @callback IntegerDistances3D
 * @param {Point3 | SplitPoint3} point [x, y, z] (each below 2^31 in size), or an int32 cell and a fraction
 * @param {number} [jitter] in limits.jitter; the function's catalogue defaultJitter if left out
 * @param {{ seed?: number }} [options] seed: any int32 (limits.intSeed), 0 if left out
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
 * @callback Periodic4D
 * @param {Point4} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options]
 * @returns {[number, number]} [F1, F2] under the metric, float32 values
 */
/**
 * @callback PeriodicCell2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options]
 * @returns {CellularCellResult} F under the metric, the nearest two points under it and their cells' values
 */
/**
 * @callback PeriodicCell3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options]
 * @returns {CellularCellResult} F under the metric, the nearest two points under it and their cells' values
 */
/**
 * @callback PeriodicGrad2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options] period and seed; metric 'euclidean' only
 * @returns {CellularGradResult}
 */
/**
 * @callback PeriodicGrad3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options] period and seed; metric 'euclidean' only
 * @returns {CellularGradResult}
 */
/**
 * @callback PeriodicEdge2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options] period and seed; metric 'euclidean' only
 * @returns {number} the distance from P to the border of its Voronoi cell
 */
/**
 * @callback PeriodicEdge3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options] period and seed; metric 'euclidean' only
 * @returns {number} the distance from P to the border of its Voronoi cell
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

export {};

/**
 * @typedef {object} SmoothOptions
 * @property {number} [smoothness] in limits.smoothness: 0 is F1; defaults.smoothness by default
 */
/**
 * @callback Smooth2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {SmoothOptions} [options]
 * @returns {number} smooth F1, float32
 */
/**
 * @callback Smooth3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {SmoothOptions} [options]
 * @returns {number} smooth F1, float32
 */
/**
 * @callback SphereRadius2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @returns {number} half the distance from P's nearest feature point to the point nearest it
 */
/**
 * @callback SphereRadius3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @returns {number} half the distance from P's nearest feature point to the point nearest it
 */
/**
 * @callback ThreeDistances2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @returns {[number, number, number]} [F1, F2, F3], float32 values
 */
/**
 * @callback ThreeDistances3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @returns {[number, number, number]} [F1, F2, F3], float32 values
 */

/** @typedef {PeriodicOptions & SmoothOptions} PeriodicSmoothOptions */
/**
 * @callback PeriodicSmooth2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicSmoothOptions} [options]
 * @returns {number} smooth F1 under the metric, float32
 */
/**
 * @callback PeriodicSmooth3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicSmoothOptions} [options]
 * @returns {number} smooth F1 under the metric, float32
 */
/**
 * @callback PeriodicThreeDistances2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options]
 * @returns {[number, number, number]} [F1, F2, F3] under the metric, float32 values
 */
/**
 * @callback PeriodicThreeDistances3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options]
 * @returns {[number, number, number]} [F1, F2, F3] under the metric, float32 values
 */
/**
 * @callback PeriodicSphereRadius2D
 * @param {Point2} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options] period and seed; metric 'euclidean' only
 * @returns {number} half the distance from P's nearest point to the point nearest it, float32
 */
/**
 * @callback PeriodicSphereRadius3D
 * @param {Point3} point
 * @param {number} [jitter] in limits.jitter; the catalogue's defaultJitter if left out
 * @param {PeriodicOptions} [options] period and seed; metric 'euclidean' only
 * @returns {number} half the distance from P's nearest point to the point nearest it, float32
 */
