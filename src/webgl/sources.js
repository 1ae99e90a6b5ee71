// Assembles the complete GLSL ES 3.00 sources of the helpers' programs from glsl/.
import { programTemplates } from '../generated/glsl.js';
import { variants, outputs, metrics, fractals } from '../variants.js';
import { ramps } from '../ramps.js';
import { FRACTAL_DEFAULTS } from '../cpu/fractal.js';

export const HEADER = '#version 300 es\nprecision highp float;\nprecision highp int;\n';

/** The full-screen triangle's vertex shader. */
export const vertexSource = HEADER + programTemplates['fullscreen.vert'];

/**
 * @typedef {object} ProgramFeatures
 * @property {boolean} [configurable=false] draw the variant's configurable counterpart
 *   (period and seed as uniforms, the metric at compile time)
 * @property {import('../variants.js').CellularMetric} [metric='euclidean']
 * @property {import('../variants.js').CellularFractal | null} [fractal=null]
 */

/** Where a program finds the per-draw parameters: the uniforms of glsl/program/parameters.glsl. */
const UNIFORMS = { period: 'u_period', seed: 'u_seed', octaves: 'u_octaves', lacunarity: 'u_lacunarity', gain: 'u_gain' };

/**
 * The function's source (under its metric) and the defines CELLULAR_FUNCTION(P, jitter),
 * CELLULAR_3D and CELLULAR_CELLS (the sampler's integer-cell entry point). `values` holds the
 * GLSL of the period (a vec3) and the seed.
 */
function functionLines(variant, { configurable = false, metric = 'euclidean', cells = false }, values) {
  const { source, is3D, configurable: counterpart } = variants[variant];
  const dimension = [...(is3D ? ['#define CELLULAR_3D'] : []), ...(cells ? ['#define CELLULAR_CELLS'] : [])];
  if (!configurable) return [HEADER + source, `#define CELLULAR_FUNCTION ${variant}`, ...dimension];
  const period = is3D ? values.period : `${values.period}.xy`;
  return [
    `${HEADER}#define CELLULAR_METRIC ${metrics[metric]}\n${counterpart.source}`,
    `#define CELLULAR_FUNCTION(P, jitter) ${counterpart.name}(P, ${period}, ${values.seed}, jitter)`,
    ...dimension,
  ];
}

/** CELLULAR_VALUE(P, jitter): the output mapping of the function, or a fractal sum of it. */
function valueLines(variant, output, fractal, values) {
  const basis = `${outputs[output]}(CELLULAR_FUNCTION(P, jitter))`;
  if (!fractal) return [`#define CELLULAR_VALUE(P, jitter) ${basis}`];
  return [
    `#define CELLULAR_FRACTAL_${variants[variant].is3D ? 3 : 2}D(P, jitter) ${basis}`,
    fractals[fractal].source,
    `#define CELLULAR_VALUE(P, jitter) ${fractals[fractal].name}(P, jitter, ${values.octaves}, ${values.lacunarity}, ${values.gain})`,
  ];
}

/** The colour stage through `ramp`; its contrast and invert come from `tone` (GLSL defines). */
function colorStage(ramp, tone) {
  return [programTemplates['tone.glsl'], programTemplates[`ramp-${ramp}.glsl`], `#define CELLULAR_RAMP ${ramps[ramp]}`, ...tone, programTemplates['color.glsl']];
}

/** A program's name: the variant, what was added to it, and what it is for. */
function programName(variant, { configurable = false, metric = 'euclidean', fractal = null }, ...what) {
  return [variant, configurable ? `configurable ${metric}` : null, fractal, ...what].filter(Boolean).join(' ');
}

/**
 * Sources of the program that draws `variant` through the output mapping `output`: the
 * value as grey, or, with `ramp`, through contrast, invert and that colour ramp.
 * @param {import('../variants.js').CellularVariant} variant
 * @param {import('../variants.js').CellularOutput} output
 * @param {import('../ramps.js').CellularRamp | null} [ramp=null]
 * @param {ProgramFeatures} [features]
 */
export function renderProgramSources(variant, output, ramp = null, features = {}) {
  const fragment = [
    ...functionLines(variant, features, UNIFORMS),
    programTemplates['parameters.glsl'],
    programTemplates['outputs.glsl'],
    ...valueLines(variant, output, features.fractal, UNIFORMS),
    ...(ramp ? colorStage(ramp, [programTemplates['tone-uniforms.glsl']]) : []),
    programTemplates['render.frag'],
  ].join('\n');
  return { name: programName(variant, features, output, ramp), vertex: vertexSource, fragment };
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
 * The configurable counterpart, metric and fractal sum are optional, as in the renderer.
 * @param {{ variant: import('../variants.js').CellularVariant, output: import('../variants.js').CellularOutput,
 *   ramp: import('../ramps.js').CellularRamp, scale: number, offset: [number, number], jitter: number, z: number,
 *   contrast: number, invert: boolean, period?: number[], seed?: number, octaves?: number, lacunarity?: number,
 *   gain?: number } & ProgramFeatures} view
 * @returns {string}
 */
export function viewSnippetSource(view) {
  const { variant, output, ramp, scale, offset, jitter, z, contrast, invert } = view;
  const { period = [289, 289, 289], seed = 0, octaves = FRACTAL_DEFAULTS.octaves, lacunarity = FRACTAL_DEFAULTS.lacunarity, gain = FRACTAL_DEFAULTS.gain } = view;
  const constants = {
    period: `vec3(${[...period, 289, 289].slice(0, 3).map(floatLiteral).join(', ')})`,
    seed: floatLiteral(seed),
    octaves: String(octaves),
    lacunarity: floatLiteral(lacunarity),
    gain: floatLiteral(gain),
  };
  return [
    ...functionLines(variant, view, constants),
    programTemplates['outputs.glsl'],
    ...valueLines(variant, output, view.fractal, constants),
    ...colorStage(ramp, [`#define CELLULAR_CONTRAST ${floatLiteral(contrast)}`, `#define CELLULAR_INVERT ${invert}`]),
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
 * @param {{ cells?: boolean } & Omit<ProgramFeatures, 'fractal'>} [options] cells: read int
 *   cells from a second texture and call the integer-hash entry point (cell, fraction)
 */
export function sampleProgramSources(variant, options = {}) {
  const fragment = [...functionLines(variant, options, UNIFORMS), programTemplates['parameters.glsl'], programTemplates['sample.frag']].join('\n');
  return { name: programName(variant, options, options.cells ? 'cell sampler' : 'sampler'), vertex: vertexSource, fragment };
}
