// The distance metrics of the configurable functions, as glsl/cellular-metric.glsl computes
// them: what a search compares per point, a lower bound on it along one axis, and how the
// two smallest compared values become distances. Metrics are small numbers so that one
// search loop serves them all without a call per cell: a code for each fixed metric, and
// minus the exponent for Minkowski (every exponent is at least 1, so no code is taken twice).
import { f32 } from './float32.js';
import { metrics } from '../catalogue.js';

export const EUCLIDEAN = 0;
export const MANHATTAN = 1;
export const CHEBYSHEV = 2;

/** Each fixed metric name of the catalogue as the code the searches take. */
export const metricCodes = Object.freeze({ euclidean: EUCLIDEAN, manhattan: MANHATTAN, chebyshev: CHEBYSHEV });

if (Object.keys(metricCodes).join() !== Object.keys(metrics).filter((name) => name !== 'minkowski').join()) throw new Error('metric.js lacks a metric of the catalogue');

/** The code of a metric of the catalogue; `exponent` is Minkowski's p, as float32 (the GLSL literal). */
export const metricCode = (name, exponent) => (name === 'minkowski' ? -f32(exponent) : metricCodes[name]);

/** Whether a code is a Minkowski metric's. */
export const isMinkowski = (metric) => metric < 0;

const abs = Math.abs;
const pow = (x, y) => f32(x ** y);
// The floor of cellularMinkowski, as float32.
const FLOOR = f32(1e-30);

/** Minkowski's (ax^p + ay^p + az^p + aw^p)^(1/p) of magnitudes (az, aw < 0: none), each relative to the largest, in the GLSL's order. */
function minkowski(ax, ay, az, p, aw = -1) {
  const m = Math.max(ax, ay, az, aw, FLOOR);
  let sum = f32(pow(f32(ax / m), p) + pow(f32(ay / m), p));
  if (az >= 0) sum = f32(sum + pow(f32(az / m), p));
  if (aw >= 0) sum = f32(sum + pow(f32(aw / m), p));
  return f32(m * pow(sum, f32(1 / p)));
}

/** What the search compares for the 2D vector (dx, dy). */
export function compare2(dx, dy, metric) {
  if (metric === EUCLIDEAN) return f32(f32(dx * dx) + f32(dy * dy));
  if (metric === MANHATTAN) return f32(abs(dx) + abs(dy));
  if (metric < 0) return minkowski(abs(dx), abs(dy), -1, -metric);
  return Math.max(abs(dx), abs(dy));
}

/** What the search compares for the 3D vector (dx, dy, dz). */
export function compare3(dx, dy, dz, metric) {
  if (metric === EUCLIDEAN) return f32(f32(f32(dx * dx) + f32(dy * dy)) + f32(dz * dz));
  if (metric === MANHATTAN) return f32(f32(abs(dx) + abs(dy)) + abs(dz));
  if (metric < 0) return minkowski(abs(dx), abs(dy), abs(dz), -metric);
  return Math.max(abs(dx), abs(dy), abs(dz));
}

/** What the search compares for the 4D vector (dx, dy, dz, dw). */
export function compare4(dx, dy, dz, dw, metric) {
  if (metric === EUCLIDEAN) return f32(f32(f32(f32(dx * dx) + f32(dy * dy)) + f32(dz * dz)) + f32(dw * dw));
  if (metric === MANHATTAN) return f32(f32(f32(abs(dx) + abs(dy)) + abs(dz)) + abs(dw));
  if (metric < 0) return minkowski(abs(dx), abs(dy), abs(dz), -metric, abs(dw));
  return Math.max(abs(dx), abs(dy), abs(dz), abs(dw));
}

/** The distance of a compared value: its square root for Euclidean, itself otherwise. */
export const distance = (compared, metric) => (metric === EUCLIDEAN ? f32(Math.sqrt(compared)) : compared);
