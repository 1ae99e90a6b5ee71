// The playground's settings: one plain object that the controls edit, the view draws and
// the URL hash stores. Two noises are in it: A at the top level, and B (settings.b), which
// the split and difference views draw beside or against A. Choices come from the
// library's tables, so new functions, outputs and ramps appear here by themselves.
import { fractals, metrics, outputs, outputsOf, ramps, catalogue, limits as libraryLimits, defaults as libraryDefaults } from '../src/index.js';

/** The functions the panel offers: every catalogue function but the configurable counterparts, which the tiling folder reaches. */
export const drawable = Object.keys(catalogue).filter((name) => catalogue[name].role !== 'configurable');

/** The views: the noise A alone, A beside B, A minus B, and A as a lit height map. */
export const modes = Object.freeze({ single: 'A', split: 'A | B', difference: 'A − B', height: 'height map of A' });

/** The settings that make one noise: A's at the top level, B's in settings.b. */
export const NOISE_KEYS = Object.freeze(['variant', 'output', 'jitter', 'smoothness', 'configurable', 'metric', 'minkowski', 'periodX', 'periodY', 'periodZ', 'periodW', 'seed', 'intSeed', 'fractal', 'octaves', 'lacunarity', 'gain', 'warp']);

/** The ramp an output starts with: a shaded output is lighting, and a colour ramp would make it false colour. */
export const defaultRamp = (output) => (output === 'shaded' ? 'grey' : 'viridis');

/** A noise of `variant` with every other noise setting at its default. */
export const noiseDefaults = (variant) => ({
  variant,
  output: outputsOf(variant)[0],
  jitter: catalogue[variant].defaultJitter,
  configurable: false, // functions with a configurable form: their tiling, seeded (and metric) form
  smoothness: libraryDefaults.smoothness, // the smooth F1 functions only
  metric: 'euclidean',
  minkowski: libraryDefaults.minkowski, // with the Minkowski metric only
  periodX: libraryDefaults.period, // the hash's own period: untiled
  periodY: libraryDefaults.period,
  periodZ: libraryDefaults.period,
  periodW: libraryDefaults.period,
  seed: libraryDefaults.seed,
  intSeed: 0, // the integer-hash functions' seed: any int32
  fractal: 'none',
  octaves: libraryDefaults.octaves,
  lacunarity: libraryDefaults.lacunarity,
  gain: libraryDefaults.gain,
  warp: 0, // domain warp, in noise units; 0: none
});

/** The view a fresh page shows. */
export const defaults = Object.freeze({
  ...noiseDefaults('cellular2D'),
  cell: 48, // CSS pixels per noise unit (one cell)
  x: 0, // noise coordinates of the canvas centre
  y: 0,
  z: 0,
  w: 0, // the 4D functions' w (time, while playing)
  play: false,
  speed: 0.25, // z (4D: w) units per second while playing
  ramp: defaultRamp('F1'),
  contrast: 1,
  invert: false,
  normalise: false, // levels from the view's own lowest and highest value
  resolution: 1, // canvas pixels per device pixel
  mode: 'single',
  split: 0.5, // where B starts, as a fraction of the width
  yaw: 30, // height map: degrees about the vertical
  pitch: 40, // degrees above the ground
  relief: 0.15, // height of a levelled value of 1, as a fraction of the map's depth
  // The classic fast counterpart of A's function.
  b: Object.freeze(noiseDefaults('cellular2x2')),
});

const range = ({ min, max }) => [min, max];

/** The allowed range [min, max] of each number of a noise. */
export const noiseLimits = Object.freeze({
  jitter: range(libraryLimits.jitter),
  smoothness: range(libraryLimits.smoothness),
  minkowski: range(libraryLimits.minkowski),
  periodX: range(libraryLimits.period),
  periodY: range(libraryLimits.period),
  periodZ: range(libraryLimits.period),
  periodW: range(libraryLimits.period),
  seed: range(libraryLimits.seed),
  intSeed: range(libraryLimits.intSeed),
  octaves: range(libraryLimits.octaves),
  lacunarity: [1, 4],
  gain: [0.05, 1.5],
  warp: [0, 4],
});

/** The allowed range [min, max] of each number. */
export const limits = Object.freeze({
  ...noiseLimits,
  cell: [4, 512],
  x: [-1e6, 1e6],
  y: [-1e6, 1e6],
  z: [-1e6, 1e6],
  w: [-1e6, 1e6],
  speed: [-4, 4],
  contrast: [0, 8],
  resolution: [0.125, 2],
  split: [0.05, 0.95],
  yaw: [-180, 180],
  pitch: [5, 89],
  relief: [0, 1],
});

/** The numbers the renderer takes as integers. */
export const integers = Object.freeze(['periodX', 'periodY', 'periodZ', 'periodW', 'seed', 'intSeed', 'octaves']);

/** The choices of each setting that is one of a list, by the text the hash stores. */
export const choices = Object.freeze({
  variant: Object.fromEntries(drawable.map((name) => [name, name])),
  output: outputs,
  ramp: ramps,
  metric: metrics,
  fractal: { none: null, ...fractals },
  mode: modes,
});

const clampNumbers = (object, table) => {
  for (const [key, [min, max]] of Object.entries(table)) object[key] = Math.min(Math.max(Number(object[key]) || 0, min), max);
  for (const key of integers) object[key] = Math.round(object[key]);
};

/** Brings every number of `settings` (and of its noise B) into its range, in place. */
export function clampToLimits(settings) {
  clampNumbers(settings, limits);
  clampNumbers(settings.b, noiseLimits);
}

/** A fresh, editable copy of the defaults. */
export const freshSettings = () => ({ ...defaults, b: { ...defaults.b } });

/**
 * Copies every setting of `source` into `target` in place, B's into target.b, so that
 * whatever holds target and target.b (the control panel) sees the new values.
 */
export function assignSettings(target, source) {
  const { b, ...rest } = source;
  Object.assign(target, rest);
  Object.assign(target.b, b);
  return target;
}

/** The noise settings of A, as an object of their own (for copying into B). */
export const noiseOf = (settings) => Object.fromEntries(NOISE_KEYS.map((key) => [key, settings[key]]));
