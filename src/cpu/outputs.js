// The output mappings on the CPU: a CPU function's result (the [F1, F2] pair, a number, or a
// richer function's object) to the one value a view shows, as the GPU's mapping draws it.
// The formulas live in the root module's `outputs` table (src/results.js); this checks the name.
import { outputs, outputValue as mappedValue } from '../results.js';
import { checkChoice } from '../checks.js';

/**
 * What a CPU function returns: [F1, F2], a number (the edge functions), or an object.
 * @typedef {[number, number] | number | import('./index.js').CellularCellResult | import('./index.js').CellularGradResult} CellularResult
 */

/**
 * The value the output mapping `output` of the WebGL2 helpers shows for a CPU result.
 * @param {import('../results.js').CellularOutput} output
 * @param {CellularResult} result what a CPU function returned
 * @returns {number}
 */
export function outputValue(output, result) {
  checkChoice(output, outputs, 'output');
  return mappedValue(output, /** @type {any} */ (result));
}
