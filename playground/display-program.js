// The program that turns value fields into the picture: A, A | B or A − B, levelled, then
// ramp(tone(value)) through the library's own colour stage (its tone and ramp templates),
// so the playground's colours are the renderer's to the bit.
import { ramps } from '../src/index.js';
import { programTemplates } from '../src/generated/program.js';
import { HEADER, vertexSource } from '../src/webgl/sources.js';
import displayMain from './shaders/display.frag?raw';

/** The value of u_mode for each view that shows a flat picture. */
const MODE_NUMBERS = { single: 0, split: 1, difference: 2 };

/** The library's colour stage through `ramp`, with contrast and invert as uniforms: defines CELLULAR_COLOR(value). */
export const colourStage = (ramp) =>
  [programTemplates['tone.glsl'], programTemplates[`ramp-${ramp}.glsl`], `#define CELLULAR_RAMP ${ramps[ramp]}`, programTemplates['tone-uniforms.glsl'], programTemplates['color.glsl']].join('\n');

/** The sources of the picture program for `ramp`. */
export const displaySources = (ramp) => ({ name: `playground picture, ${ramp}`, vertex: vertexSource, fragment: [HEADER, colourStage(ramp), displayMain].join('\n') });

/**
 * Draws the picture into `target` (null: the canvas), rows [0, height).
 * @param {WebGL2RenderingContext} gl
 * @param {import('./program-cache.js').CachedProgram} entry the program of displaySources
 * @param {{ target: import('./targets.js').Target | null, width: number, height: number, fieldA: WebGLTexture,
 *   fieldB: WebGLTexture | null, mode: string, split: number, origin?: [number, number], levels: { low: number, scale: number },
 *   contrast: number, invert: boolean, writeValue?: boolean }} picture split: B's first pixel column in the whole picture
 */
export function drawPicture(gl, entry, picture) {
  const { program, uniform } = entry;
  const { target, width, height, fieldA, fieldB, mode, split, origin = [0, 0], levels, contrast, invert, writeValue = false } = picture;
  gl.bindFramebuffer(gl.FRAMEBUFFER, target ? target.framebuffer : null);
  gl.viewport(0, 0, width, height);
  gl.useProgram(program);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, fieldA);
  gl.activeTexture(gl.TEXTURE1);
  gl.bindTexture(gl.TEXTURE_2D, fieldB ?? fieldA); // a bound texture even where the mode reads none
  gl.uniform1i(uniform('u_fieldA'), 0);
  gl.uniform1i(uniform('u_fieldB'), 1);
  gl.uniform1i(uniform('u_mode'), MODE_NUMBERS[mode]);
  gl.uniform1f(uniform('u_split'), split);
  gl.uniform2f(uniform('u_origin'), origin[0], origin[1]);
  gl.uniform1f(uniform('u_low'), levels.low);
  gl.uniform1f(uniform('u_levelScale'), levels.scale);
  gl.uniform1f(uniform('u_contrast'), contrast);
  gl.uniform1i(uniform('u_invert'), invert ? 1 : 0);
  gl.uniform1i(uniform('u_writeValue'), writeValue ? 1 : 0);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  entry.fresh = false;
}
