// The compile-time features (configurable counterpart, metric, fractal sum) and the
// per-draw parameters they bring (period, seed, octaves, lacunarity, gain): checked before
// any GL call, each refused where the program has no use for it.
import { CellularError, checkChoice, checkPositive } from '../checks.js';
import { variants, metrics, fractals } from '../variants.js';
import { FRACTAL_DEFAULTS, MAX_OCTAVES } from '../cpu/fractal.js';

const UNTILED = 289;
// The hash is linear modulo 17, so it holds 17 mutually uncorrelated seeds (cellularPeriodic2D.glsl).
const SEEDS = 17;

/** Checks the features of a program for `variant`; returns them with defaults filled in. */
export function checkFeatures(variant, { configurable = false, metric = 'euclidean', fractal = null }) {
  if (typeof configurable !== 'boolean') throw new CellularError(`configurable must be true or false, got ${configurable}`);
  if (configurable && !variants[variant].configurable) {
    const which = Object.keys(variants).filter((name) => variants[name].configurable);
    throw new CellularError(`${variant} has no configurable counterpart; ${which.join(' and ')} have`);
  }
  checkChoice(metric, metrics, 'metric');
  if (metric !== 'euclidean' && !configurable) throw new CellularError(`metric "${metric}" needs configurable: true`);
  if (fractal !== null) checkChoice(fractal, fractals, 'fractal');
  return { configurable, metric, fractal };
}

/** The parameter names a program with these features accepts per draw. */
export function parameterNames({ configurable, fractal }) {
  return [...(configurable ? ['period', 'seed'] : []), ...(fractal ? ['octaves', 'lacunarity', 'gain'] : [])];
}

function checkInteger(value, what, min, max) {
  if (!Number.isInteger(value) || value < min || value > max) {
    throw new CellularError(`${what} must be an integer in [${min}, ${max}], got ${JSON.stringify(value)}`);
  }
}

/** Checks the per-draw parameters; returns the uniform values, defaults filled in. */
export function checkParameters(params, is3D) {
  const axes = is3D ? 3 : 2;
  const { period = Array(axes).fill(UNTILED), seed = 0, ...fractal } = params;
  if (!Array.isArray(period) || period.length !== axes) {
    throw new CellularError(`period must be ${axes} integers in [1, ${UNTILED}], got ${JSON.stringify(period)}`);
  }
  period.forEach((p, axis) => checkInteger(p, `period[${axis}]`, 1, UNTILED));
  checkInteger(seed, 'seed', 0, SEEDS - 1);
  const { octaves, lacunarity, gain } = { ...FRACTAL_DEFAULTS, ...fractal };
  checkInteger(octaves, 'octaves', 1, MAX_OCTAVES);
  checkPositive(lacunarity, 'lacunarity');
  checkPositive(gain, 'gain');
  return { period: [...period, UNTILED].slice(0, 3), seed, octaves, lacunarity, gain };
}

/** The uniform locations of the parameters in `program`. */
export function parameterLocations(gl, program) {
  const at = (name) => gl.getUniformLocation(program, name);
  return { period: at('u_period'), seed: at('u_seed'), octaves: at('u_octaves'), lacunarity: at('u_lacunarity'), gain: at('u_gain') };
}

/** Sets the checked parameters on the program in use. */
export function setParameters(gl, locations, { period, seed, octaves, lacunarity, gain }) {
  gl.uniform3f(locations.period, period[0], period[1], period[2]);
  gl.uniform1f(locations.seed, seed);
  gl.uniform1i(locations.octaves, octaves);
  gl.uniform1f(locations.lacunarity, lacunarity);
  gl.uniform1f(locations.gain, gain);
}
