// What the live view draws, and how: the plan of a frame (which noises, on what field, over
// which columns), their value fields, the analysis grid, and the picture or height map made
// from them. Every GL object the view owns lives here, so a lost context is one call.
import { analysisSize, channel } from './analysis.js';
import { displaySources, drawPicture } from './display-program.js';
import { drawField, fieldParams, fieldSources } from './field-program.js';
import { drawHeightMap, gridSize, heightMapSources } from './height-map.js';
import { drawnNoises } from './in-use.js';
import { createProgramCache } from './program-cache.js';
import { startReadback } from './readback.js';
import { createTarget } from './targets.js';

/**
 * @typedef {object} Plan
 * @property {object[]} noises the noises drawn: A, and B in the split and difference views
 * @property {import('./program-cache.js').CachedProgram[]} programs their field programs
 * @property {ReturnType<typeof fieldParams>[]} params their uniforms
 * @property {[number, number][]} columns the pixel columns [from, to) each noise covers
 * @property {number} width the field's size in pixels: the canvas's, or the height map's grid
 * @property {number} height
 * @property {number} pixelsPerCss field pixels per CSS pixel
 * @property {number} samples pixels drawn in all
 * @property {string} key what is drawn, for the draw timer: programs, octaves, columns
 */

/** @param {WebGL2RenderingContext} gl */
export function createScene(gl) {
  const cache = createProgramCache(gl);
  let fields = []; // r32f targets, one per noise
  let grids = []; // r32f targets of the analysis grid
  let warm = null; // a 1×1 target: a new program's first, compiling draw goes there
  const ids = new WeakMap();
  let nextId = 1;
  const idOf = (entry) => (ids.has(entry) ? ids.get(entry) : (ids.set(entry, nextId), nextId++));

  const sized = (list, count, width, height) => {
    for (let n = 0; n < count; n++) {
      if (list[n] && list[n].width === width && list[n].height === height) continue;
      list[n]?.dispose();
      list[n] = createTarget(gl, 'r32f', width, height);
    }
    return list;
  };

  return {
    cache,

    /**
     * The plan of a frame for `settings` on a canvas of width × height pixels at
     * `pixelsPerCss` canvas pixels per CSS pixel.
     * @returns {Plan}
     */
    plan(settings, canvasWidth, canvasHeight, pixelsPerCss) {
      const [width, height] = settings.mode === 'height' ? gridSize(canvasWidth, canvasHeight) : [canvasWidth, canvasHeight];
      const ratio = (pixelsPerCss * width) / canvasWidth;
      const noises = drawnNoises(settings);
      const programs = noises.map((noise) => cache.get(fieldSources(noise)));
      const params = noises.map((noise) => fieldParams(noise, settings, width, height, ratio));
      const splitAt = Math.round(settings.split * width);
      const columns = settings.mode === 'split' ? [[0, splitAt], [splitAt, width]] : noises.map(() => [0, width]);
      const samples = columns.reduce((sum, [from, to]) => sum + (to - from) * height, 0);
      const key = JSON.stringify([programs.map(idOf), params.map((p) => p.parameters.octaves), columns, height]);
      return { noises, programs, params, columns, width, height, pixelsPerCss: ratio, samples, key };
    },

    /** Draws each new program of the plan once into a 1×1 target, so that its compile is not in a timed draw. */
    warmUp(plan) {
      warm ??= createTarget(gl, 'r32f', 1, 1);
      plan.programs.forEach((entry, n) => entry.fresh && drawField(gl, entry, warm, plan.params[n]));
    },

    /** Draws the plan's value fields; returns the target the last draw wrote. */
    drawFields(plan) {
      sized(fields, plan.noises.length, plan.width, plan.height);
      plan.programs.forEach((entry, n) => drawField(gl, entry, fields[n], plan.params[n], { from: plan.columns[n][0], to: plan.columns[n][1] }));
      return fields[plan.noises.length - 1];
    },

    /**
     * Draws the plan's noises on the analysis grid (the same view and octaves, fewer
     * pixels) and starts reading them back; the result's poll() gives one Float32Array of
     * values per noise once they are in.
     */
    analyse(plan, settings) {
      const [width, height] = analysisSize(plan.width, plan.height);
      sized(grids, plan.noises.length, width, height);
      const ratio = (plan.pixelsPerCss * width) / plan.width;
      const readbacks = plan.noises.map((noise, n) => {
        // The grid keeps the view's octaves: it samples the view, it is not a smaller view.
        const params = { ...fieldParams(noise, settings, width, height, ratio), parameters: plan.params[n].parameters };
        drawField(gl, plan.programs[n], grids[n], params);
        return startReadback(gl, grids[n]);
      });
      const values = [];
      return {
        width,
        height,
        poll() {
          readbacks.forEach((readback, n) => (values[n] ??= readback.poll()));
          return values.length === readbacks.length && values.every(Boolean) ? values.map((pixels) => channel(pixels)) : null;
        },
        cancel: () => readbacks.forEach((readback) => readback.cancel()),
      };
    },

    /** Draws the picture (or the height map) from the fields the last drawFields wrote. */
    drawPicture(plan, settings, levels) {
      const { ramp, contrast, invert } = settings;
      if (settings.mode === 'height') {
        drawHeightMap(gl, cache.get(heightMapSources(ramp)), { field: fields[0], ...settings, levels, contrast, invert });
        return;
      }
      drawPicture(gl, cache.get(displaySources(ramp)), {
        target: null,
        width: gl.drawingBufferWidth,
        height: gl.drawingBufferHeight,
        fieldA: fields[0].texture,
        fieldB: fields[1]?.texture ?? null,
        mode: settings.mode,
        split: plan.columns[1]?.[0] ?? 0,
        levels,
        contrast,
        invert,
      });
    },

    /** The context was lost: every GL object is gone. */
    lost() {
      cache.clear();
      fields = [];
      grids = [];
      warm = null;
    },
  };
}
