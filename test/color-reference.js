// The colour stage on the CPU, for comparing pictures with the reference: the tone and the
// ramps of glsl/program/, in float32. The ramps' stops are read from their GLSL, so the
// colours have one source; the arithmetic mirrors tone.glsl and ramp-stops.glsl.
import { programTemplates } from '../src/generated/program.js';
import { ramps } from '../src/ramps.js';

const f32 = Math.fround;
const clamp01 = (x) => Math.min(Math.max(x, 0), 1);

/** The stops of a ramp, [[r, g, b], ...] as float32, or null for one with no table (grey). */
function stopsOf(ramp) {
  const rows = [...programTemplates[`ramp-${ramp}.glsl`].matchAll(/vec3\(([-\d.]+), ([-\d.]+), ([-\d.]+)\)/g)];
  return rows.length ? rows.map((row) => row.slice(1, 4).map((v) => f32(Number(v)))) : null;
}
const STOPS = Object.fromEntries(Object.keys(ramps).map((ramp) => [ramp, stopsOf(ramp)]));

/** cellularTone(value, contrast, invert) in float32. */
export function tone(value, contrast, invert) {
  const t = clamp01(f32(f32(f32(value - 0.5) * f32(contrast)) + 0.5));
  return invert ? f32(1 - t) : t;
}

/** The ramp's [r, g, b] in [0, 1] at t. */
export function rampColor(ramp, t) {
  const stops = STOPS[ramp];
  if (!stops) return [t, t, t].map(clamp01);
  const x = f32(clamp01(t) * (stops.length - 1));
  const i = Math.min(Math.floor(x), stops.length - 2);
  const u = f32(x - i);
  return [0, 1, 2].map((c) => f32(f32(stops[i][c] * f32(1 - u)) + f32(stops[i + 1][c] * u)));
}

/** The 8-bit [r, g, b] a canvas shows for `value` through tone and ramp. */
export function colorBytes(value, { ramp, contrast, invert }) {
  return rampColor(ramp, tone(value, contrast, invert)).map((c) => Math.round(c * 255));
}
