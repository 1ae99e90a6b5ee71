// The brute-force GLSL (cellular2DBruteForce, cellular3DBruteForce) matches the CPU's exact search, and the 3x3
// functions' F1 matches its F1: the bench's "exact" rows compute what they claim. This file is
// where the brute forces are compared with the CPU (gpu-vs-cpu.test.js leaves them out):
// through the sampler at random points, and drawn as the bench draws them.
import { afterAll, describe, expect, test } from 'vitest';
import { catalogue, createFloatTarget, createProgramFromSources } from '../src/index.js';
import * as snippets from '../src/generated/glsl.js';
import { vertexSource } from '../src/webgl/sources.js';
import * as cpu from '../src/cpu/index.js';
import { benchFragment } from '../bench/gpu-programs.js';
import { webgl2 } from './gl.js';
import { compare, disposeSamplers, expectAgreement, pointsAround } from './gpu-compare.js';

const SIDE = 64;
const SCALE = 1 / 16; // a power of two: P = pixel centre × scale + offset rounds once, as on the CPU
const TOLERANCE = 1e-5;
const Z = 0.375;
const f32 = Math.fround;

let target;
afterAll(() => target?.dispose());
afterAll(disposeSamplers);

// Through the sampler, as gpu-vs-cpu.test.js compares the noise functions: the same centres,
// jitters and the default point count: the 3D brute force searches 125 cells a point, yet
// a case takes 0.3 to 0.7 s on a two-core machine (most of it the CPU reference), which
// 30 cases can afford.
const bruteForces = Object.keys(catalogue).filter((name) => catalogue[name].role === 'brute force');
describe.each(bruteForces)('%s on the GPU matches the CPU reference', (variant) => {
  const { dimension: components, defaultJitter } = catalogue[variant];
  const cases = [0, 289, -289, 1e4, 1e5].flatMap((centre) => [...new Set([0, 0.5, defaultJitter, 1])].map((jitter) => [centre, jitter]));
  test.each(cases)('around %d, jitter %d', (centre, jitter) => {
    const points = pointsAround(Math.abs(centre) * 7 + jitter * 1000 + components, components, centre);
    expectAgreement(compare(webgl2(), variant, points, { jitter }), `${variant} around ${centre}, jitter ${jitter}`, TOLERANCE);
  });
});

/** vec4(F1, F2, 0, 1) of `call` at every pixel of the target. */
function render(source, call, is3D, offset, jitter) {
  const gl = webgl2();
  target ??= createFloatTarget(gl, SIDE, SIDE);
  const fragment = benchFragment({ source, is3D, value: call, defines: ['#define CELLULAR_COLOR(value) vec4(value, 0.0, 1.0)'] });
  const program = createProgramFromSources(gl, { vertex: vertexSource, fragment, name: call });
  const vertexArray = gl.createVertexArray();
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.viewport(0, 0, SIDE, SIDE);
  gl.useProgram(program);
  gl.uniform1f(gl.getUniformLocation(program, 'u_scale'), SCALE);
  gl.uniform2f(gl.getUniformLocation(program, 'u_offset'), offset, offset);
  gl.uniform1f(gl.getUniformLocation(program, 'u_jitter'), jitter);
  gl.uniform1f(gl.getUniformLocation(program, 'u_z'), Z);
  gl.bindVertexArray(vertexArray);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  gl.bindVertexArray(null);
  gl.deleteVertexArray(vertexArray);
  gl.deleteProgram(program);
  const pixels = target.read();
  expect(gl.getError()).toBe(gl.NO_ERROR);
  return pixels;
}

// Each function with a GLSL brute force over its points, and that brute force.
const pairs = Object.keys(catalogue)
  .filter((fast) => catalogue[fast].bruteForce !== null)
  .map((fast) => [catalogue[fast].bruteForce, snippets[catalogue[fast].bruteForce], fast, snippets[fast], catalogue[fast].dimension === 3]);

describe.each(pairs)('%s on the GPU', (name, source, fast, fastSource, is3D) => {
  const exact = (p, jitter) => cpu.bruteForce(name, p, jitter);
  const cases = [0, 289, -289, 1e4].flatMap((offset) => [0.5, 1].map((jitter) => [offset, jitter]));

  test.each(cases)('matches the CPU brute force from offset %d, jitter %d', (offset, jitter) => {
    const gpu = render(source, `${name}(P, jitter)`, is3D, offset, jitter);
    let max = 0;
    for (let n = 0; n < SIDE * SIDE; n++) {
      const x = f32(((n % SIDE) + 0.5) * SCALE + offset);
      const y = f32((Math.floor(n / SIDE) + 0.5) * SCALE + offset);
      const [f1, f2] = exact(is3D ? [x, y, Z] : [x, y], jitter);
      max = Math.max(max, Math.abs(gpu[4 * n] - f1), Math.abs(gpu[4 * n + 1] - f2));
    }
    expect(max, `${name} from ${offset}, jitter ${jitter}: ${SIDE * SIDE} pixels, max |ΔF| ${max.toExponential(2)}`).toBeLessThanOrEqual(TOLERANCE);
  });

  test('gives the 3x3 function\'s F1 exactly, and an F2 never larger', () => {
    const both = `${fastSource}\n${source}`;
    const a = render(both, `${name}(P, jitter)`, is3D, 3.25, 1);
    const b = render(both, `${fast}(P, jitter)`, is3D, 3.25, 1);
    for (let n = 0; n < SIDE * SIDE; n++) {
      expect(a[4 * n]).toBe(b[4 * n]);
      expect(a[4 * n + 1]).toBeLessThanOrEqual(b[4 * n + 1]);
    }
  });
});
