// The control panel (lil-gui), bound to the settings object itself. Functions, outputs,
// ramps, metrics and fractal sums are listed from the library's tables.
import GUI from 'lil-gui';
import { fractals, metrics, outputsOf, ramps, catalogue } from '../src/index.js';
import { defaults, drawable, limits } from './settings.js';
import { MAX_EXPORT_SIDE } from './export-png.js';

/**
 * @param {object} settings the live settings, edited in place
 * @param {{ changed: () => void, exportPNG: (width: number, height: number) => void, toggleSnippet: () => void }} actions
 */
export function createControls(settings, actions) {
  const gui = new GUI({ title: 'webgl-cellular' });
  const number = (folder, key, name, step) => folder.add(settings, key, ...limits[key], step).name(name);

  const noise = gui.addFolder('Noise');
  noise
    .add(settings, 'variant', drawable)
    .name('function')
    .onChange((variant) => {
      // Each function has its own best jitter (0.8 keeps the 2×2 searches free of seams).
      settings.jitter = catalogue[variant].defaultJitter;
      jitter.updateDisplay();
      showMotion();
      listOutputs();
      showPattern();
    });
  const jitter = number(noise, 'jitter', 'jitter', 0.01);
  // Only the outputs that can read the function's result: an edge distance has no F2.
  let outputChoice = noise.add(settings, 'output', outputsOf(settings.variant)).name('output');
  const listOutputs = () => {
    if (!outputsOf(settings.variant).includes(settings.output)) settings.output = outputsOf(settings.variant)[0];
    outputChoice = outputChoice.options(outputsOf(settings.variant)).name('output');
  };

  const view = gui.addFolder('View (drag, wheel, pinch)');
  number(view, 'cell', 'cell size (CSS px)', 1);
  view.add(settings, 'x').name('centre x');
  view.add(settings, 'y').name('centre y');
  view.add({ reset: () => Object.assign(settings, { cell: defaults.cell, x: defaults.x, y: defaults.y }) }, 'reset').name('reset view');

  const motion = gui.addFolder('Z / time (3D functions)');
  // z has no useful slider range (it runs on while playing): a number field, draggable.
  motion.add(settings, 'z').step(0.01).name('z').listen();
  motion.add(settings, 'play').name('play');
  number(motion, 'speed', 'speed (z per second)', 0.01);
  const showMotion = () => motion.show((catalogue[settings.variant].dimension === 3));
  showMotion();

  // The configurable form of cellular2D and cellular3D: a period per axis, a seed, a metric.
  const pattern = gui.addFolder('Tiling, seed, metric');
  pattern.add(settings, 'configurable').name('configurable');
  pattern.add(settings, 'metric', Object.keys(metrics)).name('metric');
  number(pattern, 'periodX', `period x (${limits.periodX[1]}: none)`, 1);
  number(pattern, 'periodY', 'period y', 1);
  const periodZ = number(pattern, 'periodZ', 'period z', 1);
  number(pattern, 'seed', 'seed', 1);
  const showPattern = () => {
    pattern.show(Boolean(catalogue[settings.variant].configurable));
    periodZ.show((catalogue[settings.variant].dimension === 3));
  };
  showPattern();

  const sum = gui.addFolder('Fractal sum');
  sum.add(settings, 'fractal', ['none', ...Object.keys(fractals)]).name('sum');
  number(sum, 'octaves', 'octaves', 1);
  number(sum, 'lacunarity', 'lacunarity', 0.01);
  number(sum, 'gain', 'gain', 0.01);

  const colour = gui.addFolder('Colour');
  colour.add(settings, 'ramp', Object.keys(ramps)).name('ramp');
  number(colour, 'contrast', 'contrast', 0.01);
  colour.add(settings, 'invert').name('invert');

  const canvas = gui.addFolder('Canvas');
  number(canvas, 'resolution', 'resolution scale', 0.125);

  // The export size follows the canvas's until the user sets one of their own.
  const exporting = { width: 1, height: 1 };
  let canvasSize = [1, 1];
  const output = gui.addFolder('Export and share');
  output.add({ snippet: actions.toggleSnippet }, 'snippet').name('GLSL snippet');
  output.add(exporting, 'width', 1, MAX_EXPORT_SIDE, 1).name('PNG width (px)').listen();
  output.add(exporting, 'height', 1, MAX_EXPORT_SIDE, 1).name('PNG height (px)').listen();
  output.add({ canvas: () => Object.assign(exporting, { width: canvasSize[0], height: canvasSize[1] }) }, 'canvas').name('use canvas size');
  output.add({ png: () => actions.exportPNG(exporting.width, exporting.height) }, 'png').name('export PNG');

  gui.onChange(actions.changed);
  // On a phone the panel would hide the picture: it starts folded, a tap on its title opens it.
  if (innerWidth < 600) gui.close();

  return {
    /** Tells the panel the canvas's size in pixels. */
    canvasSizeChanged(size) {
      if (exporting.width === canvasSize[0] && exporting.height === canvasSize[1]) Object.assign(exporting, { width: size[0], height: size[1] });
      canvasSize = size;
    },
    /** Shows settings that changed elsewhere (the hash, a gesture). */
    refresh() {
      listOutputs();
      gui.controllersRecursive().forEach((controller) => controller.updateDisplay());
      showMotion();
      showPattern();
    },
  };
}
