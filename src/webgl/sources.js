// Assembles the complete GLSL ES 3.00 sources of the helpers' programs from glsl/.
import { programTemplates } from '../generated/glsl.js';
import { variants, outputs, metrics, fractals } from '../variants.js';

const HEADER = '#version 300 es\nprecision highp float;\nprecision highp int;\n';

/** The full-screen triangle's vertex shader. */
export const vertexSource = HEADER + programTemplates['fullscreen.vert'];

/**
 * @typedef {object} ProgramFeatures
 * @property {boolean} [configurable=false] draw the variant's configurable counterpart
 *   (period and seed as uniforms, the metric at compile time)
 * @property {import('../variants.js').CellularMetric} [metric='euclidean']
 * @property {import('../variants.js').CellularFractal | null} [fractal=null]
 */

/** The function's source (with its metric) and the CELLULAR_FUNCTION(P, jitter) lines. */
function functionLines(variant, { configurable = false, metric = 'euclidean' }) {
  const { source, is3D, configurable: counterpart } = variants[variant];
  const dimension = is3D ? ['#define CELLULAR_3D'] : [];
  if (!configurable) {
    return [HEADER + source, programTemplates['parameters.glsl'], `#define CELLULAR_FUNCTION ${variant}`, ...dimension];
  }
  const period = is3D ? 'u_period' : 'u_period.xy';
  return [
    `${HEADER}#define CELLULAR_METRIC ${metrics[metric]}\n${counterpart.source}`,
    programTemplates['parameters.glsl'],
    `#define CELLULAR_FUNCTION(P, jitter) ${counterpart.name}(P, ${period}, u_seed, jitter)`,
    ...dimension,
  ];
}

/** A program's name: the variant and what was added to it. */
function programName(variant, { configurable = false, metric = 'euclidean', fractal = null }, what) {
  const parts = [variant, configurable ? `configurable ${metric}` : null, fractal, what];
  return parts.filter(Boolean).join(' ');
}

/**
 * Sources of the program that draws `variant` through the output mapping `output`.
 * @param {import('../variants.js').CellularVariant} variant
 * @param {import('../variants.js').CellularOutput} output
 * @param {ProgramFeatures} [features]
 */
export function renderProgramSources(variant, output, features = {}) {
  const { fractal = null } = features;
  const value = fractal
    ? [
        `#define CELLULAR_FRACTAL_${variants[variant].is3D ? 3 : 2}D(P, jitter) ${outputs[output]}(CELLULAR_FUNCTION(P, jitter))`,
        fractals[fractal].source,
        `#define CELLULAR_VALUE(P, jitter) ${fractals[fractal].name}(P, jitter, u_octaves, u_lacunarity, u_gain)`,
      ]
    : [`#define CELLULAR_VALUE(P, jitter) ${outputs[output]}(CELLULAR_FUNCTION(P, jitter))`];
  const fragment = [
    ...functionLines(variant, features),
    programTemplates['outputs.glsl'],
    ...value,
    programTemplates['render.frag'],
  ].join('\n');
  return { name: programName(variant, features, output), vertex: vertexSource, fragment };
}

/**
 * Sources of the program that evaluates `variant` at points read from a texture.
 * @param {import('../variants.js').CellularVariant} variant
 * @param {Omit<ProgramFeatures, 'fractal'>} [features]
 */
export function sampleProgramSources(variant, features = {}) {
  const fragment = [...functionLines(variant, features), programTemplates['sample.frag']].join('\n');
  return { name: programName(variant, features, 'sampler'), vertex: vertexSource, fragment };
}
