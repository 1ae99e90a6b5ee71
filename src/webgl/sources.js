// Assembles the complete GLSL ES 3.00 sources of the helpers' programs from glsl/.
import { programTemplates } from '../generated/glsl.js';
import { variants, outputs } from '../variants.js';

const HEADER = '#version 300 es\nprecision highp float;\nprecision highp int;\n';

/** The full-screen triangle's vertex shader. */
export const vertexSource = HEADER + programTemplates['fullscreen.vert'];

function defines(variant, cells = false) {
  return [
    `#define CELLULAR_FUNCTION ${variant}`,
    ...(variants[variant].is3D ? ['#define CELLULAR_3D'] : []),
    ...(cells ? ['#define CELLULAR_CELLS'] : []),
  ];
}

/**
 * Sources of the program that draws `variant` through the output mapping `output`.
 * @param {import('../variants.js').CellularVariant} variant
 * @param {import('../variants.js').CellularOutput} output
 */
export function renderProgramSources(variant, output) {
  const fragment = [
    HEADER + variants[variant].source,
    programTemplates['outputs.glsl'],
    ...defines(variant),
    `#define CELLULAR_VALUE(P, jitter) ${outputs[output]}(${variant}(P, jitter))`,
    programTemplates['render.frag'],
  ].join('\n');
  return { name: `${variant} ${output}`, vertex: vertexSource, fragment };
}

/**
 * Sources of the program that evaluates `variant` at points read from a texture.
 * @param {import('../variants.js').CellularVariant} variant
 * @param {{ cells?: boolean }} [options] cells: read int cells from a second texture and
 *   call the integer-hash entry point (cell, fraction)
 */
export function sampleProgramSources(variant, { cells = false } = {}) {
  const fragment = [HEADER + variants[variant].source, ...defines(variant, cells), programTemplates['sample.frag']].join('\n');
  return { name: `${variant} ${cells ? 'cell sampler' : 'sampler'}`, vertex: vertexSource, fragment };
}
