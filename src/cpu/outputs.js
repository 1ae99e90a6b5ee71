// The output mappings of glsl/program/outputs.glsl on the CPU: a function's CPU result
// (the [F1, F2] pair, a number, or a richer function's object) to the one value a view
// shows. The distance mappings round as the GPU does; shading agrees to float32 rounding.
import { f32 } from './float32.js';

const distances = (result) => (Array.isArray(result) ? result : result.F);

const LIGHT = [-1, 1, 1.5].map((c) => c / Math.hypot(-1, 1, 1.5));

/** Lambert shading of the height field F1, lit from the upper left, as cellularShade. */
function shade([gx, gy]) {
  const normal = [-0.5 * gx, -0.5 * gy, 1];
  const length = Math.hypot(...normal);
  return f32(Math.max((normal[0] * LIGHT[0] + normal[1] * LIGHT[1] + normal[2] * LIGHT[2]) / length, 0));
}

/**
 * What a CPU function returns: [F1, F2], a number (the edge functions), or an object.
 * @typedef {[number, number] | number | import('./index.js').CellularCellResult | import('./index.js').CellularGradResult} CellularResult
 */

/**
 * Each output mapping of the WebGL2 helpers, by the same name, as a function of what the
 * CPU reference returns; `results` in the root module says which mapping reads which function.
 * @type {Readonly<Record<import('../results.js').CellularOutput, (result: CellularResult) => number>>}
 */
export const outputs = Object.freeze({
  F1: (result) => distances(result)[0],
  F2: (result) => distances(result)[1],
  'F2-F1': (result) => f32(distances(result)[1] - distances(result)[0]),
  'F1*F2': (result) => f32(distances(result)[0] * distances(result)[1]),
  value: (result) => result,
  'cell value': (result) => result.value[0],
  shaded: (result) => shade(result.gradF1),
});
