// cellularFbm and cellularRidged on the CPU: the octave loop of glsl/cellular-fractal.glsl
// over any basis, rounding to float32 where the GLSL does.
import { f32 } from './float32.js';
import { limits, defaults } from '../limits.js';
import { CellularError, checkKeys, checkNumber, checkPoint } from '../checks.js';

// Kept for src/webgl, which reads them here until it reads limits.js itself.
export const FRACTAL_DEFAULTS = Object.freeze({ octaves: defaults.octaves, lacunarity: defaults.lacunarity, gain: defaults.gain });
export const MAX_OCTAVES = limits.octaves.max;

const OPTIONS = Object.keys(FRACTAL_DEFAULTS);

function octave(value, ridged) {
  const r = f32(1 - Math.min(Math.max(value, 0), 1));
  return ridged ? f32(r * r) : value;
}

/** The fractal sum of either kind, its arguments checked; `what` names it in messages. */
export function fractal(basis, point, options, ridged, what) {
  if (typeof basis !== 'function') throw new CellularError(`${what}: basis must be a function (point) => number, got ${typeof basis}`);
  checkPoint(point, Array.isArray(point) && point.length === 3 ? 3 : 2, `${what}: point`);
  checkKeys(options, OPTIONS, what);
  const { octaves = defaults.octaves, lacunarity = defaults.lacunarity, gain = defaults.gain } = options;
  if (!Number.isInteger(octaves) || octaves < limits.octaves.min || octaves > limits.octaves.max) {
    throw new CellularError(`octaves must be an integer in [${limits.octaves.min}, ${limits.octaves.max}], got ${octaves}`);
  }
  checkNumber(lacunarity, `${what}: lacunarity`);
  checkNumber(gain, `${what}: gain`);
  const L = f32(lacunarity);
  const G = f32(gain);
  let q = Array.from(point, f32);
  let sum = 0;
  let weight = 0;
  let amplitude = 1;
  for (let k = 0; ; k++) {
    sum = f32(sum + f32(amplitude * octave(basis(q), ridged)));
    weight = f32(weight + amplitude);
    if (k + 1 >= octaves) break;
    amplitude = f32(amplitude * G);
    q = q.map((c) => f32(c * L));
  }
  return f32(sum / weight);
}
