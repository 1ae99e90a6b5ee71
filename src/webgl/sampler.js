// Evaluates a cellular function on the GPU at points given as floats, bit for bit the same
// inputs the CPU reference gets: the way to compare the two, or to sample the noise anywhere.
import { CellularError, checkChoice, checkKeys, checkNumber, checkWebGL2 } from '../checks.js';
import { variants, results } from '../variants.js';
import { createProgramFromSources } from './program.js';
import { sampleProgramSources } from './sources.js';
import { createFloatTarget } from './float-target.js';

const ROW = 1024;

/**
 * @typedef {object} CellularSampler
 * @property {import('../variants.js').CellularVariant} variant
 * @property {(points: Float32Array, options?: { jitter?: number }) => Float32Array} sample
 *   points as x, y (2D) or x, y, z (3D) triples; returns, per point, the floats of the
 *   function's result in the order of `floats` (F1, F2 for the plain functions)
 * @property {readonly string[]} floats the names of the floats returned per point
 * @property {() => void} dispose
 */

/**
 * Builds a program that evaluates one cellular function at arbitrary points.
 * @param {WebGL2RenderingContext} gl
 * @param {{ variant?: import('../variants.js').CellularVariant }} [options]
 * @returns {CellularSampler}
 */
export function createCellularSampler(gl, options = {}) {
  checkWebGL2(gl);
  checkKeys(options, ['variant'], 'createCellularSampler');
  const { variant = 'cellular2D' } = options;
  checkChoice(variant, variants, 'variant');
  const components = variants[variant].is3D ? 3 : 2;
  const { floats } = results[variants[variant].returns];
  const stride = floats.length;
  const parts = Math.ceil(stride / 4); // one draw writes four floats of each result

  const program = createProgramFromSources(gl, sampleProgramSources(variant));
  const vertexArray = gl.createVertexArray();
  const locations = {
    points: gl.getUniformLocation(program, 'u_points'),
    jitter: gl.getUniformLocation(program, 'u_jitter'),
    part: gl.getUniformLocation(program, 'u_part'),
  };
  let disposed = false;

  return {
    variant,
    floats,
    sample(points, sampleOptions = {}) {
      if (disposed) throw new CellularError(`sample() on the disposed sampler "${variant}"`);
      checkKeys(sampleOptions, ['jitter'], 'sample');
      const { jitter = variants[variant].defaultJitter } = sampleOptions;
      checkNumber(jitter, 'jitter', 0, 1);
      if (!(points instanceof Float32Array) || points.length === 0 || points.length % components !== 0) {
        throw new CellularError(`points must be a non-empty Float32Array of ${components === 2 ? 'x, y pairs' : 'x, y, z triples'}`);
      }
      checkWebGL2(gl);
      const count = points.length / components;
      const width = Math.min(count, ROW);
      const height = Math.ceil(count / width);
      const texels = new Float32Array(width * height * 4);
      for (let n = 0; n < count; n++) texels.set(points.subarray(n * components, (n + 1) * components), n * 4);

      const input = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, input);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
      gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, width, height, gl.RGBA, gl.FLOAT, texels);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      let target;
      try {
        target = createFloatTarget(gl, width, height);
        gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
        gl.viewport(0, 0, width, height);
        gl.useProgram(program);
        gl.activeTexture(gl.TEXTURE0);
        gl.bindTexture(gl.TEXTURE_2D, input);
        gl.uniform1i(locations.points, 0);
        gl.uniform1f(locations.jitter, jitter);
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
