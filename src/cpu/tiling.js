// The hash steps of cellularPeriodic2D and cellularPeriodic3D: each cell index wrapped by
// the period before hashing, and a seed hashed in after x.
import { f32, permute } from './float32.js';

/** glsl/cellular-wrap.glsl: the integer x wrapped into [0, period). */
export function wrap(x, period) {
  return f32(x - f32(Math.floor(f32(f32(x + 0.5) * f32(1 / period))) * period));
}

/** The seed as the hash adds it: wrapped to the 17 seeds the hash holds. */
export const seedTerm = (seed) => wrap(seed, 17);

/** The seeded hash of the wrapped x index: the plain x hash permuted once more. */
export const seededHashX = (ix, seed) => permute(f32(permute(ix) + seedTerm(seed)));
