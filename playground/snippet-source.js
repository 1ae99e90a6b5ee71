// The GLSL snippet of the view: the library's viewSnippetSource for noise A, with the
// playground's warp and levels written in as constants where the view has them, so the
// snippet draws on a target of the canvas's size what the canvas shows of A.
import { viewSnippetSource } from '../src/index.js';
import { featureParams, featuresOf } from './features.js';
import { insertBeforeMain, levelsWithConstants, warpWithConstant } from './stages.js';
import { viewTransform } from './view.js';

/**
 * @param {object} settings
 * @param {number} width the target's size in pixels
 * @param {number} height
 * @param {number} pixelsPerCss target pixels per CSS pixel
 * @param {{ low: number, scale: number }} levels
 * @returns {string}
 */
export function viewSnippet(settings, width, height, pixelsPerCss, levels) {
  const { variant, output, ramp, jitter, z, contrast, invert } = settings;
  const view = { variant, output, ramp, jitter, z, contrast, invert, ...viewTransform(settings, width, height, pixelsPerCss), ...featuresOf(settings), ...featureParams(settings, settings.cell * pixelsPerCss) };
  const stages = [];
  if (settings.warp > 0) stages.push(warpWithConstant(settings.warp));
  if (levels.low !== 0 || levels.scale !== 1) stages.push(levelsWithConstants(levels));
  const source = viewSnippetSource(view);
  return stages.length ? insertBeforeMain(source, 'snippet.frag', stages.join('\n')) : source;
}
