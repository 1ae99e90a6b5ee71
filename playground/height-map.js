// The height-map view: noise A's value field as a lit surface, one vertex per texel, seen
// from a camera that orbits it (drag to turn it). Same function, settings, levels and
// colours as the flat picture; only the field is drawn on a coarser grid (GRID_SIDE).
import { HEADER } from '../src/webgl/sources.js';
import { orbitMatrix } from './camera.js';
import { colourStage } from './display-program.js';
import meshFragment from './shaders/height-map.frag?raw';
import meshVertex from './shaders/height-map.vert?raw';

/** Vertices along the grid's longer side: detail enough for a cell of a few texels at the default zoom. */
export const GRID_SIDE = 320;

/** The field grid of a width × height canvas: GRID_SIDE texels along the longer side (fewer on a smaller canvas). */
export function gridSize(width, height) {
  const shrink = Math.min(1, GRID_SIDE / Math.max(width, height));
  return [Math.max(2, Math.round(width * shrink)), Math.max(2, Math.round(height * shrink))];
}

/** The sources of the surface program for `ramp`. */
export const heightMapSources = (ramp) => ({ name: `playground height map, ${ramp}`, vertex: HEADER + meshVertex, fragment: [HEADER, colourStage(ramp), meshFragment].join('\n') });

/**
 * Draws the surface of `field` (a grid × grid r32f target) on the canvas.
 * @param {WebGL2RenderingContext} gl
 * @param {import('./program-cache.js').CachedProgram} entry the program of heightMapSources
 * @param {{ field: import('./targets.js').Target, yaw: number, pitch: number, relief: number, levels: { low: number, scale: number },
 *   contrast: number, invert: boolean }} surface
 */
export function drawHeightMap(gl, entry, { field, yaw, pitch, relief, levels, contrast, invert }) {
  const { program, uniform } = entry;
  const { drawingBufferWidth: width, drawingBufferHeight: height } = gl;
  // The ground keeps the field's aspect; its depth is 2 units.
  const halfSize = [field.width / field.height, 1];
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.viewport(0, 0, width, height);
  gl.clearColor(0.07, 0.07, 0.07, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.enable(gl.DEPTH_TEST);
  gl.useProgram(program);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, field.texture);
  gl.uniform1i(uniform('u_field'), 0);
  gl.uniform2i(uniform('u_grid'), field.width, field.height);
  gl.uniformMatrix4fv(uniform('u_matrix'), false, orbitMatrix({ yaw, pitch }, halfSize, width / height, relief * 2));
  gl.uniform2f(uniform('u_halfSize'), halfSize[0], halfSize[1]);
  gl.uniform1f(uniform('u_relief'), relief * 2);
  gl.uniform1f(uniform('u_low'), levels.low);
  gl.uniform1f(uniform('u_levelScale'), levels.scale);
  gl.uniform1f(uniform('u_contrast'), contrast);
  gl.uniform1i(uniform('u_invert'), invert ? 1 : 0);
  gl.drawArrays(gl.TRIANGLES, 0, (field.width - 1) * (field.height - 1) * 6);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.disable(gl.DEPTH_TEST);
  entry.fresh = false;
}
