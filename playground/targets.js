// The playground's off-screen targets: one texture with a framebuffer around it. An 'r32f'
// target holds one float per pixel (a field of noise values), 'rg32f' a value and its tone
// (the 16-bit and float exports), 'rgba8' colours exactly as the canvas stores them (the
// 8-bit export). Float targets need EXT_color_buffer_float, which the page checks once.

const FORMATS = {
  r32f: (gl) => [gl.R32F, gl.FLOAT],
  rg32f: (gl) => [gl.RG32F, gl.FLOAT],
  rgba8: (gl) => [gl.RGBA8, gl.UNSIGNED_BYTE],
};

/**
 * @typedef {object} Target
 * @property {'r32f' | 'rg32f' | 'rgba8'} kind
 * @property {number} width
 * @property {number} height
 * @property {WebGLTexture} texture
 * @property {WebGLFramebuffer} framebuffer
 * @property {number} readType gl.FLOAT or gl.UNSIGNED_BYTE: what readPixels takes with gl.RGBA
 * @property {() => void} dispose
 */

/**
 * @param {WebGL2RenderingContext} gl
 * @param {'r32f' | 'rg32f' | 'rgba8'} kind
 * @param {number} width
 * @param {number} height
 * @returns {Target}
 */
export function createTarget(gl, kind, width, height) {
  const [internalFormat, readType] = FORMATS[kind](gl);
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texStorage2D(gl.TEXTURE_2D, 1, internalFormat, width, height);
  // Read with texelFetch only; NEAREST keeps a float texture complete without OES_texture_float_linear.
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.bindTexture(gl.TEXTURE_2D, null);
  const framebuffer = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  return {
    kind,
    width,
    height,
    texture,
    framebuffer,
    readType,
    dispose() {
      gl.deleteFramebuffer(framebuffer);
      gl.deleteTexture(texture);
    },
  };
}
