// Evaluates a cellular function on the GPU at points given as floats, bit for bit the same
// inputs the CPU reference gets: the way to compare the two, or to sample the noise anywhere.
import { checkWebGL2 } from '../checks.js';
import { catalogue } from '../catalogue.js';
import { results } from '../results.js';
import { checkSample, checkSamplerOptions } from '../sampler-checks.js';
import { createProgramFromSources } from './program.js';
import { sampleProgramSources } from './sources.js';
import { createFloatTarget } from './float-target.js';
import { checkFeatures, parameterLocations, parameterNames, setParameters } from './parameters.js';

const ROW = 1024;

/**
 * @typedef {object} CellularSampler
 * @property {import('../catalogue.js').CellularFunction} variant
 * @property {boolean} cells whether sample() takes integer cells and fractions
 * @property {(points: Float32Array, options?: { jitter?: number, cells?: Int32Array, period?: [number, number] | [number, number, number] | [number, number, number, number], seed?: number }) => Float32Array} sample
 *   points as x, y (2D) pairs, x, y, z (3D) triples or x, y, z, w (4D) quadruples, or, for a sampler made with `cells: true`,
 *   the fractions in [0, 1) of P = cell + fraction with the int32 cells in the same layout;
 *   returns, per point, the floats of the function's result in the order of `floats`
 *   (F1, F2 for the plain functions)
 * @property {readonly string[]} floats the names of the floats returned per point
 * @property {() => void} dispose
 */

/**
 * Builds a program that evaluates one cellular function at arbitrary points.
 * @param {WebGL2RenderingContext} gl
 * @param {{ variant?: import('../catalogue.js').CellularFunction, cells?: boolean } & Omit<import('./sources.js').ProgramFeatures, 'fractal'>} [options]
 *   cells: call the (ivecN cell, vecN fraction) entry point of an integer-hash variant;
 *   configurable: evaluate the variant's configurable counterpart (period and seed per call,
 *   `metric` at compile time), as createCellularRenderer does; snippets: as createCellularRenderer's
 * @returns {CellularSampler}
 */
export function createCellularSampler(gl, options = {}) {
  checkWebGL2(gl);
  const { variant, cells, rest } = checkSamplerOptions(options, ['variant', 'cells', 'configurable', 'metric', 'minkowski', 'snippets']);
  const { snippets, ...requested } = rest;
  const features = { ...checkFeatures(variant, requested), snippets };
  const sampleKeys = ['jitter', ...(cells ? ['cells'] : []), ...parameterNames(variant, features)];
  const { dimension: components, returns } = catalogue[variant];
  const { floats } = results[returns];
  const stride = floats.length;
  const parts = Math.ceil(stride / 4); // one draw writes four floats of each result

  const program = createProgramFromSources(gl, sampleProgramSources(variant, { cells, ...features }));
  const parameters = parameterLocations(gl, program);
  const vertexArray = gl.createVertexArray();
  const uniform = (name) => gl.getUniformLocation(program, name);
  const locations = {
    points: uniform('u_points'),
    high: uniform('u_cellHigh'),
    low: uniform('u_cellLow'),
    jitter: uniform('u_jitter'),
    part: uniform('u_part'),
  };
  let disposed = false;

  /** An RGBA32F texture holding `value(i)` for the `components` values of each point. */
  function upload(value, count, width, height) {
    const texels = new Float32Array(width * height * 4);
    for (let n = 0; n < count; n++) for (let c = 0; c < components; c++) texels[n * 4 + c] = value(n * components + c);
    const texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, width, height, gl.RGBA, gl.FLOAT, texels);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    return texture;
  }

  return {
    variant,
    cells,
    floats,
    sample(points, sampleOptions = {}) {
      const { jitter, values } = checkSample(points, sampleOptions, { variant, cells, keys: sampleKeys, disposed });
      checkWebGL2(gl);
      const count = points.length / components;
      const width = Math.min(count, ROW);
      const height = Math.ceil(count / width);
      const input = upload((i) => points[i], count, width, height);
      const high = (i) => Math.floor(sampleOptions.cells[i] / 65536);
      const cellInputs = cells
        ? [upload(high, count, width, height), upload((i) => sampleOptions.cells[i] - high(i) * 65536, count, width, height)]
        : [];
      let target;
      try {
        target = createFloatTarget(gl, width, height);
        gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
        gl.viewport(0, 0, width, height);
        gl.useProgram(program);
        gl.activeTexture(gl.TEXTURE0);
        gl.bindTexture(gl.TEXTURE_2D, input);
        gl.uniform1i(locations.points, 0);
        if (cells) {
          for (const [unit, location] of [[1, locations.high], [2, locations.low]]) {
            gl.activeTexture(gl.TEXTURE0 + unit);
            gl.bindTexture(gl.TEXTURE_2D, cellInputs[unit - 1]);
            gl.uniform1i(location, unit);
          }
          gl.activeTexture(gl.TEXTURE0);
        }
        gl.uniform1f(locations.jitter, jitter);
        setParameters(gl, parameters, values);
        gl.bindVertexArray(vertexArray);
        const result = new Float32Array(count * stride);
        for (let part = 0; part < parts; part++) {
          gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
          gl.uniform1i(locations.part, part);
          gl.drawArrays(gl.TRIANGLES, 0, 3);
          const pixels = target.read();
          const used = Math.min(4, stride - 4 * part);
          for (let n = 0; n < count; n++) result.set(pixels.subarray(n * 4, n * 4 + used), n * stride + 4 * part);
        }
        gl.bindVertexArray(null);
        return result;
      } finally {
        target?.dispose();
        gl.deleteTexture(input);
        cellInputs.forEach((texture) => gl.deleteTexture(texture));
      }
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      gl.deleteVertexArray(vertexArray);
      gl.deleteProgram(program);
    },
  };
}
