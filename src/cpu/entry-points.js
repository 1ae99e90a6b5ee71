// The makers of the CPU entry points: each reads a catalogue descriptor (dimension, family,
// block, default jitter, result) and returns the function of that name, its arguments
// checked as the WebGL2 helpers check theirs.
import { catalogue, euclideanOnlyReason, metrics, takesCells, takesIntSeed, BRUTE_FORCE_BLOCK } from '../catalogue.js';
import { limits, defaults } from '../limits.js';
import { CellularError, checkChoice, checkInteger, checkKeys, checkMinkowski, checkNumber, checkPeriod } from '../checks.js';
import { familyOf, tiledFamily, seededFamily } from './families.js';
import { exactSearch } from './exact-search.js';
import { EUCLIDEAN, metricCode } from './metric.js';
import { readPoint, FRACTION } from './point.js';
import { cellularCell } from './cell.js';
import { cellularEdge } from './edge.js';
import { cellularGrad } from './gradient.js';
import { smoothF1 } from './smooth.js';
import { cellularSphereRadius } from './sphere-radius.js';
import { cellularF3 } from './f3.js';

// P's cell in [0..3], its fraction from FRACTION; the calls are synchronous, so one will do.
const split = new Float64Array(2 * FRACTION);

/**
 * Checks jitter against limits.jitter.
 * @param {unknown} jitter
 * @param {string} what the function, for messages
 */
export function checkJitter(jitter, what) {
  const { min, max } = limits.jitter;
  // NaN and non-numbers fail the comparisons, so only a bad jitter goes to checkNumber, which says why.
  if (!(typeof jitter === 'number' && jitter >= min && jitter <= max)) checkNumber(jitter, `${what}: jitter`, min, max);
}

/**
 * What a call of the function `name` needs from its descriptor, read once: lookups by name
 * cost as much as a small search.
 */
function callFacts(name) {
  const { dimension, block, defaultJitter, role, returns, value } = catalogue[name];
  return { name, dimension, block, defaultJitter, role, returns, value, takesCells: takesCells(name), family: role === 'configurable' ? null : familyOf(name) };
}

const NO_OPTIONS = Object.freeze({});

const FACTS = new Map(Object.keys(catalogue).map((name) => [name, callFacts(name)]));

/** Checks point and jitter of a call, and leaves P split in `split`. */
function readArguments(facts, point, jitter) {
  readPoint(point, facts.dimension, facts.takesCells, facts.name, split);
  checkJitter(jitter, facts.name);
}

const cells = { 2: split.subarray(0, 2), 3: split.subarray(0, 3), 4: split.subarray(0, 4) };
const fractions = { 2: split.subarray(FRACTION, FRACTION + 2), 3: split.subarray(FRACTION, FRACTION + 3), 4: split.subarray(FRACTION, FRACTION + 4) };

/** The search of `family` over `block`, widened where it asks, for the P last read into `split`. */
function searchSplit(dimension, family, metric, jitter, block) {
  return exactSearch(family, metric, cells[dimension], fractions[dimension], jitter, block);
}

/** The family of an int-seed function under its options ({ seed }), checked. */
function readIntSeed(name, family, options) {
  checkKeys(options, ['seed'], name);
  const { seed = 0 } = options;
  checkInteger(seed, `${name}: seed`, limits.intSeed);
  return seededFamily(family, seed);
}

/** The names of the options the configurable functions take. */
const CONFIGURABLE_OPTIONS = ['period', 'seed', 'metric', 'minkowski'];

/** The family and metric code of a configurable function's options, checked; `ownOptions` are the function's own, read by the caller. */
function readConfigurable(name, options, ownOptions = []) {
  checkKeys(options, [...CONFIGURABLE_OPTIONS, ...ownOptions], name);
  const { dimension } = catalogue[name];
  const { period = Array(dimension).fill(defaults.period), seed = defaults.seed, metric = defaults.metric, minkowski } = options;
  checkPeriod(period, dimension, limits.period, `${name}: period`);
  checkInteger(seed, `${name}: seed`, limits.seed);
  checkChoice(metric, metrics, 'metric');
  if (metric !== 'euclidean' && euclideanOnlyReason(name)) throw new CellularError(euclideanOnlyReason(name));
  return { family: tiledFamily(period, seed, catalogue[name].points === 'slice'), metric: metricCode(metric, checkMinkowski(metric, minkowski, name)) };
}

/**
 * The function `name` of a vec2-returning descriptor: P (and, if configurable, options) to [F1, F2].
 * @param {import('../catalogue.js').CellularFunction} name
 * @returns {(point: import('./types.js').Point2 | import('./types.js').Point3 | import('./types.js').Point4 | import('./types.js').SplitPoint2 | import('./types.js').SplitPoint3, jitter?: number, options?: import('./types.js').PeriodicOptions) => [number, number]}
 */
export function distanceFunction(name) {
  const facts = FACTS.get(name);
  const { dimension, block, defaultJitter, role, family } = facts;
  if (role === 'configurable') {
    return (point, jitter = defaultJitter, options = {}) => {
      readArguments(facts, point, jitter);
      const tiled = readConfigurable(name, options);
      return searchSplit(dimension, tiled.family, tiled.metric, jitter, block);
    };
  }
  if (takesIntSeed(name)) {
    return (point, jitter = defaultJitter, options = NO_OPTIONS) => {
      readArguments(facts, point, jitter);
      return searchSplit(dimension, readIntSeed(name, family, options), EUCLIDEAN, jitter, block);
    };
  }
  return (point, jitter = defaultJitter, options = undefined) => {
    readArguments(facts, point, jitter);
    if (options !== undefined) throw new CellularError(`${name} takes no options (period, seed and metric are ${catalogue[name].configurable ?? 'the configurable functions'}'s), got ${JSON.stringify(options)}`);
    return searchSplit(dimension, family, EUCLIDEAN, jitter, block);
  };
}

// The functions whose result is richer than [F1, F2], by their result type.
const RICH = {
  vec3: cellularF3,
  cellular2DCellResult: cellularCell,
  cellular3DCellResult: cellularCell,
  float: cellularEdge,
  cellular2DGradResult: cellularGrad,
  cellular3DGradResult: cellularGrad,
};

/**
 * The function `name` of a cell, edge, sphere-radius or gradient descriptor: P to its result.
 * @param {import('../catalogue.js').CellularFunction} name
 * @returns {(point: import('./types.js').Point2 | import('./types.js').Point3, jitter?: number, options?: import('./types.js').PeriodicOptions) => number | import('./types.js').CellularCellResult | import('./types.js').CellularGradResult}
 */
export function richFunction(name) {
  const facts = FACTS.get(name);
  if (facts.role === 'configurable') {
    // The cell, gradient, edge, sphere-radius and F3 results have configurable counterparts (gradient, edge and sphere radius Euclidean only).
    const compute = facts.value === 'sphere radius' ? cellularSphereRadius : RICH[facts.returns];
    if (![cellularCell, cellularGrad, cellularEdge, cellularSphereRadius, cellularF3].includes(compute)) throw new Error(`src/cpu: ${name} is configurable, but only cell, gradient, edge, sphere-radius and F3 results take period and seed here`);
    return (point, jitter = facts.defaultJitter, options = {}) => {
      readArguments(facts, point, jitter);
      return compute(Array.from(point), jitter, facts.block, readConfigurable(name, options));
    };
  }
  // cell.js, edge.js and gradient.js search cellular2D's and cellular3D's points only, over the 3x3 block.
  if (facts.family !== familyOf('cellular2D') || facts.block.from !== -1 || facts.block.to !== 1 || facts.block.quadrant) {
    throw new Error(`src/cpu: ${name}'s points or block have no CPU ${facts.returns} function yet (nearest-cells.js searches the centred mod-289 3x3 block)`);
  }
  const compute = facts.value === 'sphere radius' ? cellularSphereRadius : RICH[facts.returns];
  return (point, jitter = facts.defaultJitter) => {
    readArguments(facts, point, jitter);
    return compute(Array.from(point), jitter, facts.block);
  };
}

/**
 * The function `name` of a smooth F1 descriptor: P, jitter and { smoothness } (configurable:
 * and period, seed, metric, minkowski) to smooth F1.
 * @param {import('../catalogue.js').CellularFunction} name
 * @returns {(point: import('./types.js').Point2 | import('./types.js').Point3, jitter?: number, options?: import('./types.js').SmoothOptions) => number}
 */
export function smoothFunction(name) {
  const facts = FACTS.get(name);
  const configurable = facts.role === 'configurable';
  return (point, jitter = facts.defaultJitter, options = {}) => {
    readArguments(facts, point, jitter);
    const configured = configurable ? readConfigurable(name, options, ['smoothness']) : (checkKeys(options, ['smoothness'], name), null);
    const { smoothness = defaults.smoothness } = options;
    const { min, max } = limits.smoothness;
    checkNumber(smoothness, `${name}: smoothness`, min, max);
    return smoothF1(point, jitter, smoothness, facts.block.to, configured);
  };
}

/** The functions whose result holds F1 and F2: all but the edge functions. */
export const WITH_DISTANCES = Object.freeze(Object.keys(catalogue).filter((name) => catalogue[name].returns !== 'float'));

/**
 * The true F1 and F2 of the feature points of `name` at P: the same search over the brute
 * force's block, under the function's options if it takes any.
 * @param {import('../catalogue.js').CellularFunction} name a catalogue function that returns F1 and F2 (any but the edge functions)
 * @param {number[] | { cell: number[], fraction: number[] }} point [x, y] or [x, y, z] as the function takes it
 * @param {number} [jitter] the function's default jitter if left out
 * @param {{ period?: number[], seed?: number, metric?: import('../catalogue.js').CellularMetric }} [options] a configurable function's options
 * @returns {[number, number]}
 */
export function bruteForce(name, point, jitter, options = NO_OPTIONS) {
  const facts = FACTS.get(name);
  if (facts === undefined || facts.returns === 'float') {
    throw new CellularError(`bruteForce: unknown function ${JSON.stringify(name)}; use one of ${WITH_DISTANCES.join(', ')}`);
  }
  jitter ??= facts.defaultJitter;
  readArguments(facts, point, jitter);
  if (facts.role === 'configurable') {
    const tiled = readConfigurable(name, options);
    return searchSplit(facts.dimension, tiled.family, tiled.metric, jitter, BRUTE_FORCE_BLOCK);
  }
  if (takesIntSeed(name)) return searchSplit(facts.dimension, readIntSeed(`bruteForce of ${name}`, facts.family, options), EUCLIDEAN, jitter, BRUTE_FORCE_BLOCK);
  if (options !== NO_OPTIONS) checkKeys(options, [], `bruteForce of ${name}`);
  return searchSplit(facts.dimension, facts.family, EUCLIDEAN, jitter, BRUTE_FORCE_BLOCK);
}
