// webgl-cellular/webgl: the WebGL2 helpers without the snippets. Each takes `snippets`, the
// GLSL of the functions it draws by name, so a bundle holds only what it passes:
//   import { cellular2D } from 'webgl-cellular';
//   createCellularRenderer(gl, { variant: 'cellular2D', snippets: { cellular2D } });
// The root module's helpers are these with every snippet passed.
export { createCellularRenderer } from './renderer.js';
export { createCellularSampler } from './sampler.js';
export { renderProgramSources, sampleProgramSources, viewSnippetSource, shadertoySource, snippetsNeeded } from './sources.js';
export { createFloatTarget } from './float-target.js';
export { createProgramFromSources } from './program.js';
