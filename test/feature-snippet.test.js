// A view's snippet with a configurable function, a metric, a fractal sum, a 4D w or an int32
// seed draws what the renderer draws with the same numbers as uniforms (the playground copies
// this snippet).
import { afterAll, expect, test } from 'vitest';
import { createCellularRenderer, createFloatTarget, createProgramFromSources, viewSnippetSource } from '../src/index.js';
import { vertexSource } from '../src/webgl/sources.js';
import { webgl2 } from './gl.js';

const SIDE = 64;
const TOLERANCE = 1e-5;
let target;
afterAll(() => target?.dispose());

const CASES = [
  [{ variant: 'cellular2D', output: 'F2-F1', configurable: true, metric: 'manhattan', fractal: null }, { period: [5, 3], seed: 4 }],
  [{ variant: 'cellular3D', output: 'F1', configurable: true, metric: 'chebyshev', fractal: 'ridged' }, { period: [4, 7, 2], seed: 16, octaves: 3, lacunarity: 2, gain: 0.6 }],
  [{ variant: 'cellularSlice2D', output: 'F1', configurable: false, metric: 'euclidean', fractal: 'fbm' }, { octaves: 5, lacunarity: 1.8, gain: 0.45 }],
  [{ variant: 'cellular4D', output: 'F2-F1', configurable: false, metric: 'euclidean', fractal: 'ridged' }, { w: -3.75, octaves: 3, lacunarity: 2, gain: 0.5 }],
  [{ variant: 'cellular4D', output: 'F1', configurable: true, metric: 'manhattan', fractal: null }, { w: 0.6, period: [4, 3, 5, 2], seed: 6 }],
  [{ variant: 'cellular2DInt', output: 'F1', configurable: false, metric: 'euclidean', fractal: null }, { seed: -2147483648 }],
  [{ variant: 'cellular3DInt', output: 'F1*F2', configurable: false, metric: 'euclidean', fractal: 'fbm' }, { seed: 123456789, octaves: 2, lacunarity: 2, gain: 0.5 }],
];

test.each(CASES)('the snippet of %o %o draws what the renderer draws', (features, params) => {
  const gl = webgl2();
  target ??= createFloatTarget(gl, SIDE, SIDE);
  const view = { ramp: 'viridis', scale: 0.037, offset: [12.3, -4.56], jitter: 0.7, z: 1.25, contrast: 1.3, invert: false, ...features, ...params };
  const renderer = createCellularRenderer(gl, { variant: view.variant, output: view.output, ramp: view.ramp, configurable: features.configurable, metric: features.metric, fractal: features.fractal });
  renderer.render({ scale: view.scale, offset: view.offset, jitter: view.jitter, z: view.z, contrast: view.contrast, invert: view.invert, ...params, target });
  const expected = target.read();
  renderer.dispose();

  const program = createProgramFromSources(gl, { name: 'feature snippet', vertex: vertexSource, fragment: viewSnippetSource(view) });
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.viewport(0, 0, SIDE, SIDE);
  gl.useProgram(program);
  const vertexArray = gl.createVertexArray();
  gl.bindVertexArray(vertexArray);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  gl.bindVertexArray(null);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.deleteVertexArray(vertexArray);
  gl.deleteProgram(program);
  const pixels = target.read();
  expect(gl.getError()).toBe(gl.NO_ERROR);

  let max = 0;
  for (let n = 0; n < pixels.length; n++) max = Math.max(max, Math.abs(pixels[n] - expected[n]));
  expect(max, `${view.variant} ${features.configurable ? features.metric : ''} ${features.fractal ?? ''} snippet vs renderer: ${SIDE * SIDE} pixels, max |Δ| ${max.toExponential(2)}`).toBeLessThanOrEqual(TOLERANCE);
});
