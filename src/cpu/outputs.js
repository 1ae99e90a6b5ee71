// The output mappings of glsl/program/outputs.glsl on the CPU: [F1, F2] to the one value
// a view shows, rounded to float32 as the GPU rounds it.
import { f32 } from './float32.js';

/**
 * Each output mapping of the WebGL2 helpers, by the same name, as a function of [F1, F2].
 * @type {Readonly<Record<import('../variants.js').CellularOutput, (F: [number, number]) => number>>}
 */
export const outputs = Object.freeze({
  F1: ([f1]) => f1,
  F2: ([, f2]) => f2,
  'F2-F1': ([f1, f2]) => f32(f2 - f1),
  'F1*F2': ([f1, f2]) => f32(f1 * f2),
});
