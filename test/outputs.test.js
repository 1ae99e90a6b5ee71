// The output mappings of the richer functions draw what the CPU reference computes, and an
// output that cannot read a function is refused by name.
import { afterAll, expect, test } from 'vitest';
import { createCellularRenderer, createFloatTarget, CellularError, variants, outputs, results } from '../src/index.js';
import * as cpu from '../src/cpu/index.js';
import { webgl2 } from './gl.js';

const SIDE = 48;
const TOLERANCE = 1e-5;
// A power-of-two scale keeps every pixel centre exact in float32, so GPU and CPU see one P.
const VIEW = { scale: 1 / 8, offset: [3, -7], z: 0.5, jitter: 0.9 };
let target;
afterAll(() => target?.dispose());

// Lambert shading of F1 as a height field, as glsl/program/outputs.glsl computes it.
function shade([gx, gy]) {
  const n = [-0.5 * gx, -0.5 * gy, 1];
  const light = [-1, 1, 1.5];
  const dot = n[0] * light[0] + n[1] * light[1] + n[2] * light[2];
  return Math.max(dot / Math.hypot(...n) / Math.hypot(...light), 0);
}

const mapping = {
  F1: (r) => r.F[0],
  F2: (r) => r.F[1],
  'F2-F1': (r) => r.F[1] - r.F[0],
  'F1*F2': (r) => r.F[0] * r.F[1],
  value: (r) => r,
  'cell value': (r) => r.value[0],
  shaded: (r) => shade(r.gradF1),
};

test('every variant returns a known result type, and this test knows each output', () => {
  for (const { returns } of Object.values(variants)) {
    expect(Object.keys(results)).toContain(returns);
    for (const output of results[returns].outputs) expect(Object.keys(outputs)).toContain(output);
  }
  expect(Object.keys(mapping).sort()).toEqual(Object.keys(outputs).sort());
});

const pairs = Object.entries(variants)
  .filter(([, { returns }]) => returns !== 'vec2')
  .flatMap(([variant, { returns }]) => results[returns].outputs.map((output) => [variant, output]));

test.each(pairs)('%s through %s matches the CPU', (variant, output) => {
  const gl = webgl2();
  target ??= createFloatTarget(gl, SIDE, SIDE);
  const renderer = createCellularRenderer(gl, { variant, output });
  renderer.render({ ...VIEW, target });
  const pixels = target.read();
  renderer.dispose();
  expect(gl.getError()).toBe(gl.NO_ERROR);
  let max = 0;
  for (let y = 0; y < SIDE; y++) {
    for (let x = 0; x < SIDE; x++) {
      const P = [(x + 0.5) * VIEW.scale + VIEW.offset[0], (y + 0.5) * VIEW.scale + VIEW.offset[1]];
      if (variants[variant].is3D) P.push(VIEW.z);
      const want = mapping[output](cpu[variant](P, VIEW.jitter));
      max = Math.max(max, Math.abs(pixels[(y * SIDE + x) * 4] - want));
    }
  }
  expect(max).toBeLessThanOrEqual(TOLERANCE);
});

test('an output that cannot read the function is refused, naming those that can', () => {
  const gl = webgl2();
  expect(() => createCellularRenderer(gl, { variant: 'cellular2D', output: 'cell value' })).toThrow(CellularError);
  expect(() => createCellularRenderer(gl, { variant: 'cellular2DEdge', output: 'F1' })).toThrow(
    /output "F1" cannot show cellular2DEdge \(it returns float\); use one of value/,
  );
});
