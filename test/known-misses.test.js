// Points where a function's F1 is not the true F1, found by an independent float64 brute
// force: kept so that no document calls these functions exact again. The reference code
// returns the same values at these points.
import { expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';

test('cellular3D at jitter 1: a point two cubes away is nearer than the 3x3x3 block finds', () => {
  const P = [56.01984405517578, 66.118560791015625, 99.85386657714844];
  const [F1] = cpu.cellular3D(P, 1);
  const [trueF1] = cpu.bruteForce('cellular3D', P, 1);
  // The independent check found F1 1.10190749 against a true 1.1003761 (float64).
  expect(F1).toBeCloseTo(1.1019075, 6);
  expect(trueF1).toBeCloseTo(1.100376, 5);
  expect(F1 - trueF1).toBeGreaterThan(1e-3);
  // The edge distance inherits the wrong nearest point: it comes out negative.
  expect(cpu.cellular3DEdge(P, 1)).toBeLessThan(0);
});

test('cellular2DInt at jitter 1: a point two cells away is nearer than the 3x3 block finds', () => {
  const P = { cell: [-841220263, 293161120], fraction: [0.993475616, 0.112638317] };
  const [F1] = cpu.cellular2DInt(P, 1);
  const [trueF1] = cpu.bruteForce('cellular2DInt', P, 1);
  expect(F1).toBeCloseTo(1.1013139, 6);
  expect(trueF1).toBeCloseTo(1.0838423, 6);
  expect(F1 - trueF1).toBeGreaterThan(1e-2);
});
