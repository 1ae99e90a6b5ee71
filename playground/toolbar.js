// The toolbar: the main actions, always in view (at the top on a wide screen, along the
// bottom on a phone): the view, the snippet, export, reset and help.
import { modes } from './settings.js';
import { settingMeanings } from './tooltips.js';

/**
 * @param {HTMLElement} bar the #toolbar element of index.html
 * @param {object} settings
 * @param {{ changed: () => void, toggle: (panel: 'help' | 'snippet' | 'export') => void, resetAll: () => void }} actions
 */
export function createToolbar(bar, settings, { changed, toggle, resetAll }) {
  const mode = bar.querySelector('#mode');
  for (const [value, name] of Object.entries(modes)) mode.append(Object.assign(document.createElement('option'), { value, textContent: name }));
  mode.title = settingMeanings.mode;
  mode.addEventListener('change', () => {
    settings.mode = mode.value;
    changed();
  });
  for (const panel of ['snippet', 'export', 'help']) bar.querySelector(`#open-${panel}`).addEventListener('click', () => toggle(panel));
  bar.querySelector('#reset-all').addEventListener('click', resetAll);

  return {
    /** Shows settings that changed elsewhere. */
    refresh() {
      mode.value = settings.mode;
    },
  };
}
