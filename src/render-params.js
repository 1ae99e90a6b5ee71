// The per-draw parameters of a renderer (WebGL2 and WebGPU alike): checked, with defaults
// filled in, before any GL or GPU call. The target is the caller's to check: each API has
// its own kind.
import { CellularError, checkChoice, checkKeys, checkNumber, checkPositive } from './checks.js';
import { catalogue } from './catalogue.js';
import { outputs, results } from './results.js';
import { limits } from './limits.js';
import { ramps } from './ramps.js';
import { checkFeatures, checkParameters, parameterNames, seedRangeOf } from './webgl/parameters.js';

/** The options every renderer takes: what it draws, the colour stage and the compile-time features. */
const RENDERER_KEYS = ['variant', 'output', 'ramp', 'configurable', 'metric', 'minkowski', 'fractal'];

/**
 * Checks a renderer's options (`extra`: the keys of this API's own options, passed through).
 * @param {unknown} options
 * @param {readonly string[]} extra
 * @param {string} what the function the options are for
 * @returns {{ variant: import('./catalogue.js').CellularFunction, output: import('./results.js').CellularOutput,
 *   ramp: import('./ramps.js').CellularRamp | null, features: { configurable: boolean, metric: import('./catalogue.js').CellularMetric,
 *   fractal: import('./catalogue.js').CellularFractal | null }, rest: Record<string, any> }}
 */
export function checkRendererOptions(options, extra, what) {
  checkKeys(options, [...RENDERER_KEYS, ...extra], what);
  const { variant = 'cellular2D', output = 'F1', ramp = null, configurable, metric, minkowski, fractal, ...rest } = /** @type {Record<string, any>} */ (options);
  checkChoice(variant, catalogue, 'variant');
  checkChoice(output, outputs, 'output');
  const { returns } = catalogue[variant];
  if (!results[returns].outputs.includes(output)) {
    throw new CellularError(`output "${output}" cannot show ${variant} (it returns ${returns}); use one of ${results[returns].outputs.join(', ')}`);
  }
  if (ramp !== null) checkChoice(ramp, ramps, 'ramp');
  const features = /** @type {any} */ (checkFeatures(variant, { configurable, metric, minkowski, fractal }));
  return { variant, output, ramp, features, rest };
}

/** The keys every render() takes; the features add their own (period, seed, octaves, ...). */
const RENDER_KEYS = ['scale', 'offset', 'jitter', 'z', 'w', 'contrast', 'invert', 'target'];

/**
 * @typedef {object} CheckedRenderParams
 * @property {number} scale
 * @property {[number, number]} offset
 * @property {number} jitter
 * @property {number} z
 * @property {number} w
 * @property {number} contrast
 * @property {boolean} invert
 * @property {unknown} target null where left out
 * @property {{ period: number[], periodW: number, seed: number, smoothness: number, octaves: number, lacunarity: number, gain: number }} values
 *   the features' parameters, defaults filled in
 */

/**
 * Checks the parameters of one render() of a program for `variant` with `features`.
 * @param {unknown} params
 * @param {import('./catalogue.js').CellularFunction} variant
 * @param {{ configurable: boolean, fractal: string | null }} features
 * @returns {CheckedRenderParams}
 */
export function checkRenderParams(params, variant, features) {
  const { dimension, defaultJitter } = catalogue[variant];
  checkKeys(params, [...RENDER_KEYS, ...parameterNames(variant, features)], 'render');
  const { scale = 1 / 64, offset = [0, 0], jitter = defaultJitter, z = 0, w = 0, contrast = 1, invert = false, target = null, ...rest } = /** @type {Record<string, any>} */ (params);
  const values = checkParameters(rest, dimension, seedRangeOf(variant, features.configurable));
  checkPositive(scale, 'scale');
  if (!Array.isArray(offset) || offset.length !== 2) throw new CellularError(`offset must be [x, y], got ${JSON.stringify(offset)}`);
  checkNumber(offset[0], 'offset[0]');
  checkNumber(offset[1], 'offset[1]');
  checkNumber(jitter, 'jitter', limits.jitter.min, limits.jitter.max);
  checkNumber(z, 'z');
  checkNumber(w, 'w');
  checkNumber(contrast, 'contrast', 0);
  if (typeof invert !== 'boolean') throw new CellularError(`invert must be true or false, got ${JSON.stringify(invert)}`);
  return { scale, offset: [offset[0], offset[1]], jitter, z, w, contrast, invert, target, values };
}
