// The compile-time features (configurable counterpart, metric, fractal sum) and the
// per-draw parameters they bring (period, seed, smoothness, octaves, lacunarity, gain): checked before
// any GL call, each refused where the program has no use for it.
import { CellularError, checkChoice, checkInteger, checkMinkowski, checkNumber, checkPeriod, checkPositive } from '../checks.js';
import { catalogue, metrics, fractals, drawnFunction, euclideanOnlyReason, takesIntSeed } from '../catalogue.js';
import { defaults, limits } from '../limits.js';

/**
 * Checks the features of a program for `variant`; returns them with defaults filled in.
 * @param {import('../catalogue.js').CellularFunction} variant
 * @param {import('./sources.js').ProgramFeatures} features
 */
export function checkFeatures(variant, { configurable = false, metric = defaults.metric, minkowski, fractal = null }) {
  if (typeof configurable !== 'boolean') throw new CellularError(`configurable must be true or false, got ${configurable}`);
  if (configurable && !catalogue[variant].configurable) {
    const which = Object.keys(catalogue).filter((name) => catalogue[name].configurable);
    throw new CellularError(`${variant} has no configurable counterpart; ${which.slice(0, -1).join(', ')} and ${which.at(-1)} have`);
  }
  checkChoice(metric, metrics, 'metric');
  const takesMetric = catalogue[drawnFunction(variant, configurable)].role === 'configurable';
  if (metric !== defaults.metric && !takesMetric) throw new CellularError(`metric "${metric}" needs configurable: true`);
  if (metric !== 'euclidean' && euclideanOnlyReason(drawnFunction(variant, configurable))) throw new CellularError(euclideanOnlyReason(drawnFunction(variant, configurable)));
  const exponent = checkMinkowski(metric, minkowski, 'program');
  if (fractal !== null) checkChoice(fractal, fractals, 'fractal');
  // The exponent only beside its metric, so that the checked features pass this check again.
  return { configurable, metric, ...(metric === 'minkowski' ? { minkowski: exponent } : {}), fractal };
}

/**
 * The parameter names a program with these features accepts per draw.
 * @param {import('../catalogue.js').CellularFunction} variant
 * @param {{ configurable: boolean, fractal: string | null }} features
 */
export function parameterNames(variant, { configurable, fractal }) {
  const drawn = drawnFunction(variant, configurable);
  const { role, parameter } = catalogue[drawn];
  const seeds = role === 'configurable' ? ['period', 'seed'] : takesIntSeed(drawn) ? ['seed'] : [];
  return [...seeds, ...(parameter ? [parameter] : []), ...(fractal ? ['octaves', 'lacunarity', 'gain'] : [])];
}

/**
 * Checks the per-draw parameters; returns the uniform values, defaults filled in.
 * @param {Record<string, unknown>} params
 * @param {2 | 3 | 4} dimension
 * @param {{ min: number, max: number }} [seedRange] limits.intSeed for the integer-hash functions
 */
export function checkParameters(params, dimension, seedRange = limits.seed) {
  const untiled = limits.period.max;
  const { period = Array(dimension).fill(untiled), seed = defaults.seed, smoothness = defaults.smoothness, ...fractal } = params;
  checkPeriod(period, dimension, limits.period, 'period');
  checkInteger(seed, 'seed', seedRange);
  checkNumber(smoothness, 'smoothness', limits.smoothness.min, limits.smoothness.max);
  const { octaves, lacunarity, gain } = { octaves: defaults.octaves, lacunarity: defaults.lacunarity, gain: defaults.gain, ...fractal };
  checkInteger(octaves, 'octaves', limits.octaves);
  checkPositive(lacunarity, 'lacunarity');
  checkPositive(gain, 'gain');
  // period holds x, y and z; a 4D function's w period is periodW.
  return { period: [...period, untiled].slice(0, 3), periodW: dimension === 4 ? period[3] : untiled, seed, smoothness, octaves, lacunarity, gain };
}

/** The seed range of the program that draws `variant` with these features. */
export const seedRangeOf = (variant, configurable) => (takesIntSeed(drawnFunction(variant, configurable)) ? limits.intSeed : limits.seed);

/** The uniform locations of the parameters in `program`. */
export function parameterLocations(gl, program) {
  const at = (name) => gl.getUniformLocation(program, name);
  return { period: at('u_period'), periodW: at('u_periodW'), seed: at('u_seed'), intSeed: at('u_intSeed'), smoothness: at('u_smoothness'), octaves: at('u_octaves'), lacunarity: at('u_lacunarity'), gain: at('u_gain') };
}

/** Sets the checked parameters on the program in use. */
export function setParameters(gl, locations, { period, periodW, seed, smoothness, octaves, lacunarity, gain }) {
  gl.uniform3f(locations.period, period[0], period[1], period[2]);
  gl.uniform1f(locations.periodW, periodW);
  gl.uniform1f(locations.seed, seed);
  gl.uniform1i(locations.intSeed, seed);
  gl.uniform1f(locations.smoothness, smoothness);
  gl.uniform1i(locations.octaves, octaves);
  gl.uniform1f(locations.lacunarity, lacunarity);
  gl.uniform1f(locations.gain, gain);
}
