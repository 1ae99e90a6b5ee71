// The colour stage on the CPU for comparing pictures: the library's own mirror of tone.glsl
// and the ramps (src/color.js), and the 8-bit colour a canvas shows.
import { rampColor, tone } from '../src/color.js';

export { rampColor, tone };

/** The 8-bit [r, g, b] a canvas shows for `value` through tone and ramp. */
export function colorBytes(value, { ramp, contrast, invert }) {
  return rampColor(ramp, tone(value, contrast, invert)).map((c) => Math.round(c * 255));
}
