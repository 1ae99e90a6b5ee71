// The output mappings of the richer functions draw what the CPU reference computes, and an
// output that cannot read a function is refused by name.
import { afterAll, expect, test } from 'vitest';
import { createCellularRenderer, createFloatTarget, CellularError, catalogue, outputs, results } from '../src/index.js';
import * as cpu from '../src/cpu/index.js';
import { webgl2 } from './gl.js';

const SIDE = 48;
const TOLERANCE = 1e-5;
// A power-of-two scale keeps every pixel centre exact in float32, so GPU and CPU see one P.
const VIEW = { scale: 1 / 8, offset: [3, -7], z: 0.5, jitter: 0.9 };
let target;
afterAll(() => target?.dispose());

test('every function returns a known result type, each output reads floats its results have', () => {
  for (const { returns } of Object.values(catalogue)) {
    expect(Object.keys(results)).toContain(returns);
    for (const output of results[returns].outputs) expect(Object.keys(outputs)).toContain(output);
  }
  for (const [name, { reads }] of Object.entries(outputs)) {
    const readers = Object.values(results).filter((result) => reads.every((f) => result.floats.includes(f)));
    expect(readers.length, name).toBeGreaterThan(0);
  }
});

const pairs = Object.entries(catalogue)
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
      if (catalogue[variant].dimension === 3) P.push(VIEW.z);
      const want = cpu.outputValue(output, cpu[variant](P, VIEW.jitter));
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
