// The playground's settings: one plain object that the controls edit, the view draws and
// the URL hash stores. Choices come from the library's tables, so new functions, outputs
// and ramps appear here by themselves.
import { fractals, metrics, outputs, outputsOf, ramps, catalogue, limits as libraryLimits, defaults as libraryDefaults } from '../src/index.js';

/** The functions the panel offers: every catalogue function but the configurable counterparts, which the tiling folder reaches. */
export const drawable = Object.keys(catalogue).filter((name) => catalogue[name].role !== 'configurable');

const range = ({ min, max }) => [min, max];

/** The view a fresh page shows. */
export const defaults = Object.freeze({
  variant: 'cellular2D',
  output: 'F1',
  jitter: catalogue.cellular2D.defaultJitter,
  cell: 48, // CSS pixels per noise unit (one cell)
  x: 0, // noise coordinates of the canvas centre
  y: 0,
  z: 0,
  play: false,
  speed: 0.25, // z units per second while playing
  ramp: 'viridis',
  contrast: 1,
  invert: false,
  resolution: 1, // canvas pixels per device pixel
  configurable: false, // cellular2D and cellular3D only: their tiling, seeded, metric form
  metric: 'euclidean',
  periodX: libraryDefaults.period, // the hash's own period: untiled
  periodY: libraryDefaults.period,
  periodZ: libraryDefaults.period,
  seed: libraryDefaults.seed,
  fractal: 'none',
  octaves: libraryDefaults.octaves,
  lacunarity: libraryDefaults.lacunarity,
  gain: libraryDefaults.gain,
});

/** The allowed range of each number: [min, max]. */
export const limits = Object.freeze({
  jitter: range(libraryLimits.jitter),
  cell: [4, 512],
  x: [-1e6, 1e6],
  y: [-1e6, 1e6],
  z: [-1e6, 1e6],
  speed: [-4, 4],
  contrast: [0, 8],
  resolution: [0.125, 2],
  periodX: range(libraryLimits.period),
  periodY: range(libraryLimits.period),
  periodZ: range(libraryLimits.period),
  seed: range(libraryLimits.seed),
  octaves: range(libraryLimits.octaves),
  lacunarity: [1, 4],
  gain: [0.05, 1.5],
});

/** The numbers the renderer takes as integers. */
const integers = ['periodX', 'periodY', 'periodZ', 'seed', 'octaves'];

/** Brings every number of `settings` into its range, in place. */
export function clampToLimits(settings) {
  for (const [key, [min, max]] of Object.entries(limits)) settings[key] = Math.min(Math.max(Number(settings[key]) || 0, min), max);
  for (const key of integers) settings[key] = Math.round(settings[key]);
}

const choices = { variant: Object.fromEntries(drawable.map((name) => [name, name])), output: outputs, ramp: ramps, metric: metrics, fractal: { none: null, ...fractals } };

/** The settings a hash such as "#variant=cellular3D&z=2" describes; what it lacks or gets wrong is left at the default. */
export function settingsFromHash(hash) {
  const settings = { ...defaults };
  const given = new URLSearchParams(hash.replace(/^#/, ''));
  const ignored = [];
  for (const [key, text] of given) {
    if (Object.hasOwn(choices, key) && Object.hasOwn(choices[key], text)) settings[key] = text;
    else if (typeof defaults[key] === 'boolean' && (text === '0' || text === '1')) settings[key] = text === '1';
    else if (Object.hasOwn(limits, key) && text.trim() !== '' && Number(text) >= limits[key][0] && Number(text) <= limits[key][1] && (!integers.includes(key) || Number.isInteger(Number(text)))) settings[key] = Number(text);
    else ignored.push(key);
  }
  // A link that names another function but no jitter gets that function's own default.
  if (!given.has('jitter')) settings.jitter = catalogue[settings.variant].defaultJitter;
  if (!outputsOf(settings.variant).includes(settings.output)) {
    if (given.has('output')) ignored.push('output');
    settings.output = outputsOf(settings.variant)[0];
  }
  return { settings, ignored };
}

/** The hash that stores `settings`; numbers are written so they read back exactly. */
export function hashFromSettings(settings) {
  const entries = Object.keys(defaults).map((key) => {
    const value = settings[key];
    return [key, typeof value === 'boolean' ? (value ? '1' : '0') : String(value)];
  });
  return '#' + new URLSearchParams(entries).toString();
}
