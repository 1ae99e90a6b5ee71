// The playground's own GLSL stages between a view's value and its colour (domain warp,
// levels), put into the library's sources just before their main template. Every program
// the library assembles ends with that template, and every earlier line defines what main
// reads, so a stage there sees CELLULAR_VALUE defined and may redefine it.
import { programTemplates } from '../src/generated/program.js';
import { floatLiteral } from '../src/webgl/sources.js';
import levelsStage from './shaders/levels.glsl?raw';
import warpStage from './shaders/warp.glsl?raw';

/**
 * `source` with `stage` inserted before its main template `main` (e.g. 'render.frag').
 * @param {string} source a fragment shader the library assembled
 * @param {string} main the name of the program template it ends with
 * @param {string} stage
 */
export function insertBeforeMain(source, main, stage) {
  const template = programTemplates[main];
  if (!source.endsWith(template)) throw new Error(`the fragment shader does not end with ${main}, so the playground cannot put its stages before main`);
  return source.slice(0, source.length - template.length) + stage + '\n' + template;
}

/** The warp stage with its amount read from the uniform u_warp (the live view). */
export const warpWithUniform = () => ['uniform float u_warp;', '#define CELLULAR_WARP u_warp', warpStage].join('\n');

/** The warp stage with its amount written in (a copied snippet). */
export const warpWithConstant = (amount) => [`#define CELLULAR_WARP ${floatLiteral(amount)}`, warpStage].join('\n');

/** The levels stage with [low, low + 1 / scale] written in (a copied snippet). */
export const levelsWithConstants = ({ low, scale }) => [`#define CELLULAR_LEVEL_LOW ${floatLiteral(low)}`, `#define CELLULAR_LEVEL_SCALE ${floatLiteral(scale)}`, levelsStage].join('\n');
