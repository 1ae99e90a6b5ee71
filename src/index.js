// webgl-cellular: cellular (Worley) noise for WebGL2. The GLSL snippets by name, and the
// helpers that build WebGL2 programs around them. The CPU reference is webgl-cellular/cpu.
export { cellular2D, cellular2x2, cellular3D, cellular2x2x2 } from './generated/glsl.js';
export { cellular2DCell, cellular3DCell, cellular2DEdge, cellular3DEdge, cellular2DGrad, cellular3DGrad } from './generated/glsl.js';
export { cellular2x2Exact, cellular2x2x2Exact } from './generated/glsl.js';
export { cellular2DInt, cellular2x2Int, cellular3DInt, cellular2x2x2Int, cellular2x2ExactInt, cellular2x2x2ExactInt } from './generated/glsl.js';
export { cellular2DBruteForce, cellular3DBruteForce } from './generated/glsl.js';
export { cellularPeriodic2D, cellularPeriodic3D, cellularSlice2D, cellularFbm, cellularRidged } from './generated/glsl.js';
export { variants, outputs, outputsOf, results, metrics, fractals } from './variants.js';
export { CellularError } from './checks.js';
export { createProgramFromSources } from './webgl/program.js';
export { renderProgramSources, sampleProgramSources } from './webgl/sources.js';
export { createFloatTarget } from './webgl/float-target.js';
export { createCellularRenderer } from './webgl/renderer.js';
export { createCellularSampler } from './webgl/sampler.js';
export { ramps } from './ramps.js';
export { viewSnippetSource } from './webgl/sources.js';

/** @typedef {import('./variants.js').CellularVariant} CellularVariant */
/** @typedef {import('./variants.js').CellularOutput} CellularOutput */
/** @typedef {import('./webgl/renderer.js').CellularRenderer} CellularRenderer */
/** @typedef {import('./webgl/renderer.js').RenderParams} RenderParams */
/** @typedef {import('./webgl/sampler.js').CellularSampler} CellularSampler */
/** @typedef {import('./webgl/float-target.js').FloatTarget} FloatTarget */
