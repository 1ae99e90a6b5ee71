// Assembles the complete GLSL ES 3.00 sources of the helpers' programs: the function's
// snippet, the output mapping and result packing written from src/results.js, and the
// program templates of glsl/program/. The snippets come from the caller (`snippets`, by
// name), so that a bundle holds only those it passes; the root module passes them all.
import { CellularError, checkChoice, checkNumber, checkPositive } from '../checks.js';
import { programTemplates } from '../generated/program.js';
import { catalogue, metrics, fractals, drawnFunction, takesIntSeed } from '../catalogue.js';
import { checkFeatures, checkParameters, seedRangeOf } from './parameters.js';
import { results, outputs, glslFloat } from '../results.js';
import { defaults, limits } from '../limits.js';
import { ramps } from '../ramps.js';

/** The first lines of every program the helpers build. */
export const HEADER = '#version 300 es\nprecision highp float;\nprecision highp int;\n';

/** The full-screen triangle's vertex shader. */
export const vertexSource = HEADER + programTemplates['fullscreen.vert'];

/**
 * @typedef {object} ProgramFeatures
 * @property {boolean} [configurable=false] draw the variant's configurable counterpart
 *   (period and seed as uniforms, the metric at compile time)
 * @property {import('../catalogue.js').CellularMetric} [metric='euclidean']
 * @property {number} [minkowski=3] the Minkowski metric's exponent p (limits.minkowski), with metric 'minkowski' only
 * @property {import('../catalogue.js').CellularFractal | null} [fractal=null]
 * @property {Readonly<Record<string, string>>} [snippets] the GLSL snippets by name, at least
 *   those the program calls (`snippetsNeeded`); the root module's helpers pass every one
 */

/** Where a program finds the per-draw parameters: the uniforms of glsl/program/parameters.glsl. */
const UNIFORMS = { period: 'u_period', periodW: 'u_periodW', seed: 'u_seed', intSeed: 'u_intSeed', smoothness: 'u_smoothness', octaves: 'u_octaves', lacunarity: 'u_lacunarity', gain: 'u_gain' };


/**
 * The names of the snippets a program calls: the function (or its configurable counterpart)
 * and the fractal sum.
 * @param {import('../catalogue.js').CellularFunction} variant
 * @param {ProgramFeatures} [features]
 * @returns {string[]}
 */
export function snippetsNeeded(variant, { configurable = false, fractal = null } = {}) {
  return [drawnFunction(variant, configurable), ...(fractal ? [fractals[fractal].name] : [])];
}

/**
 * Throws unless `snippets` holds the GLSL of every snippet the program calls. Makes no GL call.
 * @param {string} variant
 * @param {ProgramFeatures} features
 */
export function checkSnippets(variant, features) {
  checkChoice(variant, catalogue, 'variant');
  checkFeatures(variant, features);
  const { snippets } = features;
  if (snippets === null || typeof snippets !== 'object') {
    throw new CellularError(
      `snippets must be an object of GLSL snippets by name, got ${String(snippets)}: pass e.g. { ${snippetsNeeded(variant, features).join(', ')} } imported from 'webgl-cellular', or use the helpers of 'webgl-cellular' itself, which hold every snippet`,
    );
  }
  const missing = snippetsNeeded(variant, features).filter((name) => typeof snippets[name] !== 'string');
  if (missing.length > 0) throw new CellularError(`snippets lacks ${missing.join(' and ')}, which this program calls; import ${missing.length > 1 ? 'them' : 'it'} from 'webgl-cellular'`);
}

/**
 * The function's source (under its metric) and the defines CELLULAR_FUNCTION(P, jitter),
 * CELLULAR_3D or CELLULAR_4D and CELLULAR_CELLS (the sampler's integer-cell entry point,
 * CELLULAR_CELL_FUNCTION). `values` holds the GLSL of the period (a vec3), the seeds and the
 * smoothness.
 */
function functionLines(variant, { configurable = false, metric = defaults.metric, minkowski = defaults.minkowski, cells = false, snippets }, values) {
  const name = drawnFunction(variant, configurable);
  const { dimension, role } = catalogue[name];
  const lines = [HEADER];
  if (role === 'configurable') {
    const period = dimension === 4 ? `vec4(${values.period}, ${values.periodW})` : dimension === 3 ? values.period : `${values.period}.xy`;
    if (metric === 'minkowski') lines.push(`#define CELLULAR_MINKOWSKI_EXPONENT ${floatLiteral(Math.fround(minkowski))}`);
    // The function's own argument (smoothness) comes after period and seed, before jitter.
    const own = catalogue[name].parameter ? `${values[catalogue[name].parameter]}, ` : '';
    lines.push(`#define CELLULAR_METRIC ${metrics[metric]}`, snippets[name], `#define CELLULAR_FUNCTION(P, jitter) ${name}(P, ${period}, ${values.seed}, ${own}jitter)`);
  } else if (takesIntSeed(name)) {
    // The seed follows jitter in both entry points, (P, jitter) and (cell, fraction, jitter).
    lines.push(snippets[name], `#define CELLULAR_FUNCTION(P, jitter) ${name}(P, jitter, ${values.intSeed})`, `#define CELLULAR_CELL_FUNCTION(cell, f, jitter) ${name}(cell, f, jitter, ${values.intSeed})`);
  } else if (catalogue[name].parameter) {
    lines.push(snippets[name], `#define CELLULAR_FUNCTION(P, jitter) ${name}(P, ${values[catalogue[name].parameter]}, jitter)`);
  } else {
    lines.push(snippets[name], `#define CELLULAR_FUNCTION ${name}`, `#define CELLULAR_CELL_FUNCTION ${name}`);
  }
  if (dimension === 3) lines.push('#define CELLULAR_3D');
  if (dimension === 4) lines.push('#define CELLULAR_4D');
  if (cells) lines.push('#define CELLULAR_CELLS');
  return lines;
}

/**
 * The GLSL functions of the output mappings, one overload per result type in `types` for
 * each mapping that reads it (cellularShade once, where a mapping needs it).
 * @param {readonly import('../results.js').CellularResultType[]} types
 * @returns {string}
 */
export function outputSource(types) {
  const lines = types.some((type) => results[type].outputs.includes('shaded')) ? [programTemplates['shade.glsl']] : [];
  for (const type of types) {
    for (const name of results[type].outputs) {
      const { glslName, reads, glsl } = outputs[name];
      lines.push(`float ${glslName}(${type} r) { return ${glsl(...reads.map((f) => glslFloat(type, f)))}; }`);
    }
  }
  return lines.join('\n');
}

/** cellularPart(result, part): floats 4·part to 4·part + 3 of the result's layout, padded with 0. */
function packingLines(type) {
  const floats = results[type].floats.map((f) => glslFloat(type, f));
  const padded = [...floats, ...Array((4 - (floats.length % 4)) % 4).fill('0.0')];
  const parts = [];
  for (let part = 0; part < padded.length / 4; part++) parts.push(`  if (part == ${part}) return vec4(${padded.slice(4 * part, 4 * part + 4).join(', ')});`);
  return [`vec4 cellularPart(${type} r, int part) {`, ...parts, '  return vec4(0.0);', '}'];
}

/** CELLULAR_VALUE(P, jitter): the output mapping of the function, or a fractal sum of it. */
function valueLines(variant, output, { fractal = null, snippets }, values) {
  const { returns, dimension } = catalogue[variant];
  const basis = `${outputs[output].glslName}(CELLULAR_FUNCTION(P, jitter))`;
  const lines = [outputSource([returns])];
  if (!fractal) return [...lines, `#define CELLULAR_VALUE(P, jitter) ${basis}`];
  const { name } = fractals[fractal];
  return [
    ...lines,
    `#define CELLULAR_FRACTAL_${dimension}D(P, jitter) ${basis}`,
    snippets[name],
    `#define CELLULAR_VALUE(P, jitter) ${name}(P, jitter, ${values.octaves}, ${values.lacunarity}, ${values.gain})`,
  ];
}

/** The colour stage through `ramp`; its contrast and invert come from `tone` (GLSL defines). */
function colorStage(ramp, tone) {
  return [programTemplates['tone.glsl'], programTemplates[`ramp-${ramp}.glsl`], `#define CELLULAR_RAMP ${ramps[ramp]}`, ...tone, programTemplates['color.glsl']];
}

/** A program's name: the variant, what was added to it, and what it is for. */
function programName(variant, { configurable = false, metric = defaults.metric, minkowski = defaults.minkowski, fractal = null }, ...what) {
  const named = metric === 'minkowski' ? `minkowski p=${minkowski}` : metric;
  return [variant, configurable ? `configurable ${named}` : null, fractal, ...what].filter(Boolean).join(' ');
}

/**
 * Sources of the program that draws `variant` through the output mapping `output`: the
 * value as grey, or, with `ramp`, through contrast, invert and that colour ramp.
 * @param {import('../catalogue.js').CellularFunction} variant
 * @param {import('../results.js').CellularOutput} output
 * @param {import('../ramps.js').CellularRamp | null} [ramp=null]
 * @param {ProgramFeatures} [features]
 * @returns {{ name: string, vertex: string, fragment: string }}
 */
export function renderProgramSources(variant, output, ramp = null, features = {}) {
  checkSnippets(variant, features);
  checkOutput(variant, output);
  if (ramp !== null) checkChoice(ramp, ramps, 'ramp');
  const fragment = [
    ...functionLines(variant, features, UNIFORMS),
    programTemplates['parameters.glsl'],
    ...valueLines(variant, output, features, UNIFORMS),
    ...(ramp ? colorStage(ramp, [programTemplates['tone-uniforms.glsl']]) : []),
    programTemplates['render.frag'],
  ].join('\n');
  return { name: programName(variant, features, output, ramp), vertex: vertexSource, fragment };
}

/** Throws unless `output` is a mapping that can read `variant`'s result. */
function checkOutput(variant, output) {
  checkChoice(output, outputs, 'output');
  const { returns } = catalogue[variant];
  if (!results[returns].outputs.includes(output)) {
    throw new CellularError(`output "${output}" cannot show ${variant} (it returns ${returns}); use one of ${results[returns].outputs.join(', ')}`);
  }
}

/**
 * The shortest GLSL float literal that reads back as the float32 `Math.fround(x)`.
 * @param {number} x
 * @returns {string}
 */
export function floatLiteral(x) {
  const target = Math.fround(x);
  if (!Number.isFinite(target)) throw new CellularError(`a GLSL literal must be a finite float32, got ${x}`);
  let digits = 1;
  while (Math.fround(Number(target.toPrecision(digits))) !== target) digits++;
  const text = String(Number(target.toPrecision(digits)));
  return /[.e]/.test(text) ? text : `${text}.0`;
}

/**
 * @typedef {{ variant: import('../catalogue.js').CellularFunction, output: import('../results.js').CellularOutput,
 *   ramp: import('../ramps.js').CellularRamp, scale: number, offset: [number, number], jitter: number, z: number, w?: number,
 *   contrast: number, invert: boolean, period?: [number, number] | [number, number, number], seed?: number, smoothness?: number, octaves?: number, lacunarity?: number,
 *   gain?: number } & ProgramFeatures} ViewSettings
 */

/** The checked view as GLSL: function, output, colour stage and the view's #defines, without a version line. */
function viewLines(view) {
  const { variant, output, ramp, scale, offset, jitter, z, w = 0, contrast, invert } = view;
  checkSnippets(variant, view);
  checkOutput(variant, output);
  checkChoice(ramp, ramps, 'ramp');
  checkPositive(scale, 'scale');
  if (!Array.isArray(offset) || offset.length !== 2) throw new CellularError(`offset must be [x, y], got ${JSON.stringify(offset)}`);
  offset.forEach((o, axis) => checkNumber(o, `offset[${axis}]`));
  checkNumber(jitter, 'jitter', limits.jitter.min, limits.jitter.max);
  checkNumber(z, 'z');
  checkNumber(w, 'w');
  checkNumber(contrast, 'contrast', 0);
  if (typeof invert !== 'boolean') throw new CellularError(`invert must be true or false, got ${JSON.stringify(invert)}`);
  // The per-draw parameters, checked and defaulted as the renderer does (a 2D view may pass a z period).
  const { dimension } = catalogue[drawnFunction(variant, view.configurable ?? false)];
  const given = ['period', 'seed', 'smoothness', 'octaves', 'lacunarity', 'gain'].filter((key) => view[key] !== undefined);
  const seedRange = seedRangeOf(variant, view.configurable ?? false);
  const values = checkParameters(Object.fromEntries(given.map((key) => [key, key === 'period' && Array.isArray(view.period) ? view.period.slice(0, dimension) : view[key]])), dimension, seedRange);
  const constants = {
    period: `vec3(${values.period.map(floatLiteral).join(', ')})`,
    periodW: floatLiteral(values.periodW),
    seed: floatLiteral(values.seed),
    intSeed: String(values.seed),
    smoothness: floatLiteral(values.smoothness),
    octaves: String(values.octaves),
    lacunarity: floatLiteral(values.lacunarity),
    gain: floatLiteral(values.gain),
  };
  return [
    ...functionLines(variant, view, constants).filter((line) => line !== HEADER),
    ...valueLines(variant, output, view, constants),
    ...colorStage(ramp, [`#define CELLULAR_CONTRAST ${floatLiteral(contrast)}`, `#define CELLULAR_INVERT ${invert}`]),
    `#define CELLULAR_SCALE ${floatLiteral(scale)}`,
    `#define CELLULAR_OFFSET vec2(${floatLiteral(offset[0])}, ${floatLiteral(offset[1])})`,
    `#define CELLULAR_JITTER ${floatLiteral(jitter)}`,
    `#define CELLULAR_Z ${floatLiteral(z)}`,
    `#define CELLULAR_W ${floatLiteral(w)}`,
  ];
}

/**
 * A stand-alone GLSL ES 3.00 fragment shader for one view, the view's numbers written in as
 * constants: draw it with a full-screen triangle on a target of the same size in pixels.
 * The configurable counterpart, metric and fractal sum are optional, as in the renderer.
 * @param {ViewSettings} view
 * @returns {string}
 */
export function viewSnippetSource(view) {
  return [HEADER, ...viewLines(view), programTemplates['snippet.frag']].join('\n');
}

/**
 * The same view as a Shadertoy "Image" shader: `mainImage(out vec4 fragColor, in vec2 fragCoord)`,
 * no version or precision line (Shadertoy adds them). With `width`, the pixel width the view
 * was drawn at, the image spans the same noise width at any iResolution; without it, `scale`
 * noise units per pixel. A 3D function moves in z by `speed` units per second of iTime.
 * Like viewSnippetSource, it reads the keys it knows, so the playground's settings pass as they are.
 * @param {ViewSettings & { width?: number, speed?: number }} view
 * @returns {string}
 */
export function shadertoySource(view) {
  if (view === null || typeof view !== 'object') throw new CellularError(`shadertoySource takes a view object, got ${String(view)}`);
  const { width, speed = 0, ...settings } = view;
  if (width !== undefined) checkPositive(width, 'width');
  checkNumber(speed, 'speed');
  const lines = viewLines(settings);
  return [
    ...lines,
    ...(width === undefined ? [] : [`#define CELLULAR_WIDTH ${floatLiteral(Math.fround(width * settings.scale))}`]),
    `#define CELLULAR_SPEED ${floatLiteral(speed)}`,
    programTemplates['shadertoy.frag'],
  ].join('\n');
}

/**
 * Sources of the program that evaluates `variant` at points read from a texture.
 * @param {import('../catalogue.js').CellularFunction} variant
 * @param {{ cells?: boolean } & Omit<ProgramFeatures, 'fractal'>} [options] cells: read int
 *   cells from a second texture and call the integer-hash entry point (cell, fraction)
 * @returns {{ name: string, vertex: string, fragment: string }}
 */
export function sampleProgramSources(variant, options = {}) {
  checkSnippets(variant, options);
  const { returns } = catalogue[variant];
  const fragment = [...functionLines(variant, options, UNIFORMS), programTemplates['parameters.glsl'], ...packingLines(returns), programTemplates['sample.frag']].join('\n');
  return { name: programName(variant, options, options.cells ? 'cell sampler' : 'sampler'), vertex: vertexSource, fragment };
}
