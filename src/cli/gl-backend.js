// The bake command's GPU path: headless-gl (the optional package "gl"), drawing strips
// into a float target with the library's own renderer.
import { createCellularRenderer } from '../webgl/renderer.js';
import { catalogue } from '../catalogue.js';
import { createFloatTarget } from '../webgl/float-target.js';
import { strips } from './bake.js';

/**
 * A WebGL2 context from headless-gl, or the reason there is none.
 * @returns {Promise<{ gl: WebGL2RenderingContext } | { reason: string }>}
 */
export async function openHeadlessGL() {
  // Without a display ANGLE would only print errors before failing.
  if (process.platform === 'linux' && !process.env.DISPLAY) return { reason: 'no X display for headless-gl (DISPLAY is unset; try xvfb-run)' };
  let createGL;
  try {
    ({ default: createGL } = await import('gl'));
  } catch {
    return { reason: 'headless-gl (the npm package "gl") is not installed' };
  }
  const gl = createGL(1, 1, { createWebGL2Context: true });
  if (!gl) return { reason: 'headless-gl made no WebGL2 context (no X display? try xvfb-run)' };
  if (!gl.getExtension('EXT_color_buffer_float')) {
    gl.getExtension('STACKGL_destroy_context')?.destroy();
    return { reason: 'headless-gl cannot render to float textures here' };
  }
  return { gl };
}

/**
 * @param {WebGL2RenderingContext} gl
 * @param {{ variant: import('../catalogue.js').CellularFunction, output: import('../results.js').CellularOutput, width: number, height: number, scale: number, offset: number[], jitter: number, z: number, configurable: object | null }} options
 *   configurable: the seed and period of the function's configurable form, or null for the plain one
 */
export function createGLBackend(gl, options) {
  const { variant, output, width, scale, jitter, z, configurable } = options;
  const renderer = createCellularRenderer(gl, { variant, output, configurable: configurable !== null && catalogue[variant].configurable !== null });
  const target = createFloatTarget(gl, width, strips(options)[0].rows);
  return {
    name: `headless-gl (${gl.getParameter(gl.RENDERER)})`,
    renderStrip({ rows, offset }) {
      renderer.render({ scale, offset, jitter, z, target, ...configurable });
      const rgba = target.read();
      const values = new Float32Array(width * rows);
      for (let n = 0; n < values.length; n++) values[n] = rgba[4 * n];
      return values;
    },
    dispose() {
      target.dispose();
      renderer.dispose();
      gl.getExtension('STACKGL_destroy_context')?.destroy();
    },
  };
}
