// A ready program that draws one cellular function through one output mapping, to the
// canvas or to a float target, with scale, offset, jitter, z and w as uniforms.
import { CellularError, checkWebGL2 } from '../checks.js';
import { checkRendererOptions, checkRenderParams } from '../render-params.js';
import { createProgramFromSources } from './program.js';
import { renderProgramSources } from './sources.js';
import { checkFloatTarget } from './float-target.js';
import { parameterLocations, setParameters } from './parameters.js';

/**
 * @typedef {object} RenderParams
 * @property {number} [scale=1/64] noise units per pixel: P = pixel centre × scale + offset
 * @property {[number, number]} [offset=[0, 0]] noise coordinate of the target's corner
 * @property {number} [jitter] in [0, 1]; the function's default when left out
 * @property {number} [z=0] the z coordinate (or time) of the 3D and 4D functions
 * @property {number} [w=0] the w coordinate of the 4D functions (time, or a point on a circle in (z, w) for a loop)
 * @property {number} [contrast=1] with a ramp: the value's contrast about 0.5, at least 0
 * @property {boolean} [invert=false] with a ramp: turn the toned value over (1 − t)
 * @property {import('./float-target.js').FloatTarget | null} [target=null] null: the canvas
 * @property {[number, number] | [number, number, number] | [number, number, number, number]} [period] configurable only: integers in [1, 289], one per axis (289: untiled)
 * @property {number} [seed=0] configurable: an integer in [0, 16]; the integer-hash functions: any int32
 * @property {number} [octaves=4] fractal only: an integer in [1, 12]
 * @property {number} [lacunarity=2] fractal only: frequency factor between octaves
 * @property {number} [gain=0.5] fractal only: weight factor between octaves
 */

/**
 * @typedef {object} CellularRenderer
 * @property {import('../catalogue.js').CellularFunction} variant
 * @property {import('../results.js').CellularOutput} output
 * @property {import('../ramps.js').CellularRamp | null} ramp the colour ramp; null: the raw value as grey
 * @property {WebGLProgram} program
 * @property {(params?: RenderParams) => void} render draws one full-screen triangle
 * @property {() => void} dispose deletes the program and vertex array
 */

/**
 * Builds the program for one cellular function and output mapping, and optionally a colour
 * ramp (which makes the program's colour ramp(tone(value)) instead of the raw value).
 * `configurable: true` draws the variant's configurable counterpart (cellularPeriodic2D or
 * cellularPeriodic3D: period and seed per draw, `metric` at compile time); `fractal` draws
 * a sum of octaves of the output ('fbm' or 'ridged').
 * @param {WebGL2RenderingContext} gl
 * @param {{ variant?: import('../catalogue.js').CellularFunction, output?: import('../results.js').CellularOutput,
 *   ramp?: import('../ramps.js').CellularRamp | null } & import('./sources.js').ProgramFeatures} [options]
 * @returns {CellularRenderer}
 */
export function createCellularRenderer(gl, options = {}) {
  checkWebGL2(gl);
  const { variant, output, ramp, features, rest } = checkRendererOptions(options, ['snippets'], 'createCellularRenderer');
  const program = createProgramFromSources(gl, renderProgramSources(variant, output, ramp, { ...features, snippets: rest.snippets }));
  const parameters = parameterLocations(gl, program);
  const vertexArray = gl.createVertexArray();
  const uniform = (name) => gl.getUniformLocation(program, name);
  const locations = { scale: uniform('u_scale'), offset: uniform('u_offset'), jitter: uniform('u_jitter'), z: uniform('u_z'), w: uniform('u_w'), contrast: uniform('u_contrast'), invert: uniform('u_invert') };
  let disposed = false;

  return {
    variant,
    output,
    ramp,
    program,
    render(params = {}) {
      if (disposed) throw new CellularError(`render() on the disposed renderer "${variant} ${output}"`);
      const { scale, offset, jitter, z, w, contrast, invert, values, ...given } = checkRenderParams(params, variant, features);
      const target = /** @type {import('./float-target.js').FloatTarget | null} */ (given.target);
      if (target !== null) checkFloatTarget(target, gl);
      checkWebGL2(gl);

      gl.bindFramebuffer(gl.FRAMEBUFFER, target ? target.framebuffer : null);
      gl.viewport(0, 0, target ? target.width : gl.drawingBufferWidth, target ? target.height : gl.drawingBufferHeight);
      gl.useProgram(program);
      gl.uniform1f(locations.scale, scale);
      gl.uniform2f(locations.offset, offset[0], offset[1]);
      gl.uniform1f(locations.jitter, jitter);
      gl.uniform1f(locations.z, z);
      gl.uniform1f(locations.w, w);
      setParameters(gl, parameters, values);
      if (ramp) {
        gl.uniform1f(locations.contrast, contrast);
        gl.uniform1i(locations.invert, invert ? 1 : 0);
      }
      gl.bindVertexArray(vertexArray);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      gl.bindVertexArray(null);
      if (target) gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      gl.deleteVertexArray(vertexArray);
      gl.deleteProgram(program);
    },
  };
}
