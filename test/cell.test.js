// cellular2DCell and cellular3DCell: the plain functions' F1 and F2 bit for bit, the nearest
// two feature points and a per-cell value, the same on the GPU as on the CPU reference.
import { afterAll, describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { webgl2 } from './gl.js';
import { takesRing } from './ring-taken.js';
import { randomPoints } from './random.js';
import { compare, disposeSamplers, expectAgreement, pointsAround, sampler } from './gpu-compare.js';

const TOLERANCE = 1e-5;
const JITTERS = [0.5, 1];
afterAll(disposeSamplers);

const cases = [
  ['cellular2DCell', 'cellular2D', 2],
  ['cellular3DCell', 'cellular3D', 3],
];

describe.each(cases)('%s', (variant, plain, components) => {
  const points = randomPoints(components * 31, 4096, components, 0, 300);
  const point = (n) => points.subarray(n * components, (n + 1) * components);
  const count = points.length / components;

  test(`F equals ${plain} bit for bit on the CPU where no ring is taken, the brute force's F1 where one is`, () => {
    for (const jitter of JITTERS) {
      for (let n = 0; n < count; n++) {
        const { F } = cpu[variant](point(n), jitter);
        if (takesRing(variant, point(n), jitter)) expect(F[0]).toBe(cpu.bruteForce(plain, point(n), jitter)[0]);
        else expect(F).toEqual(cpu[plain](point(n), jitter));
      }
    }
  });

  test('the nearest and second points lie at distances F1 and F2 from P', () => {
    // Positions are floor(P) + an offset below 2 in size, rounded once: |P| < 512 keeps
    // that rounding within 2^-15, and the distance is then within that of F.
    let worst = 0;
    for (let n = 0; n < count; n++) {
      const p = point(n);
      const { F, nearest, second } = cpu[variant](p, 1);
      const distance = (q) => Math.hypot(...q.map((v, axis) => v - p[axis]));
      worst = Math.max(worst, Math.abs(distance(nearest) - F[0]), Math.abs(distance(second) - F[1]));
    }
    expect(worst, `${variant}: ${count} points, max | |P - point| - F | ${worst.toExponential(2)}`).toBeLessThan(2 ** -15 * Math.sqrt(components));
  });

  test('the cell value lies in [0, 1), is fixed per cell, and repeats with period 289', () => {
    const byPoint = new Map();
    for (let n = 0; n < count; n++) {
      const p = point(n);
      const { nearest, value } = cpu[variant](p, 1);
      expect(value[0]).toBeGreaterThanOrEqual(0);
      expect(value[0]).toBeLessThan(1);
      // Every P whose nearest point is the same point sees the same value.
      const key = nearest.join();
      if (byPoint.has(key)) expect(value[0]).toBe(byPoint.get(key));
      byPoint.set(key, value[0]);
      const shifted = Array.from(p, (v, axis) => (axis === 0 ? Math.round(v) + 289.25 : Math.round(v) + 0.25));
      const unshifted = shifted.map((v, axis) => (axis === 0 ? v - 289 : v));
      expect(cpu[variant](shifted, 1).value).toEqual(cpu[variant](unshifted, 1).value);
    }
    // 4096 random points in 600^d cells fall in many distinct cells, so a value that did not
    // depend on the cell would show: the values spread over most of [0, 1).
    const values = [...byPoint.values()];
    expect(Math.max(...values) - Math.min(...values)).toBeGreaterThan(0.9);
  });

  // Points: 4,096 a case, not the default 65,536. F1 and F2 here are the plain function's
  // bit for bit (asserted below, and on the CPU above), and the plain function is compared
  // at the default count in gpu-vs-cpu.test.js; these cases add the other floats, which a
  // point's two or three draws and a CPU result object make dearer: at 65,536 points these 8 tests take
  // about 9 s on llvmpipe instead of 1.4 s.
  test.each([0, -289, 1e4, 1e5])(`on the GPU: matches the CPU around %d, and F equals the GPU's ${plain} bit for bit`, (centre) => {
    const gl = webgl2();
    for (const jitter of JITTERS) {
      const near = pointsAround(components * 131 + Math.abs(centre) + jitter * 10, components, centre, 4096);
      const comparison = compare(gl, variant, near, { jitter });
      expectAgreement(comparison, `${variant} around ${centre}, jitter ${jitter}`, TOLERANCE);

      const { gpu, floats, count } = comparison;
      const plainGpu = sampler(gl, plain).sample(near, { jitter });
      let differing = 0;
      for (let n = 0; n < count; n++) {
        if (takesRing(variant, near.subarray(n * components, (n + 1) * components), jitter)) continue;
        if (gpu[n * floats.length] !== plainGpu[2 * n] || gpu[n * floats.length + 1] !== plainGpu[2 * n + 1]) differing++;
      }
      expect(differing, `${variant} around ${centre}, jitter ${jitter}: F differs from the GPU's ${plain} at ${differing} of ${count} points`).toBe(0);
    }
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});
