// Float32 arithmetic in the order the GLSL performs it: every operation rounds to float32.
// The hash values are integers below 2^24, so they are exact here as on any GPU.

export const f32 = Math.fround;

/** The float32 constants the GLSL writes as divisions, folded the same way. */
export const K = f32(1 / 7);
export const K_289 = f32(1 / 289);
export const K_49 = f32(1 / 49);
export const K_6 = f32(1 / 6);
export const THREE_SEVENTHS = f32(3 / 7);
export const HALF_SEVENTH = f32(0.5 / 7);
export const FIVE_TWELFTHS = f32(5 / 12);

export const fract = (x) => f32(x - Math.floor(x));
export const mod289 = (x) => f32(x - f32(Math.floor(f32(x * K_289)) * 289));
export const mod7 = (x) => f32(x - f32(Math.floor(f32(x * K)) * 7));
export const permute = (x) => mod289(f32(f32(f32(34 * x) + 10) * x));
export const SIX_SEVENTHS = f32(6 / 7);
export const FIVE_SIXTHS = f32(5 / 6);
