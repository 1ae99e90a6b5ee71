// The controls of one noise (A's or B's): function, output, jitter and warp, the tiling
// folder of the configurable form, and the fractal-sum folder. A setting the view does not
// use is disabled, and the folder says why in words (a tooltip alone would not show: lil-gui
// takes pointer events off a disabled control).
import { catalogue, fractals, metrics, outputsOf, takesIntSeed } from '../src/index.js';
import { inactiveReason } from './in-use.js';
import { drawable, noiseLimits } from './settings.js';
import { functionMeaning, outputMeanings, settingMeanings } from './tooltips.js';

/** A line of text in a lil-gui folder, above its controls. */
function addHint(folder) {
  const hint = document.createElement('p');
  hint.className = 'hint';
  folder.$children.prepend(hint);
  return hint;
}

/**
 * @param {object} settings the whole settings (for which settings are in use)
 * @param {object} noise the noise these controls edit: settings itself (A) or settings.b
 * @param {{ main: object, parent: object, titles: [string, string], prefix: string }} place the
 *   lil-gui folder for the function, output, jitter and warp; the folder that gets the tiling
 *   and fractal-sum folders, titled `titles`, after them; the prefix of the controls' names:
 *   '' for A, 'B ' for B
 */
export function addNoiseControls(settings, noise, { main, parent, titles, prefix }) {
  const keyed = []; // [controller, key]
  const add = (folder, key, name, ...rest) => {
    const controller = folder.add(noise, key, ...rest).name(prefix + name);
    controller.domElement.title = settingMeanings[key];
    keyed.push([controller, key]);
    return controller;
  };
  const number = (folder, key, name, step) => add(folder, key, name, ...noiseLimits[key], step);
  const titled = (controller, meaning) => [...controller.$select.options].forEach((option) => (option.title = meaning(option.textContent)));

  const variant = add(main, 'variant', 'function', drawable).onChange((name) => {
    // Each function has its own best jitter (0.8 keeps the 2×2 searches free of seams).
    noise.jitter = catalogue[name].defaultJitter;
    listOutputs();
  });
  titled(variant, functionMeaning);
  const output = add(main, 'output', 'output', outputsOf(noise.variant));
  const listOutputs = () => {
    if (!outputsOf(noise.variant).includes(noise.output)) noise.output = outputsOf(noise.variant)[0];
    output.options(outputsOf(noise.variant));
    titled(output, (name) => outputMeanings[name]);
  };
  listOutputs();
  number(main, 'jitter', 'jitter', 0.01);
  number(main, 'smoothness', 'smoothness', 0.01);
  number(main, 'warp', 'domain warp', 0.01);
  const intSeed = number(main, 'intSeed', 'seed (int32)', 1);

  const tiling = parent.addFolder(titles[0]).close();
  const tilingHint = addHint(tiling);
  add(tiling, 'configurable', 'configurable');
  add(tiling, 'metric', 'metric', Object.keys(metrics));
  number(tiling, 'minkowski', 'Minkowski p', 0.1);
  number(tiling, 'periodX', `period x (${noiseLimits.periodX[1]}: none)`, 1);
  number(tiling, 'periodY', 'period y', 1);
  const periodZ = number(tiling, 'periodZ', 'period z', 1);
  const periodW = number(tiling, 'periodW', 'period w', 1);
  number(tiling, 'seed', 'seed', 1);

  const fractal = parent.addFolder(titles[1]).close();
  const fractalHint = addHint(fractal);
  add(fractal, 'fractal', 'sum', ['none', ...Object.keys(fractals)]);
  number(fractal, 'octaves', 'octaves', 1);
  number(fractal, 'lacunarity', 'lacunarity', 0.01);
  number(fractal, 'gain', 'gain', 0.01);

  const hints = [
    [tilingHint, 'metric'],
    [fractalHint, 'octaves'],
  ];

  // B's folder shows only where B is drawn, so its controls answer as if it were.
  const reasonOf = (key) => (prefix ? inactiveReason({ ...settings, mode: 'split' }, `b.${key}`) : inactiveReason(settings, key));

  return {
    /** Shows the noise's values and which of its settings the view uses. */
    refresh() {
      listOutputs();
      tiling.show(Boolean(catalogue[noise.variant].configurable));
      periodZ.show(catalogue[noise.variant].dimension >= 3);
      periodW.show(catalogue[noise.variant].dimension === 4);
      intSeed.show(takesIntSeed(noise.variant));
      for (const [controller, key] of keyed) {
        const reason = reasonOf(key);
        controller.enable(!reason);
        controller.domElement.title = reason ? `${settingMeanings[key]}. Off: ${reason}` : settingMeanings[key];
        controller.updateDisplay();
      }
      for (const [hint, key] of hints) {
        const reason = reasonOf(key);
        hint.textContent = reason ? `Off: ${reason}.` : '';
        hint.hidden = !reason;
      }
    },
  };
}
