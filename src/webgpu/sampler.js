// Evaluates a cellular function's WGSL twin in a compute shader at points given as floats,
// bit for bit the same inputs the CPU reference gets: the WebGPU counterpart of
// ../webgl/sampler.js, with the same options and checks, all run before any GPU call.
import { CellularError } from '../checks.js';
import { catalogue, drawnFunction, metrics, takesIntSeed } from '../catalogue.js';
import { glslFloat, results } from '../results.js';
import { checkSample, checkSamplerOptions } from '../sampler-checks.js';
import { combineWgsl } from '../generated/wgsl.js';
import { wgslProgramTemplates } from '../generated/wgsl-program.js';
import { checkFeatures, parameterNames } from '../webgl/parameters.js';
import { floatLiteral } from '../webgl/sources.js';
import { defaults } from '../limits.js';
import { checkGPUDevice } from './checks.js';
import { createComputePipeline } from './device.js';

const WORKGROUP = 64; // @workgroup_size of wgsl/program/sample.wgsl
const PARAMS_BYTES = 48; // CellularSampleParams: vec3f period, jitter, count, seed, rowLength, smoothness, intSeed, periodW, padding to 16 bytes

/**
 * @typedef {object} WebGPUCellularSampler
 * @property {import('../catalogue.js').CellularFunction} variant
 * @property {boolean} cells whether sample() takes integer cells and fractions
 * @property {(points: Float32Array, options?: { jitter?: number, cells?: Int32Array, period?: [number, number] | [number, number, number] | [number, number, number, number], seed?: number, smoothness?: number }) => Promise<Float32Array>} sample
 *   as the WebGL2 sampler's sample(), resolving to the same layout: per point, the floats of
 *   the function's result in the order of `floats`. Bad input throws at once, before any GPU call.
 * @property {readonly string[]} floats the names of the floats returned per point
 * @property {string} code the WGSL of the compute shader
 * @property {() => void} dispose
 */

/**
 * The WGSL compute shader that evaluates `drawn` at points read from a storage buffer.
 * @param {import('../catalogue.js').CellularFunction} drawn
 * @param {{ cells: boolean, metric: import('../catalogue.js').CellularMetric, minkowski?: number }} options
 *   minkowski: the Minkowski metric's exponent, written into the call (the GLSL's macro)
 */
export function sampleShaderSource(drawn, { cells, metric, minkowski = defaults.minkowski }) {
  const { dimension, returns, role, parameter } = catalogue[drawn];
  const vec = `vec${dimension}`;
  const read = (buffer) => `${vec}${buffer === 'cellularCells' ? 'i' : 'f'}(${Array.from({ length: dimension }, (_, k) => `${buffer}[${dimension}u * n + ${k}u]`).join(', ')})`;
  const point = cells ? `let cell = ${read('cellularCells')};\n  let P = ${read('cellularPoints')};` : `let P = ${read('cellularPoints')};`;
  const args = [...(cells ? ['cell'] : []), 'P', ...(role === 'configurable' ? [{ 2: 'period.xy', 3: 'period', 4: 'vec4f(period, cellularParams.periodW)' }[dimension], 'seed'] : []), ...(parameter ? [`cellularParams.${parameter}`] : []), 'jitter'];
  if (role === 'configurable') args.push(metrics[metric], floatLiteral(minkowski));
  // An integer-hash function is called through its Seeded form: seed 0 is the unseeded one, bit for bit.
  const seeded = takesIntSeed(drawn);
  if (seeded) args.push('intSeed');
  const { floats } = results[returns];
  const store = floats.map((name, k) => `cellularOut[${floats.length}u * n + ${k}u] = ${glslFloat(returns, name)};`).join('\n  ');
  const main = wgslProgramTemplates['sample.wgsl']
    .replace('\n  CELLULAR_POINT\n', `\n  ${point}\n`)
    .replace('let r = CELLULAR_CALL;', `let r = ${drawn}${seeded ? 'Seeded' : ''}${cells ? 'FromCell' : ''}(${args.join(', ')});`)
    .replace('\n  CELLULAR_STORE\n', `\n  ${store}\n`);
  return `${combineWgsl(drawn)}\n\n${main}`;
}

/**
 * Builds a compute pipeline that evaluates one cellular function at arbitrary points.
 * Bad options throw a CellularError at once, before any GPU call; a shader that fails to
 * compile rejects with one that shows the numbered WGSL lines around the error.
 * @param {GPUDevice} device
 * @param {{ variant?: import('../catalogue.js').CellularFunction, cells?: boolean, configurable?: boolean, metric?: import('../catalogue.js').CellularMetric, minkowski?: number }} [options]
 *   as the WebGL2 sampler's: cells, the (cell, fraction) entry point of an integer-hash
 *   variant; configurable, the variant's configurable counterpart with `metric` (and
 *   `minkowski`, the exponent of metric 'minkowski')
 * @returns {Promise<WebGPUCellularSampler>}
 */
export function createCellularSampler(device, options = {}) {
  checkGPUDevice(device);
  const { variant, cells, rest } = checkSamplerOptions(options, ['variant', 'cells', 'configurable', 'metric', 'minkowski']);
  const features = checkFeatures(variant, rest);
  const drawn = drawnFunction(variant, features.configurable);
  const code = sampleShaderSource(drawn, { cells, metric: features.metric, minkowski: features.minkowski });
  return createComputePipeline(device, code, `sample ${drawn}`, 'cellularSampleMain').then((pipeline) => sampler(device, pipeline, code, variant, cells, features));
}

/**
 * @param {GPUDevice} device
 * @param {GPUComputePipeline} pipeline
 * @param {string} code
 * @param {import('../catalogue.js').CellularFunction} variant
 * @param {boolean} cells
 * @param {{ configurable: boolean, fractal: null }} features
 * @returns {WebGPUCellularSampler}
 */
function sampler(device, pipeline, code, variant, cells, features) {
  const sampleKeys = ['jitter', ...(cells ? ['cells'] : []), ...parameterNames(variant, features)];
  const { dimension: components } = catalogue[variant];
  const { floats } = results[catalogue[drawnFunction(variant, features.configurable)].returns];
  const stride = floats.length;
  const usage = globalThis.GPUBufferUsage;
  let disposed = false;

  /** A buffer holding `data`, made with `usage`. */
  const upload = (data, flags) => {
    const buffer = device.createBuffer({ size: Math.max(16, data.byteLength), usage: flags | usage.COPY_DST });
    device.queue.writeBuffer(buffer, 0, data);
    return buffer;
  };

  async function run(points, cellData, jitter, values) {
    const count = points.length / components;
    const groups = Math.ceil(count / WORKGROUP);
    const columns = Math.min(groups, device.limits.maxComputeWorkgroupsPerDimension);
    const rows = Math.ceil(groups / columns);
    const params = new ArrayBuffer(PARAMS_BYTES);
    new Float32Array(params, 0, 4).set([...values.period, jitter]);
    new Uint32Array(params, 16, 1)[0] = count;
    new Float32Array(params, 20, 1)[0] = values.seed;
    new Uint32Array(params, 24, 1)[0] = columns * WORKGROUP;
    new Float32Array(params, 28, 1)[0] = values.smoothness;
    if (takesIntSeed(variant)) new Int32Array(params, 32, 1)[0] = values.seed;
    new Float32Array(params, 36, 1)[0] = values.periodW;
    const buffers = [];
    try {
      const pointBuffer = upload(points, usage.STORAGE);
      buffers.push(pointBuffer);
      const paramBuffer = upload(params, usage.UNIFORM);
      buffers.push(paramBuffer);
      const outBytes = count * stride * 4;
      const out = device.createBuffer({ size: outBytes, usage: usage.STORAGE | usage.COPY_SRC });
      buffers.push(out);
      const readBack = device.createBuffer({ size: outBytes, usage: usage.MAP_READ | usage.COPY_DST });
      buffers.push(readBack);
      const entries = [
        { binding: 0, resource: { buffer: pointBuffer } },
        { binding: 2, resource: { buffer: out } },
        { binding: 3, resource: { buffer: paramBuffer } },
      ];
      if (cellData) {
        const cellBuffer = upload(cellData, usage.STORAGE);
        buffers.push(cellBuffer);
        entries.push({ binding: 1, resource: { buffer: cellBuffer } });
      }
      const encoder = device.createCommandEncoder();
      const pass = encoder.beginComputePass();
      pass.setPipeline(pipeline);
      pass.setBindGroup(0, device.createBindGroup({ layout: pipeline.getBindGroupLayout(0), entries }));
      pass.dispatchWorkgroups(columns, rows);
      pass.end();
      encoder.copyBufferToBuffer(out, 0, readBack, 0, outBytes);
      device.queue.submit([encoder.finish()]);
      await readBack.mapAsync(globalThis.GPUMapMode.READ);
      return new Float32Array(readBack.getMappedRange().slice(0));
    } finally {
      buffers.forEach((buffer) => buffer.destroy());
    }
  }

  return {
    variant,
    cells,
    floats,
    code,
    sample(points, sampleOptions = {}) {
      const { jitter, values } = checkSample(points, sampleOptions, { variant, cells, keys: sampleKeys, disposed });
      const most = Math.floor(Math.min(device.limits.maxStorageBufferBindingSize, device.limits.maxBufferSize) / (4 * Math.max(stride, components)));
      if (points.length / components > most) throw new CellularError(`at most ${most} points a sample() call on this device, got ${points.length / components}`);
      checkGPUDevice(device);
      return run(points, cells ? sampleOptions.cells : null, jitter, values);
    },
    dispose() {
      disposed = true;
    },
  };
}
