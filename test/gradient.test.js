// cellular2DGrad and cellular3DGrad: the analytic gradients against central differences of
// the CPU reference away from cell borders, and the same on the GPU as on the CPU.
import { afterAll, describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { f32 } from '../src/cpu/float32.js';
import { webgl2 } from './gl.js';
import { takesRing } from './ring-taken.js';
import { randomPoints } from './random.js';
import { exactEdge } from './voronoi.js';
import { compare, disposeSamplers, expectAgreement, pointsAround, sampler } from './gpu-compare.js';

const TOLERANCE = 1e-5;
const JITTERS = [0.5, 1];
afterAll(disposeSamplers);

const u = 2 ** -24; // float32's unit roundoff
const H = 4e-3; // the finite-difference step
const F_MIN = 0.25; // points nearer a feature point than this are left out (F''' grows as 1/F^2)

// How far a central difference of the float32 F can be from the true derivative, and the
// analytic gradient from it, in d dimensions:
// - F itself: each component of P - point is within 6u (three roundings under 2u, see
//   test/edge.test.js), the squares, sums and sqrt add (d + 1) u relative with F < 1.8:
//   delta = (6 sqrt(d) + 1.8 (d + 1)) u.
// - the difference quotient: 2 delta / (2h) from rounding, plus h^2 / 6 max|F'''| from the
//   step; along an axis F = sqrt(t^2 + s^2) has |F'''| = 3 t s^2 / F^5 <= 2 / (sqrt(3) F^2).
// - the analytic gradient (P - point) / F: 6u sqrt(d) + delta over F, and one rounding.
function gradientBound(d) {
  const delta = (6 * Math.sqrt(d) + 1.8 * (d + 1)) * u;
  const r = F_MIN - H;
  return delta / H + ((H * H) / 6) * (2 / (Math.sqrt(3) * r * r)) + (6 * Math.sqrt(d) * u + delta) / F_MIN + u;
}

const cases = [
  ['cellular2DGrad', 'cellular2D', 2, 3000],
  ['cellular3DGrad', 'cellular3D', 3, 1000],
];

describe.each(cases)('%s', (variant, plain, components, count) => {
  const points = randomPoints(components * 59, count, components, 0, 100);
  const point = (n) => Array.from(points.subarray(n * components, (n + 1) * components));

  test(`F equals ${plain} bit for bit, and the gradients are unit vectors`, () => {
    let worst = 0;
    for (let n = 0; n < count; n++) {
      const { F, gradF1, gradF2 } = cpu[variant](point(n), 1);
      if (takesRing(variant, point(n), 1)) expect(F[0]).toBe(cpu.bruteForce(plain, point(n), 1)[0]);
      else expect(F).toEqual(cpu[plain](point(n), 1));
      for (const g of [gradF1, gradF2]) worst = Math.max(worst, Math.abs(Math.hypot(...g) - 1));
    }
    // |P - point| / F = 1 up to the (d + 1) u of F's sums and sqrt, and d divisions.
    expect(worst).toBeLessThanOrEqual((2 * components + 2) * u);
  });

  test('matches central differences of F1 and F2 away from cell borders', () => {
    const bound = gradientBound(components);
    let worst = 0;
    let used = 0;
    for (let n = 0; n < count; n++) {
      const p = point(n);
      // Over the stencil every distance moves by at most H, so gaps above 2H keep the
      // nearest and second-nearest points the same ones.
      const { F } = exactEdge(p, 1, 1);
      if (F[0] < F_MIN || F[1] - F[0] <= 2 * H || F[2] - F[1] <= 2 * H) continue;
      used++;
      const { gradF1, gradF2 } = cpu[variant](p, 1);
      for (let axis = 0; axis < components; axis++) {
        const plus = p.slice();
        const minus = p.slice();
        plus[axis] = f32(p[axis] + H);
        minus[axis] = f32(p[axis] - H);
        const [f1Plus, f2Plus] = cpu[plain](plus, 1);
        const [f1Minus, f2Minus] = cpu[plain](minus, 1);
        const step = plus[axis] - minus[axis];
        worst = Math.max(worst, Math.abs((f1Plus - f1Minus) / step - gradF1[axis]), Math.abs((f2Plus - f2Minus) / step - gradF2[axis]));
      }
    }
    const summary = `${variant}: ${used} of ${count} points away from borders, max |difference quotient - gradient| ${worst.toExponential(2)} (bound ${bound.toExponential(2)})`;
    expect(used, summary).toBeGreaterThan(count / 4);
    expect(worst, summary).toBeLessThanOrEqual(bound);
  });

  // Points: 4,096 a case, not the default 65,536. F1 and F2 here are the plain function's
  // bit for bit (asserted below, and on the CPU above), and the plain function is compared
  // at the default count in gpu-vs-cpu.test.js; these cases add the other floats, which a
  // point's two draws and a CPU result object make dearer: at 65,536 points these 8 tests take
  // about 9 s on llvmpipe instead of 1.4 s.
  test.each([0, -289, 1e4, 1e5])(`on the GPU: matches the CPU around %d, and F equals the GPU's ${plain} bit for bit`, (centre) => {
    const gl = webgl2();
    for (const jitter of JITTERS) {
      const near = pointsAround(components * 173 + Math.abs(centre) + jitter * 10, components, centre, 4096);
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
