// The URL hash: every setting the view uses, written so that it reads back exactly; and
// the reading of a hash someone typed or pasted, which names each entry it could not use,
// says what is allowed and what it did instead, instead of resetting it without a word.
import { CellularError, catalogue, outputsOf } from '../src/index.js';
import { inactiveReason } from './in-use.js';
import { NOISE_KEYS, choices, defaultRamp, defaults, freshSettings, integers, limits, noiseLimits } from './settings.js';

/** Every key the hash may hold, in the order it writes them: A's and the view's, then B's. */
const KEYS = [...Object.keys(defaults).filter((key) => key !== 'b'), ...NOISE_KEYS.map((key) => `b.${key}`)];

/** The object and plain key that hold hash key `key`: settings.b for "b.…". */
const home = (settings, key) => (key.startsWith('b.') ? [settings.b, key.slice(2)] : [settings, key]);

const text = (value) => (typeof value === 'boolean' ? (value ? '1' : '0') : String(value));

/** The hash that stores the settings the view uses; numbers are written so that they read back exactly. */
export function hashFromSettings(settings) {
  const entries = KEYS.filter((key) => inactiveReason(settings, key) === null).map((key) => {
    const [object, name] = home(settings, key);
    return [key, text(object[name])];
  });
  return '#' + new URLSearchParams(entries).toString();
}

/** The value `raw` stands for as setting `name`, or a message saying what is allowed. */
function parse(name, raw) {
  if (Object.hasOwn(choices, name)) {
    if (Object.hasOwn(choices[name], raw)) return { value: raw };
    return { problem: `is not one of the choices; use one of ${Object.keys(choices[name]).join(', ')}` };
  }
  if (typeof defaults[name] === 'boolean') {
    if (raw === '0' || raw === '1') return { value: raw === '1' };
    return { problem: 'must be 0 or 1' };
  }
  const [min, max] = (Object.hasOwn(noiseLimits, name) ? noiseLimits : limits)[name];
  const number = raw.trim() === '' ? NaN : Number(raw);
  const integer = integers.includes(name);
  if (!(number >= min && number <= max) || (integer && !Number.isInteger(number))) {
    return { problem: `must be ${integer ? 'an integer' : 'a number'} in [${min}, ${max}]` };
  }
  return { value: number };
}

/**
 * The settings a hash such as "#variant=cellular3D&z=2" describes. What it leaves out is
 * at its default (a link describes the whole view); an entry it gets wrong keeps the value
 * `fallback` has (the current view when a hash is typed into the address bar), and is
 * named in `problems` and in `error`, a CellularError that lists every one.
 * @param {string} hash
 * @param {object} [fallback] the settings whose values stand in for bad entries
 * @returns {{ settings: object, problems: string[], error: CellularError | null }}
 */
export function settingsFromHash(hash, fallback = defaults) {
  const settings = freshSettings();
  const given = new URLSearchParams(hash.replace(/^#/, ''));
  const problems = [];
  const used = [];
  for (const [key, raw] of given) {
    if (!KEYS.includes(key)) {
      problems.push(`"${key}" is not a setting; the settings are ${KEYS.join(', ')}`);
      continue;
    }
    const [object, name] = home(settings, key);
    const { value, problem } = parse(name, raw);
    if (problem === undefined) {
      object[name] = value;
      used.push(key);
    } else {
      const [kept] = home(fallback, key);
      object[name] = kept[name];
      problems.push(`${key}=${raw} ${problem}; kept ${key}=${text(kept[name])}`);
    }
  }
  for (const prefix of ['', 'b.']) {
    const [noise] = home(settings, `${prefix}variant`);
    // A link that names a function but no jitter gets that function's own default.
    if (!given.has(`${prefix}jitter`)) noise.jitter = catalogue[noise.variant].defaultJitter;
    if (!outputsOf(noise.variant).includes(noise.output)) {
      if (given.has(`${prefix}output`)) problems.push(`${prefix}output=${noise.output} cannot show ${noise.variant}; its outputs are ${outputsOf(noise.variant).join(', ')}; showing ${outputsOf(noise.variant)[0]}`);
      noise.output = outputsOf(noise.variant)[0];
    }
  }
  if (!given.has('ramp')) settings.ramp = defaultRamp(settings.output);
  for (const key of used) {
    const reason = inactiveReason(settings, key);
    if (reason) problems.push(`${key}=${given.get(key)} has no effect here: ${reason}`);
  }
  const error = problems.length ? new CellularError(`this link's hash has ${problems.length === 1 ? 'a problem' : `${problems.length} problems`}:\n• ${problems.join('\n• ')}`) : null;
  return { settings, problems, error };
}
