// cellular2DSmooth and cellular3DSmooth on the CPU: the smooth minimum -t ln(sum exp(-d / t))
// over the feature points of the cells within `radius` of P's cell, folded in the GLSL's
// loop order with its float32 rounding (glsl/cellular-smooth.glsl); and, for measuring,
// the same sum in float64 over any radius and the bound on what the cells beyond leave out.
// The configurable forms (cellularPeriodic2DSmooth/3DSmooth) fold the same way over their
// tiled, seeded points under their metric, and in 3D the shell three away where F1 may lie.
import { f32, fract, THREE_SEVENTHS } from './float32.js';
import { cellOf, cellDelta } from './nearest-cells.js';
import { compare2, compare3, distance, isMinkowski, EUCLIDEAN, MANHATTAN } from './metric.js';
import { outsideBound } from './exact-search.js';
import { catalogue } from '../catalogue.js';

/** The temperature of a smoothness, as cellularSmoothTemperature. */
const temperature = (smoothness) => Math.max(f32(smoothness * 0.125), f32(1e-30));

/** The offsets within `radius` of 0 on every axis, in the GLSL's loop order (2D: x outer; 3D: z, y, x). */
export function offsetsWithin(dimensions, radius) {
  const side = 2 * radius + 1;
  const offsets = [];
  for (let n = 0; n < side ** dimensions; n++) {
    const c = [];
    for (let axis = 0, rest = n; axis < dimensions; axis++, rest = Math.floor(rest / side)) c.push((rest % side) - radius);
    offsets.push(dimensions === 2 ? [c[1], c[0]] : c);
  }
  return offsets;
}

const BLOCKS = new Map();
const block = (dimensions, radius) => {
  const key = `${dimensions} ${radius}`;
  if (!BLOCKS.has(key)) BLOCKS.set(key, offsetsWithin(dimensions, radius));
  return BLOCKS.get(key);
};

/** The cells exactly `radius` away from 0 along some axis, in the GLSL's loop order. */
export const shellAt = (dimensions, radius) => block(dimensions, radius).filter((c) => Math.max(...c.map(Math.abs)) === radius);

/** The distance under `metric` of a delta, as the configurable functions' cellularMetric and cellularMetricDistance. */
export const metricLength = (v, metric) => distance(v.length === 2 ? compare2(v[0], v[1], metric) : compare3(v[0], v[1], v[2], metric), metric);

/** The distance under `metric` of a delta in float64, for measuring. */
function metricLength64(v, metric) {
  const a = Array.from(v, Math.abs);
  if (metric === MANHATTAN) return a.reduce((x, y) => x + y);
  if (isMinkowski(metric)) return a.reduce((x, y) => x + y ** -metric, 0) ** (1 / -metric);
  return metric === EUCLIDEAN ? Math.hypot(...a) : Math.max(...a);
}

/** Whether a configurable 3D search also takes the shell three cubes away (cellularPeriodic3D's: Manhattan and Minkowski). */
export const reachesShellThree = (dimensions, metric) => dimensions === 3 && (metric === MANHATTAN || isMinkowski(metric));

// The bound of cellular-outside.glsl is stated for the 3x3 (3x3x3) block grown by rings.
const BLOCK_3 = catalogue.cellularPeriodic2D.block;

/** The Euclidean distance of a delta, as the GLSL's sqrt(v.x * v.x + v.y * v.y (+ v.z * v.z)). */
function length32(v) {
  let squared = f32(v[0] * v[0]);
  for (let axis = 1; axis < v.length; axis++) squared = f32(squared + f32(v[axis] * v[axis]));
  return f32(Math.sqrt(squared));
}

/**
 * Smooth F1 at P in float32, as the GLSL computes it over the cells within `radius` (2: the
 * functions' 5x5 and 5x5x5 blocks); with `configured`, over a tiled family's points under
 * its metric, as cellularPeriodic2DSmooth/3DSmooth (3D Manhattan and Minkowski: the shell
 * three away too where the block's nearest exceeds the bound for it).
 * @param {ArrayLike<number>} p [x, y] or [x, y, z]
 * @param {number} jitter
 * @param {number} smoothness in [0, 1]
 * @param {number} [radius]
 * @param {{ family: Readonly<import('./families.js').CellFamily>, metric: number } | null} [configured]
 * @returns {number}
 */
export function smoothF1(p, jitter, smoothness, radius = 2, configured = null) {
  jitter = f32(jitter);
  smoothness = f32(smoothness);
  const { pi, pf } = cellOf(p, configured?.family);
  const t = temperature(smoothness);
  const distanceOf = configured ? (c) => metricLength(cellDelta(pi, pf, c, jitter, configured.family), configured.metric) : (c) => length32(cellDelta(pi, pf, c, jitter));
  let nearest = 100;
  let sum = 0;
  const fold = (c) => {
    const d = distanceOf(c);
    if (d < nearest) {
      sum = f32(f32(sum * f32(Math.exp(f32(f32(d - nearest) / t)))) + 1);
      nearest = d;
    } else {
      sum = f32(sum + f32(Math.exp(f32(f32(nearest - d) / t))));
    }
  };
  block(p.length, radius).forEach(fold);
  if (configured && reachesShellThree(p.length, configured.metric) && nearest > outsideBound(BLOCK_3, radius - 1, Array.from(p, (v) => fract(f32(v))), jitter)) {
    shellAt(p.length, radius + 1).forEach(fold);
  }
  return smoothness > 0 ? f32(nearest - f32(t * f32(Math.log(sum)))) : nearest;
}

/**
 * What a wide search measures against: smooth F1 over the cells within `radius`, with the
 * same float32 feature points, summed in float64; and F1 over them.
 * @param {ArrayLike<number>} p
 * @param {number} jitter
 * @param {number} smoothness in (0, 1]
 * @param {number} radius
 * @param {{ family: Readonly<import('./families.js').CellFamily>, metric: number } | null} [configured] a configurable function's points and metric
 * @returns {{ value: number, F1: number }}
 */
export function smoothF1Wide(p, jitter, smoothness, radius, configured = null) {
  const { pi, pf } = cellOf(p, configured?.family);
  const t = f32(smoothness * 0.125);
  const length = configured ? (v) => metricLength64(v, configured.metric) : (v) => Math.hypot(...v);
  const distances = block(p.length, radius).map((c) => length(cellDelta(pi, pf, c, f32(jitter), configured?.family)));
  const F1 = Math.min(...distances);
  let sum = 0;
  for (const d of distances) sum += Math.exp((F1 - d) / t);
  return { value: F1 - t * Math.log(sum), F1 };
}

/**
 * The proven bound on how much the cells beyond `radius` would lower smooth F1 at P (README,
 * Accuracy): t × the sum over the shells m > radius of (cells in the shell) ×
 * exp(-(m - max|fract(P) - 1/2| - jitter·3/7 - F1) / t), summed until the terms vanish.
 * `F1` is P's nearest distance, which the block holds.
 * @param {ArrayLike<number>} p
 * @param {number} jitter
 * @param {number} smoothness in (0, 1]
 * @param {number} radius
 * @param {number} F1
 * @returns {number}
 */
export function smoothErrorBound(p, jitter, smoothness, radius, F1) {
  const t = f32(smoothness * 0.125);
  const lean = Math.max(...Array.from(p, (v) => Math.abs(v - Math.floor(v) - 0.5)));
  const n = p.length;
  let bound = 0;
  for (let m = radius + 1; m < radius + 64; m++) {
    const gap = m - lean - jitter * THREE_SEVENTHS - F1;
    bound += ((2 * m + 1) ** n - (2 * m - 1) ** n) * Math.exp(-gap / t);
  }
  return t * bound;
}
