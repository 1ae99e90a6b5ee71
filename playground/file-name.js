// The export's file name, after its settings: the function and output (B's too where B is
// drawn), the ramp, every other setting the view uses that differs from its default
// (fractal sum, period, seed, metric, warp, levels, centre, zoom, z…), the size and the
// format. The full URL hash goes into a PNG's text chunk as well.
import { catalogue } from '../src/index.js';
import { hashFromSettings } from './hash.js';
import { defaults } from './settings.js';

/** Settings that do not change the picture (the canvas's resolution, playing). */
const NOT_PICTURE = ['resolution', 'play', 'speed'];

/** Always named, even at their defaults. */
const ALWAYS = ['variant', 'output', 'ramp', 'b.variant', 'b.output'];

/** The default of hash key `key` in `settings` (a jitter's is its function's). */
function defaultOf(settings, key) {
  const [noise, name] = key.startsWith('b.') ? [settings.b, key.slice(2)] : [settings, key];
  if (name === 'jitter') return String(catalogue[noise.variant].defaultJitter);
  const value = (key.startsWith('b.') ? defaults.b : defaults)[name];
  return typeof value === 'boolean' ? (value ? '1' : '0') : String(value);
}

/** Characters a file name can hold on every common system. */
const safe = (text) => text.replace(/\*/g, 'x').replace(/[^A-Za-z0-9._=-]+/g, '-');

/**
 * @param {object} settings
 * @param {number} width
 * @param {number} height
 * @param {string} extension 'png' or 'pfm'
 * @param {string} [kind] what the file holds, such as '16bit'
 */
export function exportFileName(settings, width, height, extension, kind = '') {
  const parts = ['webgl-cellular'];
  for (const [key, value] of new URLSearchParams(hashFromSettings(settings).slice(1))) {
    if (NOT_PICTURE.includes(key)) continue;
    if (ALWAYS.includes(key)) parts.push(safe(key.startsWith('b.') ? `B-${value}` : value));
    else if (value !== defaultOf(settings, key)) parts.push(safe(`${key}=${value}`));
  }
  parts.push(`${width}x${height}`);
  if (kind) parts.push(kind);
  return `${parts.join('_')}.${extension}`;
}
