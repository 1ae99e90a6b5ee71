// The catalogue the WebGL2 helpers choose from: each function's GLSL, its dimension and
// default jitter, and the output mappings a view can show.
import * as glsl from './generated/glsl.js';

/** @typedef {'cellular2D' | 'cellular2x2' | 'cellular3D' | 'cellular2x2x2' | 'cellular2x2Exact' | 'cellular2x2x2Exact'
 *   | 'cellular2DInt' | 'cellular2x2Int' | 'cellular3DInt' | 'cellular2x2x2Int' | 'cellular2x2ExactInt' | 'cellular2x2x2ExactInt'} CellularVariant */
/** @typedef {'F1' | 'F2' | 'F2-F1' | 'F1*F2'} CellularOutput */

/**
 * Every cellular function: its GLSL source, whether it takes a vec3, its default jitter, and
 * (integerHash) whether it hashes integer cells, needs WebGL2, and takes a cell and a fraction.
 */
export const variants = Object.freeze({
  cellular2D: Object.freeze({ source: glsl.cellular2D, is3D: false, defaultJitter: 1 }),
  cellular2x2: Object.freeze({ source: glsl.cellular2x2, is3D: false, defaultJitter: 0.8 }),
  cellular3D: Object.freeze({ source: glsl.cellular3D, is3D: true, defaultJitter: 1 }),
  cellular2x2x2: Object.freeze({ source: glsl.cellular2x2x2, is3D: true, defaultJitter: 0.8 }),
  // The largest jitters at which these 2x2 and 2x2x2 searches still find the exact F1.
  cellular2x2Exact: Object.freeze({ source: glsl.cellular2x2Exact, is3D: false, defaultJitter: 7 / 12 }),
  cellular2x2x2Exact: Object.freeze({ source: glsl.cellular2x2x2Exact, is3D: true, defaultJitter: 42 / 107 }),
  // The integer-hash family (WebGL2 only): pcg3d of the int cell index, no 289-cell period;
  // each also takes (ivecN cell, vecN fraction).
  cellular2DInt: Object.freeze({ source: glsl.cellular2DInt, is3D: false, defaultJitter: 1, integerHash: true }),
  cellular2x2Int: Object.freeze({ source: glsl.cellular2x2Int, is3D: false, defaultJitter: 0.8, integerHash: true }),
  cellular3DInt: Object.freeze({ source: glsl.cellular3DInt, is3D: true, defaultJitter: 1, integerHash: true }),
  cellular2x2x2Int: Object.freeze({ source: glsl.cellular2x2x2Int, is3D: true, defaultJitter: 0.8, integerHash: true }),
  cellular2x2ExactInt: Object.freeze({ source: glsl.cellular2x2ExactInt, is3D: false, defaultJitter: 7 / 12, integerHash: true }),
  cellular2x2x2ExactInt: Object.freeze({ source: glsl.cellular2x2x2ExactInt, is3D: true, defaultJitter: 42 / 107, integerHash: true }),
});

/** Output mappings, each the name of its GLSL function in glsl/program/outputs.glsl. */
export const outputs = Object.freeze({
  F1: 'cellularOutputF1',
  F2: 'cellularOutputF2',
  'F2-F1': 'cellularOutputF2MinusF1',
  'F1*F2': 'cellularOutputF1TimesF2',
});
