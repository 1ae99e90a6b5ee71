// Every output mapping renders every function it can read; the others are refused by name.
import { afterAll, expect, test } from 'vitest';
import { createCellularRenderer, createFloatTarget, CellularError, variants, outputs, results } from '../src/index.js';
import { webgl2 } from './gl.js';

const SIDE = 32;
let target;
afterAll(() => target?.dispose());

test('every variant returns a known result type whose outputs exist', () => {
  for (const { returns } of Object.values(variants)) {
    expect(Object.keys(results)).toContain(returns);
    for (const output of results[returns].outputs) expect(Object.keys(outputs)).toContain(output);
  }
});

const pairs = Object.entries(variants)
  .filter(([, { returns }]) => returns !== 'vec2')
  .flatMap(([variant, { returns }]) => results[returns].outputs.map((output) => [variant, output]));

test.each(pairs)('%s through %s renders finite values that vary', (variant, output) => {
  const gl = webgl2();
  target ??= createFloatTarget(gl, SIDE, SIDE);
  const renderer = createCellularRenderer(gl, { variant, output });
  renderer.render({ target, scale: 1 / 8, offset: [3, -7], z: 0.5 });
  const pixels = target.read();
  renderer.dispose();
  expect(gl.getError()).toBe(gl.NO_ERROR);
  const values = pixels.filter((_, n) => n % 4 === 0);
  expect(values.every(Number.isFinite)).toBe(true);
  expect(Math.max(...values) - Math.min(...values)).toBeGreaterThan(0.05);
});

test('an output that cannot read the function is refused, naming those that can', () => {
  const gl = webgl2();
  expect(() => createCellularRenderer(gl, { variant: 'cellular2D', output: 'cell value' })).toThrow(CellularError);
  expect(() => createCellularRenderer(gl, { variant: 'cellular2DEdge', output: 'F1' })).toThrow(
    /output "F1" cannot show cellular2DEdge \(it returns float\); use one of value/,
  );
});
