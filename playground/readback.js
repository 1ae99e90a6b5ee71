// Reading a target's pixels back without waiting for the GPU: readPixels into a pixel
// buffer, a fence behind it, and the data copied out only once the fence has passed. The
// page asks each frame; a plain readPixels would stop it until every queued draw is done.

/**
 * Starts reading rows [y, y + height) of `target` (full width) as RGBA of its read type.
 * @param {WebGL2RenderingContext} gl
 * @param {import('./targets.js').Target} target
 * @param {{ y?: number, height?: number, width?: number }} [rows]
 * @returns {{ poll: () => Float32Array | Uint8Array | null, cancel: () => void }} poll gives the
 *   pixels (bottom row first) once they are in, null until then
 */
export function startReadback(gl, target, { y = 0, width = target.width, height = target.height } = {}) {
  const Type = target.readType === gl.FLOAT ? Float32Array : Uint8Array;
  const length = width * height * 4;
  let buffer = gl.createBuffer();
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, buffer);
  gl.bufferData(gl.PIXEL_PACK_BUFFER, length * Type.BYTES_PER_ELEMENT, gl.STREAM_READ);
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.readPixels(0, y, width, height, gl.RGBA, target.readType, 0);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
  let fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  gl.flush(); // a fence that is never flushed never passes

  const release = () => {
    gl.deleteSync(fence);
    gl.deleteBuffer(buffer);
    fence = buffer = null;
  };
  return {
    poll() {
      if (!fence || gl.getSyncParameter(fence, gl.SYNC_STATUS) !== gl.SIGNALED) return null;
      const pixels = new Type(length);
      gl.bindBuffer(gl.PIXEL_PACK_BUFFER, buffer);
      gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 0, pixels);
      gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
      release();
      return pixels;
    },
    cancel() {
      if (fence) release();
    },
  };
}
