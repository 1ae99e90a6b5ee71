// The distance metrics of the configurable functions, as glsl/cellular-metric.glsl computes
// them: what a search compares per point, a lower bound on it along one axis, and how the
// two smallest compared values become distances. Metrics are small integers so that one
// search loop serves them all without a call per cell.
import { f32 } from './float32.js';
import { metrics } from '../catalogue.js';

export const EUCLIDEAN = 0;
export const MANHATTAN = 1;
export const CHEBYSHEV = 2;

/** Each metric name of the catalogue as the code the searches take. */
export const metricCodes = Object.freeze({ euclidean: EUCLIDEAN, manhattan: MANHATTAN, chebyshev: CHEBYSHEV });

if (Object.keys(metricCodes).join() !== Object.keys(metrics).join()) throw new Error('metric.js lacks a metric of the catalogue');

const abs = Math.abs;

/** What the search compares for the 2D vector (dx, dy). */
export function compare2(dx, dy, metric) {
  if (metric === EUCLIDEAN) return f32(f32(dx * dx) + f32(dy * dy));
  if (metric === MANHATTAN) return f32(abs(dx) + abs(dy));
  return Math.max(abs(dx), abs(dy));
}

/** What the search compares for the 3D vector (dx, dy, dz). */
export function compare3(dx, dy, dz, metric) {
  if (metric === EUCLIDEAN) return f32(f32(f32(dx * dx) + f32(dy * dy)) + f32(dz * dz));
  if (metric === MANHATTAN) return f32(f32(abs(dx) + abs(dy)) + abs(dz));
  return Math.max(abs(dx), abs(dy), abs(dz));
}

/** The distance of a compared value: its square root for Euclidean, itself otherwise. */
export const distance = (compared, metric) => (metric === EUCLIDEAN ? f32(Math.sqrt(compared)) : compared);
