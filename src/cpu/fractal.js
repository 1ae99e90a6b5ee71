// cellularFbm and cellularRidged on the CPU: the octave loop of glsl/cellular-fractal.glsl
// over any basis, rounding to float32 where the GLSL does.
import { f32 } from './float32.js';

/** The renderer's defaults for the fractal parameters. */
export const FRACTAL_DEFAULTS = Object.freeze({ octaves: 4, lacunarity: 2, gain: 0.5 });
/** CELLULAR_FRACTAL_MAX_OCTAVES in the GLSL. */
export const MAX_OCTAVES = 12;

function octave(value, ridged) {
  const r = f32(1 - Math.min(Math.max(value, 0), 1));
  return ridged ? f32(r * r) : value;
}

export function fractal(basis, point, options, ridged) {
  const { octaves = FRACTAL_DEFAULTS.octaves, lacunarity = FRACTAL_DEFAULTS.lacunarity, gain = FRACTAL_DEFAULTS.gain } = options;
  if (!Number.isInteger(octaves) || octaves < 1 || octaves > MAX_OCTAVES) {
    throw new Error(`webgl-cellular: octaves must be an integer in [1, ${MAX_OCTAVES}], got ${octaves}`);
  }
  const L = f32(lacunarity);
  const G = f32(gain);
  let q = point.map(f32);
  let sum = 0;
  let weight = 0;
  let amplitude = 1;
  for (let k = 0; ; k++) {
    sum = f32(sum + f32(amplitude * octave(basis(...q), ridged)));
    weight = f32(weight + amplitude);
    if (k + 1 >= octaves) break;
    amplitude = f32(amplitude * G);
    q = q.map((c) => f32(c * L));
  }
  return f32(sum / weight);
}
