// Samples a function on the GPU and on the CPU reference at the same float32 points, and
// measures how far apart each named float of the result is.
import { createCellularSampler, catalogue } from '../src/index.js';
import * as cpu from '../src/cpu/index.js';

/** The float that a name from `results[type].floats` ('F1', 'nearest.x', 'value') names in a CPU result. */
export function pick(result, name) {
  if (typeof result === 'number') return result;
  if (name === 'F1' || name === 'F2') return result.F[Number(name[1]) - 1];
  const [field, axis] = name.split('.');
  return result[field]['xyz'.indexOf(axis)];
}

const samplers = {};

/** The GPU sampler of a variant, made once per context and file. */
export function sampler(gl, variant) {
  return (samplers[variant] ??= createCellularSampler(gl, { variant }));
}

export function disposeSamplers() {
  for (const name of Object.keys(samplers)) {
    samplers[name].dispose();
    delete samplers[name];
  }
}

/**
 * { gpu, cpu, floats, maxDelta: { name: max |GPU - CPU| } } over `points`.
 * @param {WebGL2RenderingContext} gl
 * @param {string} variant
 * @param {Float32Array} points
 * @param {number} jitter
 */
export function compare(gl, variant, points, jitter) {
  const gpuSampler = sampler(gl, variant);
  const { floats } = gpuSampler;
  const components = catalogue[variant].dimension;
  const gpu = gpuSampler.sample(points, { jitter });
  const maxDelta = Object.fromEntries(floats.map((name) => [name, 0]));
  const cpuResults = [];
  for (let n = 0; n < points.length / components; n++) {
    const result = cpu[variant](points.subarray(n * components, (n + 1) * components), jitter);
    cpuResults.push(result);
    floats.forEach((name, f) => {
      maxDelta[name] = Math.max(maxDelta[name], Math.abs(gpu[n * floats.length + f] - pick(result, name)));
    });
  }
  return { gpu, cpu: cpuResults, floats, maxDelta };
}

/** One line for the log: the point count and each float's max |Δ|. */
export function describeDeltas(label, count, maxDelta) {
  const parts = Object.entries(maxDelta).map(([name, delta]) => `${name} ${delta.toExponential(2)}`);
  return `${label}: ${count} points, max |Δ| ${parts.join(', ')}`;
}
