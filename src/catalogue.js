// The catalogue: one descriptor per GLSL function of the library, holding every fact that
// the exports, types, CPU reference, WebGL2 helpers, command line, playground, benchmarks and
// README tables need. Nothing else in the project recovers a fact from a function's name.
// It holds no GLSL, so reading it costs a bundle nothing but these few lines.

/**
 * The cells a search visits around P's cell, per axis: offsets `from`..`to`; with
 * `quadrant`, the block moves down by one on each axis where P lies below its cell's anchor.
 * With `rings` > 0, the search is exact in F1: where F1 exceeds a bound on how near a point
 * outside the block can be, it adds the ring of cells around the block, and again, up to
 * `rings` rings (the proof is in the README's Accuracy section). At jitters up to `provenFrom`
 * no ring is ever needed, so the bound is not checked there.
 * @typedef {object} CellularBlock
 * @property {number} from
 * @property {number} to
 * @property {boolean} quadrant
 * @property {number} rings
 * @property {number} provenFrom
 */

/**
 * @typedef {object} CellularFunctionInfo
 * @property {'noise' | 'configurable' | 'brute force'} role what the function is for: noise
 *   to draw; the configurable counterpart (period, seed, metric) of a noise function; or
 *   the wide search that gives a layout's true F1 and F2, for measuring
 * @property {2 | 3 | 4} dimension the dimension of P
 * @property {'mod289' | 'pcg3d'} hash how a cell is hashed: the permutation polynomial
 *   mod 289 (the source document's; repeats every 289 cells) or pcg3d of the int32 cell
 * @property {'centred' | 'shifted' | 'corner' | 'slice'} points where a cell's feature point
 *   lies: `centred`, within jitter·3/7 (z: 5/12) of the cell centre (4D: w within 3/7, from the hash permuted once more); `shifted`, the source's
 *   2×2 layout, offset from the centre by jitter·[1/14, 13/14]; `corner`, the source's 2×2×2
 *   layout, centred offsets about the cell's lower corner; `slice`, centred in the plane and
 *   moved off it by the 3D layout's z offset
 * @property {Readonly<CellularBlock>} block the cells searched for the nearest points
 * @property {number} defaultJitter the jitter of the overload without one
 * @property {'vec2' | 'vec3' | 'float' | 'cellular2DCellResult' | 'cellular3DCellResult' | 'cellular2DGradResult' | 'cellular3DGradResult'} returns
 *   the GLSL type of the result, a key of `results`
 * @property {string | null} configurable the catalogue name of the configurable counterpart
 * @property {'smoothness' | null} parameter the per-draw argument the GLSL function takes
 *   between P and jitter, if any (its range is limits[parameter]): `smoothness` for smooth F1
 * @property {'sphere radius' | null} value what a float result is where the result type does not say
 *   (null: the edge distance, as `returns` 'float' means by default): `sphere radius`, half the
 *   distance from P's nearest point to the point nearest it (Blender's N-Sphere Radius)
 * @property {boolean} euclideanOnly a configurable function that takes period and seed but no metric:
 *   its formula (the gradient, the edge's perpendicular bisector) holds for the Euclidean metric only
 * @property {string | null} bruteForce the catalogue name of the GLSL brute force over the same
 *   feature points, where there is one (on the CPU, `bruteForce(name, …)` serves every function)
 */

// The largest jitters at which the quadrant-picked 2×2 (2×2×2) searches find the true F1 without a wider search.
const EXACT_2X2 = 7 / 12;
const EXACT_2X2X2 = 42 / 107;

/**
 * @param {number} from
 * @param {number} to
 * @param {boolean} [quadrant]
 * @param {number} [rings]
 * @param {number} [provenFrom]
 * @returns {Readonly<CellularBlock>}
 */
const block = (from, to, quadrant = false, rings = 0, provenFrom = 0) => Object.freeze({ from, to, quadrant, rings, provenFrom });
const BLOCK_3 = block(-1, 1);
const BLOCK_2 = block(0, 1);
// The 2×2×2 layout's points sit about the 8 corners around P: the quadrant argument holds as it stands.
const CORNER_2 = block(0, 1, false, 0, EXACT_2X2X2);
// Exact: one ring more where needed (two for Manhattan 3D, whose F1 reaches farther).
const EXACT_3 = block(-1, 1, false, 1);
const EXACT_3_MANHATTAN = block(-1, 1, false, 2);
// 4D under Manhattan reaches 3.71: up to the shell four away (README, Accuracy: argument 1).
const EXACT_4D_MANHATTAN = block(-1, 1, false, 3);
const QUADRANT_2 = block(0, 1, true, 1, EXACT_2X2);
const OCTANT_2 = block(0, 1, true, 1, EXACT_2X2X2);
// Smooth F1's block: every point it leaves out is at least 2.07 from P (README: the error bound).
const SMOOTH_5 = block(-2, 2);
// The configurable 3D smooth F1's: one shell more where F1 exceeds the bound (Manhattan and Minkowski reach past 2.07).
const SMOOTH_5_MANHATTAN = block(-2, 2, false, 1);
/** The brute force's block: enough for F1 and F2 of every layout at every jitter (see glsl/cellular2DBruteForce.glsl). */
export const BRUTE_FORCE_BLOCK = block(-2, 2);

/**
 * @param {Partial<CellularFunctionInfo> & Pick<CellularFunctionInfo, 'dimension' | 'points' | 'block' | 'defaultJitter'>} facts
 * @returns {Readonly<CellularFunctionInfo>}
 */
const entry = (facts) => Object.freeze({ role: 'noise', hash: 'mod289', returns: 'vec2', configurable: null, parameter: null, value: null, euclideanOnly: false, bruteForce: null, ...facts });

/**
 * Every GLSL function of the library (the fractal sums, which take any function, are in
 * `fractals`). Called as pure, so a bundle that never reads the table drops it.
 */
export const catalogue = /* @__PURE__ */ Object.freeze({
  // The source document's four.
  cellular2D: entry({ dimension: 2, points: 'centred', block: BLOCK_3, defaultJitter: 1, configurable: 'cellularPeriodic2D', bruteForce: 'cellular2DBruteForce' }),
  cellular2x2: entry({ dimension: 2, points: 'shifted', block: BLOCK_2, defaultJitter: 0.8 }),
  cellular3D: entry({ dimension: 3, points: 'centred', block: BLOCK_3, defaultJitter: 1, configurable: 'cellularPeriodic3D', bruteForce: 'cellular3DBruteForce' }),
  cellular2x2x2: entry({ dimension: 3, points: 'corner', block: CORNER_2, defaultJitter: 0.8 }),
  // Cell identity, edge distance and gradients over cellular2D's and cellular3D's points.
  cellular2DCell: entry({ dimension: 2, points: 'centred', block: BLOCK_3, defaultJitter: 1, returns: 'cellular2DCellResult', configurable: 'cellularPeriodic2DCell' }),
  cellular3DCell: entry({ dimension: 3, points: 'centred', block: EXACT_3, defaultJitter: 1, returns: 'cellular3DCellResult', configurable: 'cellularPeriodic3DCell' }),
  cellular2DEdge: entry({ dimension: 2, points: 'centred', block: BLOCK_3, defaultJitter: 1, returns: 'float', configurable: 'cellularPeriodic2DEdge' }),
  cellular3DEdge: entry({ dimension: 3, points: 'centred', block: EXACT_3, defaultJitter: 1, returns: 'float', configurable: 'cellularPeriodic3DEdge' }),
  cellular2DGrad: entry({ dimension: 2, points: 'centred', block: BLOCK_3, defaultJitter: 1, returns: 'cellular2DGradResult', configurable: 'cellularPeriodic2DGrad' }),
  cellular3DGrad: entry({ dimension: 3, points: 'centred', block: EXACT_3, defaultJitter: 1, returns: 'cellular3DGradResult', configurable: 'cellularPeriodic3DGrad' }),
  // 2×2 (2×2×2) searches picked by P's quadrant (octant), exact in F1: by proof up to their
  // default jitter, above it with one ring more where needed.
  cellular2x2Exact: entry({ dimension: 2, points: 'centred', block: QUADRANT_2, defaultJitter: EXACT_2X2 }),
  cellular2x2x2Exact: entry({ dimension: 3, points: 'centred', block: OCTANT_2, defaultJitter: EXACT_2X2X2 }),
  // The integer-hash family (WebGL2 only): pcg3d of the int32 cell, no 289-cell repeat.
  cellular2DInt: entry({ dimension: 2, hash: 'pcg3d', points: 'centred', block: EXACT_3, defaultJitter: 1 }),
  cellular2x2Int: entry({ dimension: 2, hash: 'pcg3d', points: 'shifted', block: BLOCK_2, defaultJitter: 0.8 }),
  cellular3DInt: entry({ dimension: 3, hash: 'pcg3d', points: 'centred', block: EXACT_3, defaultJitter: 1 }),
  cellular2x2x2Int: entry({ dimension: 3, hash: 'pcg3d', points: 'corner', block: CORNER_2, defaultJitter: 0.8 }),
  cellular2x2ExactInt: entry({ dimension: 2, hash: 'pcg3d', points: 'centred', block: QUADRANT_2, defaultJitter: EXACT_2X2 }),
  cellular2x2x2ExactInt: entry({ dimension: 3, hash: 'pcg3d', points: 'centred', block: OCTANT_2, defaultJitter: EXACT_2X2X2 }),
  // 4D: cellular3D's layout with a w offset, exact in F1 by a ring where needed (loops, 3D over time).
  cellular4D: entry({ dimension: 4, points: 'centred', block: EXACT_3, defaultJitter: 1, configurable: 'cellularPeriodic4D' }),
  // Smooth F1 over cellular2D's and cellular3D's points: the smooth minimum over the 5x5 (5x5x5) cells.
  cellular2DSmooth: entry({ dimension: 2, points: 'centred', block: SMOOTH_5, defaultJitter: 1, returns: 'float', parameter: 'smoothness', configurable: 'cellularPeriodic2DSmooth' }),
  cellular3DSmooth: entry({ dimension: 3, points: 'centred', block: SMOOTH_5, defaultJitter: 1, returns: 'float', parameter: 'smoothness', configurable: 'cellularPeriodic3DSmooth' }),
  // Blender's N-Sphere Radius over cellular2D's and cellular3D's points: the nearest point's own nearest neighbour.
  cellular2DSphereRadius: entry({ dimension: 2, points: 'centred', block: BLOCK_3, defaultJitter: 1, returns: 'float', value: 'sphere radius', configurable: 'cellularPeriodic2DSphereRadius' }),
  cellular3DSphereRadius: entry({ dimension: 3, points: 'centred', block: EXACT_3, defaultJitter: 1, returns: 'float', value: 'sphere radius', configurable: 'cellularPeriodic3DSphereRadius' }),
  // F1, F2 and F3 over cellular2D's and cellular3D's points, from their 3x3 (3x3x3) blocks.
  cellular2DF3: entry({ dimension: 2, points: 'centred', block: BLOCK_3, defaultJitter: 1, returns: 'vec3', configurable: 'cellularPeriodic2DF3' }),
  cellular3DF3: entry({ dimension: 3, points: 'centred', block: BLOCK_3, defaultJitter: 1, returns: 'vec3', configurable: 'cellularPeriodic3DF3' }),
  // A 2D search whose points sit off the plane, to look like a slice of 3D noise.
  cellularSlice2D: entry({ dimension: 2, points: 'slice', block: BLOCK_3, defaultJitter: 1, configurable: 'cellularPeriodicSlice2D' }),
  // Configurable counterparts: period and seed as arguments, the metric as a macro.
  cellularPeriodic2D: entry({ role: 'configurable', dimension: 2, points: 'centred', block: EXACT_3, defaultJitter: 1 }),
  cellularPeriodic3D: entry({ role: 'configurable', dimension: 3, points: 'centred', block: EXACT_3_MANHATTAN, defaultJitter: 1 }),
  cellularPeriodic4D: entry({ role: 'configurable', dimension: 4, points: 'centred', block: EXACT_4D_MANHATTAN, defaultJitter: 1 }),
  // The cell identity under every metric: the configurable pair's search, keeping the cells.
  cellularPeriodic2DCell: entry({ role: 'configurable', dimension: 2, points: 'centred', block: EXACT_3, defaultJitter: 1, returns: 'cellular2DCellResult' }),
  cellularPeriodic3DCell: entry({ role: 'configurable', dimension: 3, points: 'centred', block: EXACT_3_MANHATTAN, defaultJitter: 1, returns: 'cellular3DCellResult' }),
  // The gradients tiled and seeded: Euclidean only (the gradient is the Euclidean distance's).
  cellularPeriodic2DGrad: entry({ role: 'configurable', dimension: 2, points: 'centred', block: EXACT_3, defaultJitter: 1, returns: 'cellular2DGradResult', euclideanOnly: true }),
  cellularPeriodic3DGrad: entry({ role: 'configurable', dimension: 3, points: 'centred', block: EXACT_3, defaultJitter: 1, returns: 'cellular3DGradResult', euclideanOnly: true }),
  // The edge distances tiled and seeded: Euclidean only (the border is the perpendicular bisector).
  cellularPeriodic2DEdge: entry({ role: 'configurable', dimension: 2, points: 'centred', block: EXACT_3, defaultJitter: 1, returns: 'float', euclideanOnly: true }),
  cellularPeriodic3DEdge: entry({ role: 'configurable', dimension: 3, points: 'centred', block: EXACT_3, defaultJitter: 1, returns: 'float', euclideanOnly: true }),
  // Smooth F1 tiled and seeded, under every metric: the 5x5 (5x5x5) cells, and in 3D the shell three away where F1 may lie there.
  cellularPeriodic2DSmooth: entry({ role: 'configurable', dimension: 2, points: 'centred', block: SMOOTH_5, defaultJitter: 1, returns: 'float', parameter: 'smoothness' }),
  cellularPeriodic3DSmooth: entry({ role: 'configurable', dimension: 3, points: 'centred', block: SMOOTH_5_MANHATTAN, defaultJitter: 1, returns: 'float', parameter: 'smoothness' }),
  // F1, F2 and F3 tiled and seeded, under every metric: the configurable pair's search, keeping three.
  cellularPeriodic2DF3: entry({ role: 'configurable', dimension: 2, points: 'centred', block: EXACT_3, defaultJitter: 1, returns: 'vec3' }),
  cellularPeriodic3DF3: entry({ role: 'configurable', dimension: 3, points: 'centred', block: EXACT_3_MANHATTAN, defaultJitter: 1, returns: 'vec3' }),
  // The n-sphere radius tiled and seeded: Euclidean only, as Blender's (its exactness proof bounds Euclidean distances).
  cellularPeriodic2DSphereRadius: entry({ role: 'configurable', dimension: 2, points: 'centred', block: EXACT_3, defaultJitter: 1, returns: 'float', value: 'sphere radius', euclideanOnly: true }),
  cellularPeriodic3DSphereRadius: entry({ role: 'configurable', dimension: 3, points: 'centred', block: EXACT_3, defaultJitter: 1, returns: 'float', value: 'sphere radius', euclideanOnly: true }),
  // The slice tiled and seeded: Euclidean only (another metric's F1 reaches past the ring two away).
  cellularPeriodicSlice2D: entry({ role: 'configurable', dimension: 2, points: 'slice', block: EXACT_3, defaultJitter: 1, euclideanOnly: true }),
  // Brute force over cellular2D's and cellular3D's points, for measuring.
  cellular2DBruteForce: entry({ role: 'brute force', dimension: 2, points: 'centred', block: BRUTE_FORCE_BLOCK, defaultJitter: 1 }),
  cellular3DBruteForce: entry({ role: 'brute force', dimension: 3, points: 'centred', block: BRUTE_FORCE_BLOCK, defaultJitter: 1 }),
});

/** @typedef {keyof typeof catalogue} CellularFunction */

/** Fractal sums over any function and output: each a GLSL function of vec2 or vec3 P. */
export const fractals = /* @__PURE__ */ Object.freeze({
  fbm: Object.freeze({ name: 'cellularFbm' }),
  ridged: Object.freeze({ name: 'cellularRidged' }),
});

/** @typedef {keyof typeof fractals} CellularFractal */

/**
 * The metrics of the configurable functions: the value CELLULAR_METRIC is defined to.
 * Minkowski takes an exponent p (limits.minkowski; CELLULAR_MINKOWSKI_EXPONENT in GLSL).
 */
export const metrics = Object.freeze({
  euclidean: 'CELLULAR_EUCLIDEAN',
  manhattan: 'CELLULAR_MANHATTAN',
  chebyshev: 'CELLULAR_CHEBYSHEV',
  minkowski: 'CELLULAR_MINKOWSKI',
});

/** @typedef {keyof typeof metrics} CellularMetric */

/**
 * The name of every GLSL snippet the library ships: each catalogue function and each fractal sum.
 * @type {readonly string[]}
 */
export const snippetNames = /* @__PURE__ */ Object.freeze([...Object.keys(catalogue), ...Object.values(fractals).map((f) => f.name)]);

/**
 * The catalogue function a program calls: the variant, or with `configurable` its counterpart.
 * @param {CellularFunction} variant
 * @param {boolean} configurable
 * @returns {CellularFunction}
 */
export const drawnFunction = (variant, configurable) => (configurable ? catalogue[variant].configurable : variant);

/** Why a configurable function refuses a metric other than Euclidean, or null where it takes every metric. */
export const euclideanOnlyReason = (/** @type {CellularFunction} */ name) =>
  catalogue[name].euclideanOnly ? `${name} takes a period and seed but no metric: its ${catalogue[name].returns.endsWith('GradResult') ? 'gradient is' : catalogue[name].value === 'sphere radius' || catalogue[name].points === 'slice' ? 'exactness proof is' : 'edge distance is'} the Euclidean distance's; metric must be "euclidean"` : null;

/** Whether a function hashes integer cells, so also takes P as an int cell and a fraction (WebGL2 only). */
export const takesCells = (/** @type {CellularFunction} */ name) => catalogue[name].hash === 'pcg3d';

/**
 * Whether a function takes any int32 seed: the integer-hash functions. 2D ones hash it as
 * pcg3d's third input (2D cells leave it spare), 3D ones add it inside pcg3d (cellular-pcg.glsl).
 */
export const takesIntSeed = (/** @type {CellularFunction} */ name) => catalogue[name].hash === 'pcg3d';

/** The number of feature points a function's block holds: what its search costs. */
export const pointCount = (/** @type {CellularFunction} */ name) => {
  const { block, dimension } = catalogue[name];
  return (block.to - block.from + 1) ** dimension;
};

