// Assembles the WGSL of the WebGPU renderer and bake: the function's WGSL twin (each
// helper once, through combineWgsl), the output mapping written from src/results.js, the colour
// stage written from the ramps' stops (src/color.js), and the entry points: a full-screen
// triangle with its fragment stage, and a compute stage that writes a storage texture.
// Both compute P the same way, so a bake equals a render texel for texel.
import { CellularError } from '../checks.js';
import { catalogue, drawnFunction, fractals, metrics, takesIntSeed } from '../catalogue.js';
import { combineWgsl, fractalWgsl } from '../generated/wgsl.js';
import { outputs, results, glslFloat } from '../results.js';
import { rampStops } from '../color.js';
import { floatLiteral } from '../webgl/sources.js';
import { defaults } from '../limits.js';
import { wgslProgramTemplates } from '../generated/wgsl-program.js';

// The templates of wgsl/program/ (view.wgsl, point-2d.wgsl, tone.wgsl, render.wgsl, ...).
const template = (name) => wgslProgramTemplates[name];

/** The uniform buffer's size in bytes (wgsl/program/view.wgsl's CellularView: 19 four-byte words, rounded up to 16 bytes). */
export const VIEW_BYTES = 80;


/** The colour of a value: grey, or ramp(tone(value)) between the ramp's stops as glsl/program/ramp-stops.glsl does. */
function colorSource(ramp) {
  if (ramp === null) return 'fn cellularColor(value: f32) -> vec4f { return vec4f(vec3f(value), 1.0); }';
  const stops = rampStops(ramp);
  const toned = 'cellularTone(value, cellularView.contrast, cellularView.invert != 0u)';
  if (!stops) return `${template('tone.wgsl')}\nfn cellularColor(value: f32) -> vec4f { return vec4f(vec3f(clamp(${toned}, 0.0, 1.0)), 1.0); }`;
  const rows = stops.map((row) => `  vec3f(${row.map(floatLiteral).join(', ')}),`);
  return [
    template('tone.wgsl'),
    `const cellularRampTable = array<vec3f, ${stops.length}>(`,
    ...rows,
    ');',
    'fn cellularColor(value: f32) -> vec4f {',
    `  let x = clamp(${toned}, 0.0, 1.0) * ${floatLiteral(stops.length - 1)};`,
    `  let i = min(i32(x), ${stops.length - 2});`,
    '  return vec4f(mix(cellularRampTable[i], cellularRampTable[i + 1], x - f32(i)), 1.0);',
    '}',
  ].join('\n');
}

/** The WGSL type of a catalogue result type: the vectors by WGSL's names, the structs as they are. */
const wgslType = (type) => ({ float: 'f32', vec2: 'vec2f', vec3: 'vec3f' })[type] ?? type;

/**
 * The call of the drawn function at P: smooth F1 takes the view's smoothness; the configurable
 * counterpart the view's period and seed, and its metric and Minkowski exponent written in; an
 * integer-hash function is called through its Seeded form with the view's int32 seed (0: the
 * unseeded one, bit for bit).
 */
function callOf(variant, { configurable, metric, minkowski = defaults.minkowski }) {
  const drawn = drawnFunction(variant, configurable);
  const { role, parameter, dimension } = catalogue[drawn];
  if (takesIntSeed(drawn)) return `${drawn}Seeded(P, jitter, cellularView.intSeed)`;
  if (role !== 'configurable') return `${drawn}(P, ${parameter ? `cellularView.${parameter}, ` : ''}jitter)`;
  const period = { 2: 'cellularView.period.xy', 3: 'cellularView.period', 4: 'vec4f(cellularView.period, cellularView.periodW)' }[dimension];
  return `${drawn}(P, ${period}, cellularView.seed, ${parameter ? `cellularView.${parameter}, ` : ''}jitter, ${metrics[metric]}, ${floatLiteral(minkowski)})`;
}

/**
 * cellularValue(P, jitter): the output mapping of the function, or a fractal sum of it (the
 * sum's basis is that mapping; the other dimension's basis, which the sum's WGSL declares
 * too, is never called).
 */
function valueSource(variant, output, features) {
  const { returns, dimension } = catalogue[variant];
  const { glsl, reads } = outputs[output];
  // The mappings' expressions are plain arithmetic and member reads, the same text in WGSL.
  const expression = glsl(...reads.map((name) => glslFloat(returns, name)));
  const vec = `vec${dimension}f`;
  const mapping = [
    ...(output === 'shaded' ? [template('shade.wgsl')] : []),
    `fn ${features.fractal ? 'cellularBasis' : 'cellularValue'}(P: ${vec}, jitter: f32) -> f32 {`,
    `  let r: ${wgslType(returns)} = ${callOf(variant, features)};`,
    `  return ${expression};`,
    '}',
  ];
  if (!features.fractal) return mapping.join('\n');
  // A 4D sum is fractal-4d.wgsl's loop; the 2D and 3D sums the public ones.
  const sum = dimension === 4 ? 'cellularFractal4D' : `${fractals[features.fractal].name}${dimension}D`;
  const ridged = dimension === 4 ? `, ${features.fractal === 'ridged'}` : '';
  return [
    ...mapping,
    `fn cellularFractalBasis${dimension}D(P: ${vec}, jitter: f32) -> f32 { return cellularBasis(P, jitter); }`,
    ...[2, 3].filter((other) => other !== dimension).map((other) => `fn cellularFractalBasis${other}D(P: vec${other}f, jitter: f32) -> f32 { return 0.0; }`),
    `fn cellularValue(P: ${vec}, jitter: f32) -> f32 { return ${sum}(P, jitter, cellularView.octaves, cellularView.lacunarity, cellularView.gain${ridged}); }`,
  ].join('\n');
}



/** The workgroup size of the bake's compute stage, per axis. */
export const BAKE_WORKGROUP = 8;

/**
 * The WGSL of one WebGPU program: the render pipeline's two stages, or the compute bake.
 * @param {'render' | 'bake'} stage
 * @param {import('../catalogue.js').CellularFunction} variant
 * @param {import('../results.js').CellularOutput} output
 * @param {import('../ramps.js').CellularRamp | null} ramp
 * @param {{ configurable: boolean, metric: import('../catalogue.js').CellularMetric, minkowski?: number, fractal: string | null }} features checked
 * @returns {{ name: string, code: string }}
 */
export function programWgsl(stage, variant, output, ramp, features) {
  if (!results[catalogue[variant].returns].outputs.includes(output)) throw new CellularError(`output "${output}" cannot show ${variant}`);
  const functionCode = combineWgsl(drawnFunction(variant, features.configurable));
  const code = [
    features.fractal ? fractalWgsl(fractals[features.fractal].name, functionCode) : functionCode,
    ...(features.fractal && catalogue[variant].dimension === 4 ? [template('fractal-4d.wgsl')] : []),
    template('view.wgsl'),
    template(`point-${catalogue[variant].dimension}d.wgsl`),
    valueSource(variant, output, features),
    colorSource(ramp),
    template(stage === 'render' ? 'render.wgsl' : 'bake.wgsl'),
  ].join('\n\n');
  const configurable = features.configurable ? `configurable ${features.metric}${features.metric === 'minkowski' ? ` p ${features.minkowski}` : ''}` : null;
  return { name: [variant, configurable, features.fractal, output, ramp, stage].filter(Boolean).join(' '), code: `${code}\n` };
}

/**
 * A stand-alone WGSL module for one view, its numbers written in as a constant CellularView
 * in place of the uniform buffer: a render pipeline over its entry points cellularVertex and
 * cellularFragment, drawing 3 vertices on a target `height` pixels tall, shows the view.
 * @param {{ variant: import('../catalogue.js').CellularFunction, output: import('../results.js').CellularOutput,
 *   ramp: import('../ramps.js').CellularRamp | null, configurable?: boolean, metric?: import('../catalogue.js').CellularMetric, minkowski?: number,
 *   fractal?: import('../catalogue.js').CellularFractal | null, scale: number, offset: [number, number], jitter: number, z: number, w?: number,
 *   contrast: number, invert: boolean, period?: number[], seed?: number, octaves?: number, lacunarity?: number, gain?: number, smoothness?: number }} view checked by the caller (checkRendererOptions, checkRenderParams)
 * @param {number} height the target's height in pixels
 * @returns {string}
 */
export function viewWgsl(view, height) {
  const { variant, output, ramp, configurable = false, metric = 'euclidean', minkowski = defaults.minkowski, fractal = null } = view;
  const { code } = programWgsl('render', variant, output, ramp, { configurable, metric, minkowski, fractal });
  const { period = [289, 289, 289], seed = 0, octaves = 4, lacunarity = 2, gain = 0.5, smoothness = defaults.smoothness, w = 0 } = view;
  // One seed per view: the integer-hash functions read it as intSeed, the configurable ones as seed.
  const [floatSeed, intSeed] = takesIntSeed(drawnFunction(variant, configurable)) ? [0, seed] : [seed, 0];
  const f = (x) => floatLiteral(x);
  const constant = [
    'const cellularView = CellularView(',
    `  vec2f(${f(view.offset[0])}, ${f(view.offset[1])}), ${f(view.scale)}, ${f(view.jitter)}, ${f(view.z)}, ${f(height)}, ${f(view.contrast)}, ${view.invert ? 1 : 0}u,`,
    `  vec3f(${[0, 1, 2].map((axis) => f(period[axis] ?? 289)).join(', ')}), ${f(floatSeed)}, ${octaves}, ${f(lacunarity)}, ${f(gain)}, ${f(smoothness)}, ${f(w)}, i32(${intSeed}), ${f(period[3] ?? 289)},`,
    ');',
  ].join('\n');
  return code.replace('@group(0) @binding(0) var<uniform> cellularView: CellularView;', constant);
}

/**
 * The uniform buffer's contents for one draw (wgsl/program/view.wgsl's layout).
 * @param {import('../render-params.js').CheckedRenderParams} params
 * @param {number} height the target's height in pixels
 * @returns {ArrayBuffer}
 */
export function viewData({ scale, offset, jitter, z, w, contrast, invert, values }, height) {
  const data = new ArrayBuffer(VIEW_BYTES);
  const floats = new Float32Array(data);
  floats.set([offset[0], offset[1], scale, jitter, z, height, contrast]);
  new Uint32Array(data)[7] = invert ? 1 : 0;
  floats.set([values.period[0], values.period[1], values.period[2], values.seed], 8);
  new Int32Array(data)[12] = values.octaves;
  floats.set([values.lacunarity, values.gain, values.smoothness], 13);
  floats[16] = w;
  // The seed twice: the configurable functions read the float, the integer-hash ones the int32 (any int32 is not a float32).
  new Int32Array(data)[17] = values.seed;
  floats[18] = values.periodW;
  return data;
}
