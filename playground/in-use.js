// Which settings the current view uses, and why the others do nothing: the controls
// disable those with the reason as their tooltip, the hash leaves them out (so a shared
// link never carries a setting that looks live but is not), and a link that sets one is told.
import { catalogue, takesIntSeed } from '../src/index.js';
import { euclideanOnlyReason } from '../src/catalogue.js';
import { NOISE_KEYS } from './settings.js';

const CONFIGURABLE = ['metric', 'minkowski', 'periodX', 'periodY', 'periodZ', 'periodW', 'seed'];
const FRACTAL = ['octaves', 'lacunarity', 'gain'];
const MOTION = ['z', 'play', 'speed'];

/** Whether a noise moves while playing: a 3D or 4D function (z, or for 4D w). */
export const moves = (noise) => catalogue[noise.variant].dimension >= 3;
/** The coordinate playing moves: w where a drawn noise is 4D, else z. */
export const playedKey = (settings) => (drawnNoises(settings).some((noise) => catalogue[noise.variant].dimension === 4) ? 'w' : 'z');
const HEIGHT_MAP = ['yaw', 'pitch', 'relief'];

const hasConfigurable = (variant) => Boolean(catalogue[variant].configurable);
const withConfigurable = () => Object.keys(catalogue).filter(hasConfigurable).join(' and ');

/** Whether the view draws noise B. */
export const drawsB = (settings) => settings.mode === 'split' || settings.mode === 'difference';

/** The noises the view draws: A, and B in the split and difference views. */
export const drawnNoises = (settings) => (drawsB(settings) ? [settings, settings.b] : [settings]);

/** Why the noise setting `key` of `noise` does nothing, or null when it is used. */
function noiseReason(noise, key) {
  const { variant } = noise;
  if (key === 'intSeed' && !takesIntSeed(variant)) return `${variant} takes no int32 seed (${Object.keys(catalogue).filter(takesIntSeed).join(', ')} do)`;
  if (key === 'configurable' && !hasConfigurable(variant)) return `${variant} has no configurable form (${withConfigurable()} have)`;
  if (CONFIGURABLE.includes(key)) {
    if (!hasConfigurable(variant)) return `${variant} has no configurable form, which takes the metric, period and seed (${withConfigurable()} have)`;
    if (!noise.configurable) return `only the configurable form (${catalogue[variant].configurable}) takes a metric, period and seed: tick "configurable"`;
    if (key === 'periodZ' && catalogue[variant].dimension < 3) return `${variant} is 2D: it has no z period`;
    if (key === 'periodW' && catalogue[variant].dimension !== 4) return `${variant} is ${catalogue[variant].dimension}D: only a 4D function has a w period`;
    if ((key === 'metric' || key === 'minkowski') && catalogue[catalogue[variant].configurable].euclideanOnly) return `${catalogue[variant].configurable} is Euclidean only: ${euclideanOnlyReason(catalogue[variant].configurable).split(': ')[1]}`;
    if (key === 'minkowski' && noise.metric !== 'minkowski') return 'the exponent of the Minkowski metric: choose metric minkowski';
  }
  if (key === 'smoothness' && catalogue[variant].parameter !== 'smoothness') {
    return `only the smooth F1 functions (${Object.keys(catalogue).filter((name) => catalogue[name].parameter === 'smoothness' && catalogue[name].role !== 'configurable').join(' and ')}) take a smoothness`;
  }
  if (FRACTAL.includes(key) && noise.fractal === 'none') return 'only a fractal sum has octaves, lacunarity and gain: choose fbm or ridged';
  return null;
}

/**
 * Why setting `key` does nothing in this view, or null when the view uses it. B's noise
 * settings are named "b.variant" and so on.
 * @param {object} settings
 * @param {string} key
 * @returns {string | null}
 */
export function inactiveReason(settings, key) {
  if (key.startsWith('b.')) {
    if (!drawsB(settings)) return 'noise B is drawn only in the A | B and A − B views';
    return noiseReason(settings.b, key.slice(2));
  }
  if (NOISE_KEYS.includes(key)) return noiseReason(settings, key);
  if (MOTION.includes(key) && !drawnNoises(settings).some(moves)) {
    return `${drawsB(settings) ? 'neither function is' : `${settings.variant} is not`} 3D or 4D, so there is no z to move through`;
  }
  if (key === 'w' && playedKey(settings) !== 'w') return `${drawsB(settings) ? 'neither function is' : `${settings.variant} is not`} 4D, so there is no w`;
  if (key === 'split' && settings.mode !== 'split') return 'the split position belongs to the A | B view';
  if (HEIGHT_MAP.includes(key) && settings.mode !== 'height') return `${key} belongs to the height-map view`;
  return null;
}
