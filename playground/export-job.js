// An export that leaves the page free: the view drawn again at the size asked for, in
// horizontal strips of whole rows, each read back without waiting (readback.js) and written
// to the file as it comes in. A strip's height is set from how long the last one took, so
// that each keeps the GPU for about STRIP_MS: the page goes on answering between strips,
// shows the progress, and can cancel. The view is the canvas's, spread over the export's
// width; the height map exports its field as a flat picture.
import { drawPicture, displaySources } from './display-program.js';
import { drawField, fieldParams, fieldSources } from './field-program.js';
import { drawnNoises } from './in-use.js';
import { createPfmWriter } from './pfm.js';
import { createPngWriter, rowBytes } from './png.js';
import { startReadback } from './readback.js';
import { createTarget } from './targets.js';

/** The largest export side. */
export const MAX_EXPORT_SIDE = 4096;

/** About how long one strip may keep the GPU, in ms. */
export const STRIP_MS = 50;

/** The most pixels a strip holds: its read-back (4 MB as floats) and its rows' encoding take the page a few ms. */
const MAX_STRIP_PIXELS = 1 << 18;

/** What each format holds. */
export const EXPORT_FORMATS = Object.freeze({
  png8: { label: 'PNG, 8-bit colour: the picture', extension: 'png', kind: '', target: 'rgba8', bottomUp: false },
  png16: { label: 'PNG, 16-bit grey: the levelled, toned value (a height map)', extension: 'png', kind: '16bit', target: 'rg32f', bottomUp: false },
  pfm: { label: 'PFM, 32-bit float: the raw value', extension: 'pfm', kind: 'float', target: 'rg32f', bottomUp: true },
});

export class ExportCancelled extends Error {
  constructor() {
    super('export cancelled');
    this.name = 'ExportCancelled';
  }
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

/** PNG rows, top first, from a strip's RGBA pixels (bottom row first). */
export function pngRows(pixels, width, rows, format) {
  const stride = rowBytes(width, format);
  const bytes = new Uint8Array(stride * rows);
  const view = new DataView(bytes.buffer);
  for (let r = 0; r < rows; r++) {
    const from = (rows - 1 - r) * width * 4;
    let at = r * stride + 1; // byte 0 of the row: filter 0
    for (let i = 0; i < width; i++, at += format === 'grey16' ? 2 : 3) {
      const p = from + 4 * i;
      if (format === 'grey16') view.setUint16(at, Math.round(Math.min(Math.max(pixels[p + 1], 0), 1) * 65535));
      else bytes.set(pixels.subarray(p, p + 3), at);
    }
  }
  return bytes;
}

/**
 * @param {WebGL2RenderingContext} gl
 * @param {ReturnType<typeof import('./program-cache.js').createProgramCache>} cache
 * @param {{ settings: object, width: number, height: number, format: keyof typeof EXPORT_FORMATS,
 *   pixelsPerCss: number, canvasWidth: number, levels: { low: number, scale: number },
 *   msPerSample?: number | null, text?: Record<string, string>, onProgress?: (done: number) => void }} job
 *   pixelsPerCss and canvasWidth: the canvas's, whose view is exported; msPerSample: the
 *   view's draw time per pixel, for the first strip's height
 * @returns {{ done: Promise<Blob>, cancel: () => void }}
 */
export function startExport(gl, cache, job) {
  const { width, height, levels, onProgress = () => {} } = job;
  const format = EXPORT_FORMATS[job.format];
  const settings = { ...job.settings, b: { ...job.settings.b }, mode: job.settings.mode === 'height' ? 'single' : job.settings.mode };
  let cancelled = false;
  let readback = null;

  const run = async () => {
    const ratio = (width / job.canvasWidth) * job.pixelsPerCss;
    const noises = drawnNoises(settings);
    const programs = noises.map((noise) => cache.get(fieldSources(noise)));
    const picture = cache.get(displaySources(settings.ramp));
    [...programs, picture].forEach((entry) => cache.hold(entry));
    const params = noises.map((noise) => fieldParams(noise, settings, width, height, ratio));
    const splitAt = Math.round(settings.split * width);
    const columns = settings.mode === 'split' ? [[0, splitAt], [splitAt, width]] : noises.map(() => [0, width]);
    const maxRows = Math.max(1, Math.min(height, Math.floor(MAX_STRIP_PIXELS / width)));
    const fields = noises.map(() => createTarget(gl, 'r32f', width, maxRows));
    const out = createTarget(gl, format.target, width, maxRows);
    const pngFormat = job.format === 'png16' ? 'grey16' : 'rgb8';
    const writer = job.format === 'pfm' ? createPfmWriter({ width, height }) : createPngWriter({ width, height, format: pngFormat, text: job.text });
    const pixelsPerRow = columns.reduce((sum, [from, to]) => sum + to - from, 0);
    let rows = job.msPerSample ? Math.round(STRIP_MS / (job.msPerSample * pixelsPerRow)) : 8;
    try {
      for (let done = 0; done < height; ) {
        rows = Math.min(Math.max(1, rows), maxRows, height - done);
        const y0 = format.bottomUp ? done : height - done - rows; // the strip's lowest GL row
        if (gl.isContextLost()) throw new Error('the WebGL2 context was lost during the export');
        noises.forEach((_, n) => {
          const shifted = { ...params[n], offset: [params[n].offset[0], params[n].offset[1] + y0 * params[n].scale] };
          drawField(gl, programs[n], fields[n], shifted, { from: columns[n][0], to: columns[n][1], height: rows });
        });
        drawPicture(gl, picture, {
          target: out,
          width,
          height: rows,
          fieldA: fields[0].texture,
          fieldB: fields[1]?.texture ?? null,
          mode: settings.mode,
          split: splitAt,
          origin: [0, y0],
          levels,
          contrast: settings.contrast,
          invert: settings.invert,
          writeValue: job.format !== 'png8',
        });
        const started = performance.now();
        readback = startReadback(gl, out, { height: rows });
        let pixels;
        while (!(pixels = readback.poll())) {
          if (cancelled) throw new ExportCancelled();
          await sleep(4);
        }
        readback = null;
        const msPerRow = (performance.now() - started) / rows;
        const written = rows;
        // The next strip: about STRIP_MS of drawing, at most four times this one.
        rows = Math.min(Math.round(STRIP_MS / Math.max(msPerRow, 1e-3)), 4 * rows);
        if (job.format === 'pfm') {
          const values = new Float32Array(width * written);
          for (let n = 0; n < values.length; n++) values[n] = pixels[4 * n];
          await writer.addRows(values);
        } else {
          await writer.addRows(pngRows(pixels, width, written, pngFormat));
        }
        done += written;
        onProgress(done / height);
        if (cancelled) throw new ExportCancelled();
      }
      return await writer.finish();
    } catch (error) {
      writer.abort();
      throw error;
    } finally {
      readback?.cancel();
      [...fields, out].forEach((target) => target.dispose());
      [...programs, picture].forEach((entry) => cache.release(entry));
    }
  };

  return {
    done: run(),
    cancel() {
      cancelled = true;
    },
  };
}
