// The catalogue the WebGL2 helpers choose from: each function's GLSL, its dimension and
// default jitter, and the output mappings a view can show.
import * as glsl from './generated/glsl.js';

/** @typedef {'cellular2D' | 'cellular2x2' | 'cellular3D' | 'cellular2x2x2'} CellularVariant */
/** @typedef {'F1' | 'F2' | 'F2-F1' | 'F1*F2'} CellularOutput */

/**
 * @typedef {object} CellularVariantInfo
 * @property {string} source the self-contained GLSL snippet
 * @property {boolean} is3D whether the function takes a vec3
 * @property {number} defaultJitter the jitter of the one-argument overload
 */

/**
 * Every cellular function: its GLSL source, whether it takes a vec3, its default jitter.
 * The calls are marked pure so that a bundle which never reads the table drops it, and
 * with it the snippets it names.
 * @type {Readonly<Record<CellularVariant, Readonly<CellularVariantInfo>>>}
 */
export const variants = /* @__PURE__ */ Object.freeze({
  cellular2D: /* @__PURE__ */ Object.freeze({ source: glsl.cellular2D, is3D: false, defaultJitter: 1 }),
  cellular2x2: /* @__PURE__ */ Object.freeze({ source: glsl.cellular2x2, is3D: false, defaultJitter: 0.8 }),
  cellular3D: /* @__PURE__ */ Object.freeze({ source: glsl.cellular3D, is3D: true, defaultJitter: 1 }),
  cellular2x2x2: /* @__PURE__ */ Object.freeze({ source: glsl.cellular2x2x2, is3D: true, defaultJitter: 0.8 }),
});

/**
 * Output mappings, each the name of its GLSL function in glsl/program/outputs.glsl.
 * @type {Readonly<Record<CellularOutput, string>>}
 */
export const outputs = /* @__PURE__ */ Object.freeze({
  F1: 'cellularOutputF1',
  F2: 'cellularOutputF2',
  'F2-F1': 'cellularOutputF2MinusF1',
  'F1*F2': 'cellularOutputF1TimesF2',
});
