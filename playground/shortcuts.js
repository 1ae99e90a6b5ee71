// Keyboard shortcuts: one table that both the key handler and the help overlay read, so
// the help lists exactly the keys that work. Keys typed into a field or list are the
// field's, not shortcuts.
import { catalogue, fractals, outputsOf, ramps } from '../src/index.js';
import { drawable, modes } from './settings.js';

/** The next (step 1) or previous (step −1) item of `list` after `value`, wrapping round. */
const cycle = (list, value, step) => list[(list.indexOf(value) + step + list.length) % list.length];

/** How far an arrow key pans, in CSS pixels, and how much + and − zoom. */
const PAN_STEP = 40;
const ZOOM_STEP = 1.25;

/**
 * @typedef {object} ShortcutApp what a shortcut may do
 * @property {object} settings
 * @property {(panel: 'help' | 'snippet' | 'export') => void} toggle
 * @property {() => void} closePanels
 * @property {() => void} resetView
 * @property {() => void} resetAll
 * @property {(dx: number, dy: number) => void} pan in CSS pixels
 * @property {(factor: number) => void} zoom about the centre
 */

/** @type {{ keys: string[], does: string, run: (app: ShortcutApp, key: string) => void }[]} */
export const shortcuts = [
  { keys: ['?'], does: 'show or hide this help', run: (app) => app.toggle('help') },
  { keys: ['Escape'], does: 'close the open panels', run: (app) => app.closePanels() },
  { keys: ['1', '2', '3', '4'], does: `view: ${Object.values(modes).join(', ')}`, run: (app, key) => (app.settings.mode = Object.keys(modes)[Number(key) - 1]) },
  { keys: [' '], does: 'play or pause z (3D functions)', run: (app) => (app.settings.play = !app.settings.play) },
  { keys: ['f', 'F'], does: 'next or previous function', run: (app, key) => setVariant(app.settings, cycle(drawable, app.settings.variant, key === 'f' ? 1 : -1)) },
  { keys: ['o', 'O'], does: 'next or previous output', run: (app, key) => (app.settings.output = cycle(outputsOf(app.settings.variant), app.settings.output, key === 'o' ? 1 : -1)) },
  { keys: ['c', 'C'], does: 'next or previous colour ramp', run: (app, key) => (app.settings.ramp = cycle(Object.keys(ramps), app.settings.ramp, key === 'c' ? 1 : -1)) },
  { keys: ['s'], does: 'fractal sum: none, then each kind', run: (app) => (app.settings.fractal = cycle(['none', ...Object.keys(fractals)], app.settings.fractal, 1)) },
  { keys: ['i'], does: 'invert the ramp', run: (app) => (app.settings.invert = !app.settings.invert) },
  { keys: ['n'], does: 'auto-normalise on or off', run: (app) => (app.settings.normalise = !app.settings.normalise) },
  { keys: ['g'], does: 'the GLSL snippet', run: (app) => app.toggle('snippet') },
  { keys: ['e'], does: 'the export panel', run: (app) => app.toggle('export') },
  { keys: ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown'], does: 'pan', run: (app, key) => app.pan(...{ ArrowLeft: [PAN_STEP, 0], ArrowRight: [-PAN_STEP, 0], ArrowUp: [0, PAN_STEP], ArrowDown: [0, -PAN_STEP] }[key]) },
  { keys: ['+', '-'], does: 'zoom in or out', run: (app, key) => app.zoom(key === '+' ? ZOOM_STEP : 1 / ZOOM_STEP) },
  { keys: ['0'], does: 'reset the view (centre and cell size)', run: (app) => app.resetView() },
  { keys: ['R'], does: 'reset every setting (the browser\'s Back undoes it)', run: (app) => app.resetAll() },
];

/** A new function for A, with its own default jitter, as the function list does. */
function setVariant(settings, variant) {
  settings.variant = variant;
  settings.jitter = catalogue[variant].defaultJitter;
  if (!outputsOf(variant).includes(settings.output)) settings.output = outputsOf(variant)[0];
}

/** How a key is written in the help. */
export const keyName = (key) => ({ ' ': 'Space', Escape: 'Esc', ArrowLeft: '←', ArrowRight: '→', ArrowUp: '↑', ArrowDown: '↓' })[key] ?? key;

/**
 * Runs the shortcut of `event`'s key, if it has one and the key was not typed into a field.
 * @param {KeyboardEvent} event
 * @param {ShortcutApp} app
 * @returns {boolean} whether a shortcut ran
 */
export function runShortcut(event, app) {
  if (event.ctrlKey || event.metaKey || event.altKey) return false;
  // Space on a focused button presses it, as it should.
  const own = event.key === ' ' ? 'input, select, textarea, button, [contenteditable]' : 'input, select, textarea, [contenteditable]';
  const typing = event.target instanceof HTMLElement && event.target.closest(own);
  if (typing) return false;
  const shortcut = shortcuts.find(({ keys }) => keys.includes(event.key));
  if (!shortcut) return false;
  event.preventDefault();
  shortcut.run(app, event.key);
  return true;
}
