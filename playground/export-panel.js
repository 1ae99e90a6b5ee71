// The export panel: format, size (the canvas's until set otherwise), a start button, and
// while an export runs its progress, the time it has taken and a cancel button.
import { EXPORT_FORMATS, MAX_EXPORT_SIDE } from './export-job.js';

/**
 * @param {HTMLElement} panel the #export section of index.html
 * @param {(request: { format: string, width: number, height: number }, onProgress: (done: number) => void) => { done: Promise<unknown>, cancel: () => void } | null} start
 *   starts an export and returns it, or null when none could start; onProgress takes the share done
 */
export function createExportPanel(panel, start) {
  const $ = (id) => panel.querySelector(`#export-${id}`);
  const format = $('format');
  const width = $('width');
  const height = $('height');
  const progress = $('progress');
  const bar = progress.querySelector('progress');
  const status = $('status');
  const note = $('note');
  let canvasSize = [1, 1];
  let chosen = false; // the user set a size of their own
  let running = null;

  for (const [value, { label }] of Object.entries(EXPORT_FORMATS)) format.append(Object.assign(document.createElement('option'), { value, textContent: label }));
  for (const input of [width, height]) {
    Object.assign(input, { min: 1, max: MAX_EXPORT_SIDE, step: 1 });
    input.addEventListener('change', () => (chosen = true));
  }
  const showCanvasSize = () => {
    width.value = canvasSize[0];
    height.value = canvasSize[1];
  };
  $('canvas-size').addEventListener('click', () => {
    chosen = false;
    showCanvasSize();
  });
  panel.querySelector('#export-close').addEventListener('click', () => (panel.hidden = true));

  const side = (input, name) => {
    const value = Number(input.value);
    if (!Number.isInteger(value) || value < 1 || value > MAX_EXPORT_SIDE) throw new RangeError(`the ${name} must be a whole number of pixels from 1 to ${MAX_EXPORT_SIDE}, got ${input.value || 'nothing'}`);
    return value;
  };

  $('start').addEventListener('click', () => {
    if (running) return;
    let request;
    try {
      request = { format: format.value, width: side(width, 'width'), height: side(height, 'height') };
    } catch (error) {
      note.textContent = `No export: ${error.message}.`;
      return;
    }
    const began = performance.now();
    running = start(request, (done) => {
      bar.value = done;
      const seconds = (performance.now() - began) / 1000;
      const left = done > 0 ? (seconds * (1 - done)) / done : null;
      status.textContent = `${(100 * done).toFixed(0)}% · ${seconds.toFixed(1)} s${left !== null ? `, about ${left.toFixed(0)} s left` : ''}`;
    });
    if (!running) return;
    progress.hidden = false;
    $('start').disabled = true;
    bar.value = 0;
    status.textContent = 'starting…';
    note.textContent = '';
    running.done
      .then(() => (note.textContent = `Exported ${request.width}×${request.height} in ${((performance.now() - began) / 1000).toFixed(1)} s.`))
      .catch((error) => (note.textContent = error.name === 'ExportCancelled' ? 'Export cancelled.' : `No export: ${error.message}`))
      .finally(() => {
        running = null;
        progress.hidden = true;
        $('start').disabled = false;
      });
  });
  $('cancel').addEventListener('click', () => running?.cancel());

  return {
    get open() {
      return !panel.hidden;
    },
    set open(open) {
      panel.hidden = !open;
    },
    /** Tells the panel the canvas's size in pixels: the export's size until the user sets one. */
    canvasSizeChanged(size) {
      canvasSize = size;
      if (!chosen) showCanvasSize();
    },
  };
}

/** Offers `blob` to the user as a download named `name`. */
export function download(blob, name) {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(blob);
  link.download = name;
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 10_000);
}
