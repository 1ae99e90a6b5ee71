// The renderer's colour stage (tone and ramp) matches its CPU mirror, and a view's snippet
// draws the same picture as the renderer with the same numbers as uniforms.
import { afterAll, describe, expect, test } from 'vitest';
import { createCellularRenderer, createFloatTarget, createProgramFromSources, outputsOf, ramps, catalogue, viewSnippetSource } from '../src/index.js';
import { vertexSource } from '../src/webgl/sources.js';
import * as cpu from '../src/cpu/index.js';
import { rampColor, tone } from './color-reference.js';
import { webgl2 } from './gl.js';

const SIDE = 64;
// A power-of-two scale and whole offsets make every P exact, on the GPU and here.
const VIEW = { scale: 1 / 16, offset: [-2, 3], jitter: 1, z: 0 };
const TOLERANCE = 1e-5;

let target;
const disposables = [];
afterAll(() => [target, ...disposables].forEach((thing) => thing?.dispose()));

function draw(renderer, params) {
  const gl = webgl2();
  target ??= createFloatTarget(gl, SIDE, SIDE);
  renderer.render({ ...params, target });
  expect(gl.getError()).toBe(gl.NO_ERROR);
  return target.read();
}

describe.each(Object.keys(ramps))('the %s ramp', (ramp) => {
  const renderer = () => {
    const r = createCellularRenderer(webgl2(), { variant: 'cellular2D', output: 'F1', ramp });
    disposables.push(r);
    return r;
  };

  test.each([
    [1, false],
    [2.5, true],
  ])('contrast %d, invert %s: the GPU colours equal the CPU mirror', (contrast, invert) => {
    const pixels = draw(renderer(), { ...VIEW, contrast, invert });
    let max = 0;
    for (let j = 0; j < SIDE; j++) {
      for (let i = 0; i < SIDE; i++) {
        const [f1] = cpu.cellular2D([(i + 0.5) * VIEW.scale + VIEW.offset[0], (j + 0.5) * VIEW.scale + VIEW.offset[1]], VIEW.jitter);
        const expected = rampColor(ramp, tone(f1, contrast, invert));
        for (let c = 0; c < 3; c++) max = Math.max(max, Math.abs(pixels[4 * (j * SIDE + i) + c] - expected[c]));
      }
    }
    expect(max, `${ramp}, contrast ${contrast}, invert ${invert}: ${SIDE * SIDE} pixels, max |Δ| ${max.toExponential(2)}`).toBeLessThanOrEqual(TOLERANCE);
  });
});

test.each(Object.keys(catalogue))('the snippet of a %s view draws what the renderer draws', (variant) => {
  const gl = webgl2();
  const output = outputsOf(variant).includes('F2-F1') ? 'F2-F1' : outputsOf(variant)[0];
  const view = { variant, output, ramp: 'magma', ...VIEW, scale: 0.037, offset: [12.3, -4.56], jitter: 0.7, z: 1.25, contrast: 1.3, invert: true };
  const renderer = createCellularRenderer(gl, { variant, output: view.output, ramp: view.ramp });
  disposables.push(renderer);
  const expected = draw(renderer, { scale: view.scale, offset: view.offset, jitter: view.jitter, z: view.z, contrast: view.contrast, invert: view.invert });

  const program = createProgramFromSources(gl, { name: `${variant} snippet`, vertex: vertexSource, fragment: viewSnippetSource(view) });
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.viewport(0, 0, SIDE, SIDE);
  gl.useProgram(program);
  gl.bindVertexArray(gl.createVertexArray());
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.deleteProgram(program);
  const pixels = target.read();
  expect(gl.getError()).toBe(gl.NO_ERROR);

  let max = 0;
  for (let n = 0; n < pixels.length; n++) max = Math.max(max, Math.abs(pixels[n] - expected[n]));
  expect(max, `${variant} snippet vs renderer: ${SIDE * SIDE} pixels, max |Δ| ${max.toExponential(2)}`).toBeLessThanOrEqual(TOLERANCE);
});

test('the colour options are checked before any GL call', () => {
  const gl = webgl2();
  expect(() => createCellularRenderer(gl, { ramp: 'rainbow' })).toThrow(/unknown ramp "rainbow"; use one of grey, viridis/);
  const renderer = createCellularRenderer(gl, { ramp: 'grey' });
  disposables.push(renderer);
  expect(() => renderer.render({ contrast: -1 })).toThrow(/contrast must be at least 0, got -1/);
  expect(() => renderer.render({ invert: 1 })).toThrow(/invert must be true or false, got 1/);
});
