// The catalogue the WebGL2 helpers choose from: each function's GLSL, its dimension,
// default jitter and result type, what each result type holds, and the output mappings a
// view can show.
import * as glsl from './generated/glsl.js';

/** @typedef {'cellular2D' | 'cellular2x2' | 'cellular3D' | 'cellular2x2x2' | 'cellular2DCell' | 'cellular3DCell' | 'cellular2DEdge' | 'cellular3DEdge' | 'cellular2DGrad' | 'cellular3DGrad'
 *   | 'cellular2x2Exact' | 'cellular2x2x2Exact'
 *   | 'cellular2DInt' | 'cellular2x2Int' | 'cellular3DInt' | 'cellular2x2x2Int' | 'cellular2x2ExactInt' | 'cellular2x2x2ExactInt'
 *   | 'cellularSlice2D'} CellularVariant */
/** @typedef {'F1' | 'F2' | 'F2-F1' | 'F1*F2' | 'value' | 'cell value' | 'shaded'} CellularOutput */

/**
 * @typedef {object} CellularVariantInfo
 * @property {string} source the self-contained GLSL snippet
 * @property {boolean} is3D whether the function takes a vec3
 * @property {number} defaultJitter the jitter of the one-argument overload
 * @property {string} returns the GLSL type of its result, a key of `results`
 * @property {boolean} [integerHash] hashes integer cells, needs WebGL2, and also takes a cell and a fraction
 * @property {{ name: string, source: string }} [configurable] the counterpart that takes a period, a seed and a metric
 */

/**
 * Freezes a table and each entry. Called as pure, so a bundle that never reads the table drops it.
 * @template T
 * @param {T} table
 * @returns {Readonly<T>}
 */
function freezeTable(table) {
  for (const entry of Object.values(table)) {
    if (entry.configurable) Object.freeze(entry.configurable);
    Object.freeze(entry);
  }
  return Object.freeze(table);
}

/**
 * Every cellular function: its GLSL source, whether it takes a vec3, its default jitter,
 * `returns`, the GLSL type of its result (a key of `results`), and (integerHash) whether it
 * hashes integer cells, needs WebGL2, and also takes a cell and a fraction, and where there
 * is one, its configurable counterpart (period, seed and metric) as `configurable: { name, source }`.
 * A bundle that never reads this table leaves out the snippets it names.
 * @type {Readonly<Record<CellularVariant, Readonly<CellularVariantInfo>>>}
 */
export const variants = /* @__PURE__ */ freezeTable({
  cellular2D: {
    source: glsl.cellular2D,
    is3D: false,
    defaultJitter: 1,
    returns: 'vec2',
    configurable: { name: 'cellularPeriodic2D', source: glsl.cellularPeriodic2D },
  },
  cellular2x2: { source: glsl.cellular2x2, is3D: false, defaultJitter: 0.8, returns: 'vec2' },
  cellular3D: {
    source: glsl.cellular3D,
    is3D: true,
    defaultJitter: 1,
    returns: 'vec2',
    configurable: { name: 'cellularPeriodic3D', source: glsl.cellularPeriodic3D },
  },
  cellular2x2x2: { source: glsl.cellular2x2x2, is3D: true, defaultJitter: 0.8, returns: 'vec2' },
  cellular2DCell: { source: glsl.cellular2DCell, is3D: false, defaultJitter: 1, returns: 'cellularCell2D' },
  cellular3DCell: { source: glsl.cellular3DCell, is3D: true, defaultJitter: 1, returns: 'cellularCell3D' },
  cellular2DEdge: { source: glsl.cellular2DEdge, is3D: false, defaultJitter: 1, returns: 'float' },
  cellular3DEdge: { source: glsl.cellular3DEdge, is3D: true, defaultJitter: 1, returns: 'float' },
  cellular2DGrad: { source: glsl.cellular2DGrad, is3D: false, defaultJitter: 1, returns: 'cellularGrad2D' },
  cellular3DGrad: { source: glsl.cellular3DGrad, is3D: true, defaultJitter: 1, returns: 'cellularGrad3D' },
  // The largest jitters at which these 2x2 and 2x2x2 searches still find the exact F1.
  cellular2x2Exact: { source: glsl.cellular2x2Exact, is3D: false, defaultJitter: 7 / 12, returns: 'vec2' },
  cellular2x2x2Exact: { source: glsl.cellular2x2x2Exact, is3D: true, defaultJitter: 42 / 107, returns: 'vec2' },
  // The integer-hash family (WebGL2 only): pcg3d of the int cell index, no 289-cell period;
  // each also takes (ivecN cell, vecN fraction).
  cellular2DInt: { source: glsl.cellular2DInt, is3D: false, defaultJitter: 1, returns: 'vec2', integerHash: true },
  cellular2x2Int: { source: glsl.cellular2x2Int, is3D: false, defaultJitter: 0.8, returns: 'vec2', integerHash: true },
  cellular3DInt: { source: glsl.cellular3DInt, is3D: true, defaultJitter: 1, returns: 'vec2', integerHash: true },
  cellular2x2x2Int: { source: glsl.cellular2x2x2Int, is3D: true, defaultJitter: 0.8, returns: 'vec2', integerHash: true },
  cellular2x2ExactInt: { source: glsl.cellular2x2ExactInt, is3D: false, defaultJitter: 7 / 12, returns: 'vec2', integerHash: true },
  cellular2x2x2ExactInt: { source: glsl.cellular2x2x2ExactInt, is3D: true, defaultJitter: 42 / 107, returns: 'vec2', integerHash: true },
  cellularSlice2D: { source: glsl.cellularSlice2D, is3D: false, defaultJitter: 1, returns: 'vec2' },
});

/** @typedef {'euclidean' | 'manhattan' | 'chebyshev'} CellularMetric */

/** Metrics of the configurable functions: the value CELLULAR_METRIC is defined to. */
export const metrics = Object.freeze({
  euclidean: 'CELLULAR_EUCLIDEAN',
  manhattan: 'CELLULAR_MANHATTAN',
  chebyshev: 'CELLULAR_CHEBYSHEV',
});

/** @typedef {'fbm' | 'ridged'} CellularFractal */

/** Fractal sums over any function and output: the GLSL function and its source. */
export const fractals = /* @__PURE__ */ freezeTable({
  fbm: { name: 'cellularFbm', source: glsl.cellularFbm },
  ridged: { name: 'cellularRidged', source: glsl.cellularRidged },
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
  value: 'cellularOutputValue',
  'cell value': 'cellularOutputCellValue',
  shaded: 'cellularOutputShaded',
});

/** @type {CellularOutput[]} */
const DISTANCES = ['F1', 'F2', 'F2-F1', 'F1*F2'];

/**
 * @typedef {object} CellularResultInfo
 * @property {readonly string[]} floats the names of the floats the sampler gives per point, in order
 * @property {readonly CellularOutput[]} outputs the output mappings that can read this result
 */

/**
 * @param {string[]} floats
 * @param {CellularOutput[]} outputNames
 * @returns {Readonly<CellularResultInfo>}
 */
const freeze = (floats, outputNames) => Object.freeze({ floats: Object.freeze(floats), outputs: Object.freeze(outputNames) });

/**
 * Each result type a function can return: `floats`, the names of the floats the sampler
 * gives per point, in order (glsl/program/sample.frag packs them); `outputs`, the output
 * mappings that have an overload for it.
 * @type {Readonly<Record<string, Readonly<CellularResultInfo>>>}
 */
export const results = Object.freeze({
  float: freeze(['value'], ['value']),
  vec2: freeze(['F1', 'F2'], DISTANCES),
  cellularCell2D: freeze(['F1', 'F2', 'nearest.x', 'nearest.y', 'second.x', 'second.y', 'value.x', 'value.y'], [...DISTANCES, 'cell value']),
  cellularCell3D: freeze(
    ['F1', 'F2', 'nearest.x', 'nearest.y', 'nearest.z', 'second.x', 'second.y', 'second.z', 'value.x', 'value.y'],
    [...DISTANCES, 'cell value'],
  ),
  cellularGrad2D: freeze(['F1', 'F2', 'gradF1.x', 'gradF1.y', 'gradF2.x', 'gradF2.y'], [...DISTANCES, 'shaded']),
  cellularGrad3D: freeze(['F1', 'F2', 'gradF1.x', 'gradF1.y', 'gradF1.z', 'gradF2.x', 'gradF2.y', 'gradF2.z'], [...DISTANCES, 'shaded']),
});

/**
 * The output mappings that can show `variant`'s result, the first being its natural one.
 * @param {CellularVariant} variant
 * @returns {readonly CellularOutput[]}
 */
export const outputsOf = (variant) => results[variants[variant].returns].outputs;
