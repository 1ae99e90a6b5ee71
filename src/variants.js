// The catalogue the WebGL2 helpers choose from: each function's GLSL, its dimension and
// default jitter, and the output mappings a view can show.
import * as glsl from './generated/glsl.js';

/** @typedef {'cellular2D' | 'cellular2x2' | 'cellular3D' | 'cellular2x2x2' | 'cellularSlice2D'} CellularVariant */
/** @typedef {'F1' | 'F2' | 'F2-F1' | 'F1*F2'} CellularOutput */

/**
 * Every cellular function: its GLSL source, whether it takes a vec3, its default jitter, and
 * where there is one, its configurable counterpart (period, seed and metric) as
 * `configurable: { name, source }`.
 */
export const variants = Object.freeze({
  cellular2D: Object.freeze({
    source: glsl.cellular2D,
    is3D: false,
    defaultJitter: 1,
    configurable: Object.freeze({ name: 'cellularPeriodic2D', source: glsl.cellularPeriodic2D }),
  }),
  cellular2x2: Object.freeze({ source: glsl.cellular2x2, is3D: false, defaultJitter: 0.8 }),
  cellular3D: Object.freeze({
    source: glsl.cellular3D,
    is3D: true,
    defaultJitter: 1,
    configurable: Object.freeze({ name: 'cellularPeriodic3D', source: glsl.cellularPeriodic3D }),
  }),
  cellular2x2x2: Object.freeze({ source: glsl.cellular2x2x2, is3D: true, defaultJitter: 0.8 }),
  cellularSlice2D: Object.freeze({ source: glsl.cellularSlice2D, is3D: false, defaultJitter: 1 }),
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
export const fractals = Object.freeze({
  fbm: Object.freeze({ name: 'cellularFbm', source: glsl.cellularFbm }),
  ridged: Object.freeze({ name: 'cellularRidged', source: glsl.cellularRidged }),
});

/** Output mappings, each the name of its GLSL function in glsl/program/outputs.glsl. */
export const outputs = Object.freeze({
  F1: 'cellularOutputF1',
  F2: 'cellularOutputF2',
  'F2-F1': 'cellularOutputF2MinusF1',
  'F1*F2': 'cellularOutputF1TimesF2',
});
