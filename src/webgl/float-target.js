// An RGBA32F render target and its float read-back (needs EXT_color_buffer_float).
import { CellularError, checkSize, checkWebGL2 } from '../checks.js';

const live = new WeakSet();

/**
 * Throws unless `target` is a live float target made on `gl`.
 * @param {unknown} target
 * @param {WebGL2RenderingContext} gl
 */
export function checkFloatTarget(target, gl) {
  if (!live.has(target) || target.gl !== gl) {
    throw new CellularError('target must be a float target made by createFloatTarget on the same context, and not disposed');
  }
}

/**
 * @typedef {object} FloatTarget
 * @property {WebGL2RenderingContext} gl
 * @property {number} width
 * @property {number} height
 * @property {WebGLTexture} texture
 * @property {WebGLFramebuffer} framebuffer
 * @property {() => Float32Array} read all pixels as RGBA floats, bottom row first
 * @property {() => void} dispose deletes the texture and framebuffer
 */

/**
 * Creates a width × height RGBA32F texture with a framebuffer around it.
 * @param {WebGL2RenderingContext} gl
 * @param {number} width
 * @param {number} height
 * @returns {FloatTarget}
 */
export function createFloatTarget(gl, width, height) {
  checkWebGL2(gl);
  checkSize(width, 'width', 16384);
  checkSize(height, 'height', 16384);
  const max = gl.getParameter(gl.MAX_RENDERBUFFER_SIZE);
  if (width > max || height > max) throw new CellularError(`a float target of ${width}×${height} exceeds this GPU's limit of ${max}`);
  if (!gl.getExtension('EXT_color_buffer_float')) {
    throw new CellularError('this context cannot render to float textures (EXT_color_buffer_float is missing)');
  }
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, width, height);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  const framebuffer = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  if (status !== gl.FRAMEBUFFER_COMPLETE) {
    gl.deleteFramebuffer(framebuffer);
    gl.deleteTexture(texture);
    throw new CellularError(`the RGBA32F framebuffer is incomplete (status 0x${status.toString(16)})`);
  }
  const target = {
    gl,
    width,
    height,
    texture,
    framebuffer,
    read() {
      checkFloatTarget(target, gl);
      const pixels = new Float32Array(width * height * 4);
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, pixels);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      return pixels;
    },
    dispose() {
      if (!live.delete(target)) return;
      gl.deleteFramebuffer(framebuffer);
      gl.deleteTexture(texture);
    },
  };
  live.add(target);
  return target;
}
