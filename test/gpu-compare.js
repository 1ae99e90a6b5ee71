// The suite's one GPU-vs-CPU comparison: a catalogue function sampled on the GPU (through
// createCellularSampler) and on the CPU reference at the same float32 inputs, plain points,
// integer cells with fractions, or a configurable function's period, seed and metric; and
// the assertion that every float of the result agrees, whose message carries the label, the
// point count and each float's max |GPU - CPU|.
import { expect } from 'vitest';
import { createCellularSampler, catalogue, results, takesIntSeed } from '../src/index.js';
import * as cpu from '../src/cpu/index.js';
import { random, randomPoints } from './random.js';

/**
 * The points a comparison draws unless its test says why it draws another number:
 * 256 × 256 = 65,536, in a window HALF_WIDTH cells to each side of a centre. That is 256
 * points a cell in 2D and 16 a cell in 3D, dense enough that every cell border and every
 * near tie between two feature points of the window gets points close to it (where a
 * rounding difference between GPU and CPU would first show); and a case of a 3×3 search
 * costs 0.1 to 0.5 s on a two-core machine, most of it the CPU reference, not llvmpipe.
 */
export const POINTS = 256 * 256;
/** Cells on each side of the centre that the points of a comparison fill. */
export const HALF_WIDTH = 8;

/** `count` float32 points of `components` coordinates, uniform within `halfWidth` cells of `centre`. */
export const pointsAround = (seed, components, centre, count = POINTS, halfWidth = HALF_WIDTH) =>
  randomPoints(seed, count, components, centre, halfWidth);

/**
 * `count` inputs P = cell + fraction of an integer-hash function: int32 cells within
 * `halfWidth` of `centre` on every axis (centre may be near ±2^31), and fractions in [0, 1).
 * @returns {{ cells: Int32Array, fractions: Float32Array }}
 */
export function cellsAround(seed, components, centre, count = POINTS, halfWidth = HALF_WIDTH) {
  const next = random(seed);
  const cells = new Int32Array(count * components);
  const fractions = new Float32Array(count * components);
  for (let n = 0; n < cells.length; n++) {
    cells[n] = centre + Math.floor((next() * 2 - 1) * halfWidth);
    fractions[n] = Math.min(next(), 1 - 2 ** -24);
  }
  return { cells, fractions };
}

const samplers = new Map();

/**
 * The GPU sampler of `variant` with these sampler options, made once per file (each test
 * file has its own module instance and its own shared context, see gl.js).
 * @param {WebGL2RenderingContext} gl
 * @param {string} variant
 * @param {{ cells?: boolean, configurable?: boolean, metric?: string, minkowski?: number }} [options]
 */
export function sampler(gl, variant, { cells = false, configurable = false, metric, minkowski } = {}) {
  const key = `${variant} ${cells} ${configurable} ${metric} ${minkowski}`;
  if (!samplers.has(key)) samplers.set(key, createCellularSampler(gl, { variant, cells, configurable, ...(metric ? { metric } : {}), ...(minkowski === undefined ? {} : { minkowski }) }));
  return samplers.get(key);
}

/** Disposes every sampler made by this file: call it in afterAll. */
export function disposeSamplers() {
  for (const s of samplers.values()) s.dispose();
  samplers.clear();
}

const AXES = 'xyz';

/** A reader of the float `name` of a CPU result, made once per float rather than once per point. */
function floatReader(type, name) {
  if (type === 'float') return (result) => result;
  const distance = ['F1', 'F2', 'F3'].indexOf(name);
  if (type === 'vec2' || type === 'vec3') return (result) => result[distance];
  if (distance >= 0) return (result) => result.F[distance];
  const [field, axis] = name.split('.');
  const index = AXES.indexOf(axis);
  return (result) => result[field][index];
}

/**
 * @typedef {object} Comparison
 * @property {number} count the number of points compared
 * @property {readonly string[]} floats the names of the floats of each result, in order
 * @property {Float32Array} gpu the sampler's output: `floats.length` floats a point
 * @property {Record<string, number>} maxDelta each float's max |GPU - CPU| (NaN if either side gave NaN)
 */

/**
 * Samples `variant` on the GPU and on the CPU at the same inputs and measures how far apart
 * each float of the result is.
 * @param {WebGL2RenderingContext} gl
 * @param {string} variant a catalogue function; with `configurable`, the noise function
 *   whose configurable counterpart is drawn (as createCellularRenderer does)
 * @param {Float32Array | { cells: Int32Array, fractions: Float32Array }} input points as
 *   x, y(, z) runs, or an integer-hash function's cells and fractions
 * @param {{ jitter: number, configurable?: boolean, metric?: string, minkowski?: number, period?: number[], seed?: number, smoothness?: number }} options
 *   period, seed, metric and the Minkowski exponent go to a configurable function on both
 *   sides (seed also to a function that takes an int32 seed); so does smooth F1's
 *   smoothness; left out, each side uses its default
 * @returns {Comparison}
 */
export function compare(gl, variant, input, { jitter, configurable = false, metric, minkowski, period, seed, smoothness }) {
  const drawn = configurable ? catalogue[variant].configurable : variant;
  const withCells = !(input instanceof Float32Array);
  const points = withCells ? input.fractions : input;
  const parameters = { ...(period ? { period } : {}), ...(seed === undefined ? {} : { seed }) };
  const smooth = smoothness === undefined ? {} : { smoothness };

  const gpu = sampler(gl, variant, { cells: withCells, configurable, metric, minkowski }).sample(points, {
    jitter,
    ...(withCells ? { cells: input.cells } : {}),
    ...parameters,
    ...smooth,
  });
  expect(gl.getError(), `${drawn}: GL error after sampling`).toBe(gl.NO_ERROR);
  return measure(gpu, variant, input, { jitter, configurable, metric, minkowski, period, seed, smoothness });
}

/**
 * Measures a GPU sampler's output `gpu` (WebGL2's or WebGPU's) against the CPU reference
 * at the same inputs and options as `compare`.
 * @param {Float32Array} gpu
 * @param {string} variant
 * @param {Float32Array | { cells: Int32Array, fractions: Float32Array }} input
 * @param {{ jitter: number, configurable?: boolean, metric?: string, minkowski?: number, period?: number[], seed?: number, smoothness?: number }} options
 * @param {(point: any, jitter: number, options?: any) => any} [reference] the CPU function to
 *   measure against, called as the catalogue's is; the drawn function's by default
 * @returns {Comparison}
 */
export function measure(gpu, variant, input, { jitter, configurable = false, metric, minkowski, period, seed, smoothness }, reference = undefined) {
  const drawn = configurable ? catalogue[variant].configurable : variant;
  const { dimension: components, returns, role } = catalogue[drawn];
  const withCells = !(input instanceof Float32Array);
  const points = withCells ? input.fractions : input;
  const parameters = { ...(period ? { period } : {}), ...(seed === undefined ? {} : { seed }) };
  const smooth = smoothness === undefined ? {} : { smoothness };
  const { floats } = results[returns];
  const readers = floats.map((name) => floatReader(returns, name));
  const stride = floats.length;
  const deltas = new Float64Array(stride);
  const cpuOptions =
    role === 'configurable'
      ? { ...parameters, ...(metric ? { metric } : {}), ...(minkowski === undefined ? {} : { minkowski }), ...(catalogue[drawn].parameter ? smooth : {}) }
      : takesIntSeed(drawn) && seed !== undefined
        ? { seed }
        : catalogue[drawn].parameter
          ? smooth
          : undefined;
  const evaluate = reference ?? cpu[drawn];
  const count = points.length / components;
  for (let n = 0; n < count; n++) {
    const at = n * components;
    const p = withCells
      ? { cell: Array.from(input.cells.subarray(at, at + components)), fraction: Array.from(points.subarray(at, at + components)) }
      : points.subarray(at, at + components);
    const result = cpuOptions ? evaluate(p, jitter, cpuOptions) : evaluate(p, jitter);
    for (let f = 0; f < stride; f++) {
      const delta = Math.abs(gpu[n * stride + f] - readers[f](result));
      // Math.max keeps a NaN, so a NaN on either side fails every bound.
      deltas[f] = Math.max(deltas[f], delta);
    }
  }
  const maxDelta = Object.fromEntries(floats.map((name, f) => [name, deltas[f]]));
  return { count, floats, gpu, maxDelta };
}

/** `label: N points, max |Δ| F1 1.19e-7, F2 0.00e+0, ...`: what an assertion message says. */
export function describeDeltas(label, { count, maxDelta }) {
  const parts = Object.entries(maxDelta).map(([name, delta]) => `${name} ${delta.toExponential(2)}`);
  return `${label}: ${count} points, max |Δ| ${parts.join(', ')}`;
}

/**
 * Asserts that every float of a comparison is within `tolerance` (0: bit for bit), or only
 * the floats named in `only`; the message carries the label, the point count and every
 * float's max |Δ|.
 * @param {Comparison} comparison
 * @param {string} label
 * @param {number} tolerance
 * @param {readonly string[]} [only]
 */
export function expectAgreement(comparison, label, tolerance, only = comparison.floats) {
  const message = describeDeltas(label, comparison);
  for (const name of only) expect(comparison.maxDelta[name], message).toBeLessThanOrEqual(tolerance);
}

