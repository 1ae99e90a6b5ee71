// The distance metrics of the configurable functions, as glsl/cellular-metric.glsl computes
// them: what the search compares per point, and how the two smallest become distances.
import { f32 } from './float32.js';

const abs = Math.abs;

/** Each metric: `compare2(dx, dy)`, `compare3(dx, dy, dz)`, `distance(compared)`. */
export const metrics = Object.freeze({
  euclidean: Object.freeze({
    compare2: (dx, dy) => f32(f32(dx * dx) + f32(dy * dy)),
    compare3: (dx, dy, dz) => f32(f32(f32(dx * dx) + f32(dy * dy)) + f32(dz * dz)),
    distance: (compared) => f32(Math.sqrt(compared)),
  }),
  manhattan: Object.freeze({
    compare2: (dx, dy) => f32(abs(dx) + abs(dy)),
    compare3: (dx, dy, dz) => f32(f32(abs(dx) + abs(dy)) + abs(dz)),
    distance: (compared) => compared,
  }),
  chebyshev: Object.freeze({
    compare2: (dx, dy) => Math.max(abs(dx), abs(dy)),
    compare3: (dx, dy, dz) => Math.max(abs(dx), abs(dy), abs(dz)),
    distance: (compared) => compared,
  }),
});

/** The metric named `name`, or an error that lists the names. */
export function metricNamed(name) {
  if (typeof name !== 'string' || !Object.hasOwn(metrics, name)) {
    throw new Error(`webgl-cellular: unknown metric ${JSON.stringify(name)}; use one of ${Object.keys(metrics).join(', ')}`);
  }
  return metrics[name];
}
