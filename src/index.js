// webgl-cellular: cellular (Worley) noise for WebGL2. The GLSL snippet of every catalogue
// function by its GLSL name, the catalogue itself, and the helpers that build WebGL2
// programs around the snippets. The CPU reference is webgl-cellular/cpu.
export * from './generated/glsl.js';
export { catalogue, fractals, metrics, snippetNames, takesCells, pointCount } from './catalogue.js';
export { results, outputs, outputsOf } from './results.js';
export { limits, defaults } from './limits.js';
export { CellularError } from './checks.js';
export { createProgramFromSources } from './webgl/program.js';
export { renderProgramSources, sampleProgramSources, viewSnippetSource } from './webgl/sources.js';
export { createFloatTarget } from './webgl/float-target.js';
export { createCellularRenderer } from './webgl/renderer.js';
export { createCellularSampler } from './webgl/sampler.js';
export { ramps } from './ramps.js';

/** @typedef {import('./catalogue.js').CellularFunction} CellularFunction */
/** @typedef {import('./catalogue.js').CellularFunctionInfo} CellularFunctionInfo */
/** @typedef {import('./catalogue.js').CellularMetric} CellularMetric */
/** @typedef {import('./catalogue.js').CellularFractal} CellularFractal */
/** @typedef {import('./results.js').CellularOutput} CellularOutput */
/** @typedef {import('./webgl/renderer.js').CellularRenderer} CellularRenderer */
/** @typedef {import('./webgl/renderer.js').RenderParams} RenderParams */
/** @typedef {import('./webgl/sampler.js').CellularSampler} CellularSampler */
/** @typedef {import('./webgl/float-target.js').FloatTarget} FloatTarget */
