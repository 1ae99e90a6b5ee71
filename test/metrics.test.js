// The metrics: the configurable searches' F1 is exact under each metric (the ring where
// needed), how often their F2 misses the true one, and that CELLULAR_METRIC leaves the
// plain functions alone.
import { describe, expect, test } from 'vitest';
import { createProgramFromSources, metrics } from '../src/index.js';
import { cellular2D, cellular3D, cellularPeriodic2D, cellularPeriodic3D } from '../src/generated/glsl.js';
import { vertexSource } from '../src/webgl/sources.js';
import { createFloatTarget } from '../src/webgl/float-target.js';
import * as cpu from '../src/cpu/index.js';
import { webgl1, webgl2 } from './gl.js';
import { randomPoints } from './random.js';

const COUNT = { 2: 20000, 3: 4000 };

describe.each([2, 3])('%dD search against brute force', (axes) => {
  const name = axes === 2 ? 'cellularPeriodic2D' : 'cellularPeriodic3D';
  test.each(Object.keys(metrics))('%s', (metric) => {
    const points = randomPoints(axes * 13, COUNT[axes], axes, 0, 200);
    let missF1 = 0;
    let missF2 = 0;
    let worstF1 = 0;
    let worstF2 = 0;
    for (let n = 0; n < COUNT[axes]; n++) {
      const p = Array.from(points.subarray(n * axes, (n + 1) * axes));
      const [f1, f2] = cpu[name](p, 1, { metric });
      const [t1, t2] = cpu.bruteForce(name, p, 1, { metric });
      // The fast search sees a subset of the brute force's points, with the same distances.
      expect(f1).toBeGreaterThanOrEqual(t1);
      expect(f2).toBeGreaterThanOrEqual(t2);
      if (f1 !== t1) missF1++;
      if (f2 !== t2) missF2++;
      worstF1 = Math.max(worstF1, f1 - t1);
      worstF2 = Math.max(worstF2, f2 - t2);
    }
    const summary = `${axes}D ${metric}, jitter 1: ${COUNT[axes]} points; F1 wrong at ${missF1} (max error ${worstF1.toFixed(4)}), F2 wrong at ${missF2} (max error ${worstF2.toFixed(4)})`;
    // F1 is exact under every metric: the search adds the ring beyond the block where a point
    // there could be nearer (README, Accuracy).
    expect(missF1, summary).toBe(0);
  });
});

test.each(['CELLULAR_MANHATTAN', 'CELLULAR_CHEBYSHEV'])('the configurable snippets compile as GLSL ES 1.00 under %s', (metric) => {
  const gl = webgl1();
  const fragment = `precision highp float;\n#define CELLULAR_METRIC ${metric}\n${cellularPeriodic2D}\n${cellularPeriodic3D}\nvoid main() {
  gl_FragColor = vec4(cellularPeriodic2D(gl_FragCoord.xy, vec2(4.0)), cellularPeriodic3D(gl_FragCoord.xyx, vec3(5.0), 3.0, 0.9));
}\n`;
  const shader = gl.createShader(gl.FRAGMENT_SHADER);
  gl.shaderSource(shader, fragment);
  gl.compileShader(shader);
  const ok = gl.getShaderParameter(shader, gl.COMPILE_STATUS);
  const log = gl.getShaderInfoLog(shader);
  gl.deleteShader(shader);
  expect(ok, log).toBe(true);
});

test('CELLULAR_METRIC does not reach the plain functions', () => {
  // Manhattan configurable functions and the plain ones in one shader: the plain ones still
  // draw Euclidean distances, value for value with the CPU reference.
  const gl = webgl2();
  const SIZE = 32;
  const fragment = [
    '#version 300 es',
    'precision highp float;',
    '#define CELLULAR_METRIC CELLULAR_MANHATTAN',
    cellularPeriodic2D,
    cellularPeriodic3D,
    cellular2D,
    cellular3D,
    'out vec4 color;',
    'void main() {',
    '  vec2 P = gl_FragCoord.xy / 8.0 - 1.0;',
    '  vec2 m = cellularPeriodic2D(P, vec2(289.0));',
    '  color = vec4(cellular2D(P), cellular3D(vec3(P, 0.25)).x, m.x);',
    '}',
  ].join('\n');
  const program = createProgramFromSources(gl, { vertex: vertexSource, fragment, name: 'metric leak' });
  const target = createFloatTarget(gl, SIZE, SIZE);
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.viewport(0, 0, SIZE, SIZE);
  gl.useProgram(program);
  const vertexArray = gl.createVertexArray();
  gl.bindVertexArray(vertexArray);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  gl.bindVertexArray(null);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  const pixels = target.read();
  let max = 0;
  let manhattanDiffers = 0;
  for (let y = 0; y < SIZE; y++) {
    for (let x = 0; x < SIZE; x++) {
      const [px, py] = [(x + 0.5) / 8 - 1, (y + 0.5) / 8 - 1];
      const at = (y * SIZE + x) * 4;
      const [f1, f2] = cpu.cellular2D([px, py]);
      max = Math.max(max, Math.abs(pixels[at] - f1), Math.abs(pixels[at + 1] - f2), Math.abs(pixels[at + 2] - cpu.cellular3D([px, py, 0.25])[0]));
      expect(pixels[at + 3]).toBe(cpu.cellularPeriodic2D([px, py], 1, { metric: 'manhattan' })[0]);
      if (pixels[at + 3] !== f1) manhattanDiffers++;
    }
  }
  target.dispose();
  gl.deleteVertexArray(vertexArray);
  gl.deleteProgram(program);
  expect(max, `plain functions beside CELLULAR_MANHATTAN: ${SIZE * SIZE} pixels, max |Δ| ${max.toExponential(2)}; Manhattan differs from Euclidean at ${manhattanDiffers}`).toBeLessThanOrEqual(1e-5);
  expect(manhattanDiffers).toBeGreaterThan(SIZE * SIZE * 0.9);
  expect(gl.getError()).toBe(gl.NO_ERROR);
});
