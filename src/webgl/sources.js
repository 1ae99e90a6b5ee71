// Assembles the complete GLSL ES 3.00 sources of the helpers' programs from glsl/.
import { programTemplates } from '../generated/glsl.js';
import { variants, outputs } from '../variants.js';
import { ramps } from '../ramps.js';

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

const valueDefine = (variant, output) => `#define CELLULAR_VALUE(P, jitter) ${outputs[output]}(${variant}(P, jitter))`;

/** The colour stage through `ramp`; its contrast and invert come from `tone` (GLSL defines). */
function colorStage(ramp, tone) {
  return [programTemplates['tone.glsl'], programTemplates[`ramp-${ramp}.glsl`], `#define CELLULAR_RAMP ${ramps[ramp]}`, ...tone, programTemplates['color.glsl']];
}

/**
 * Sources of the program that draws `variant` through the output mapping `output`: the
 * value as grey, or, with `ramp`, through contrast, invert and that colour ramp.
 * @param {import('../variants.js').CellularVariant} variant
 * @param {import('../variants.js').CellularOutput} output
 * @param {import('../ramps.js').CellularRamp | null} [ramp=null]
 */
export function renderProgramSources(variant, output, ramp = null) {
  const fragment = [
    HEADER + variants[variant].source,
    programTemplates['outputs.glsl'],
    ...defines(variant),
    valueDefine(variant, output),
    ...(ramp ? colorStage(ramp, [programTemplates['tone-uniforms.glsl']]) : []),
    programTemplates['render.frag'],
  ].join('\n');
  return { name: ramp ? `${variant} ${output} ${ramp}` : `${variant} ${output}`, vertex: vertexSource, fragment };
}

/** The shortest GLSL float literal that reads back as the float32 `Math.fround(x)`. */
function floatLiteral(x) {
  const target = Math.fround(x);
  let digits = 1;
  while (Math.fround(Number(target.toPrecision(digits))) !== target) digits++;
  const text = String(Number(target.toPrecision(digits)));
  return /[.e]/.test(text) ? text : `${text}.0`;
}

/**
 * A stand-alone GLSL ES 3.00 fragment shader for one view, the view's numbers written in as
 * constants: draw it with a full-screen triangle on a target of the same size in pixels.
 * @param {{ variant: import('../variants.js').CellularVariant, output: import('../variants.js').CellularOutput,
 *   ramp: import('../ramps.js').CellularRamp, scale: number, offset: [number, number], jitter: number, z: number,
 *   contrast: number, invert: boolean }} view
 * @returns {string}
 */
export function viewSnippetSource({ variant, output, ramp, scale, offset, jitter, z, contrast, invert }) {
  return [
    HEADER + variants[variant].source,
    programTemplates['outputs.glsl'],
    ...colorStage(ramp, [`#define CELLULAR_CONTRAST ${floatLiteral(contrast)}`, `#define CELLULAR_INVERT ${invert}`]),
    ...(variants[variant].is3D ? ['#define CELLULAR_3D'] : []),
    valueDefine(variant, output),
    `#define CELLULAR_SCALE ${floatLiteral(scale)}`,
    `#define CELLULAR_OFFSET vec2(${floatLiteral(offset[0])}, ${floatLiteral(offset[1])})`,
    `#define CELLULAR_JITTER ${floatLiteral(jitter)}`,
    `#define CELLULAR_Z ${floatLiteral(z)}`,
    programTemplates['snippet.frag'],
  ].join('\n');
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
