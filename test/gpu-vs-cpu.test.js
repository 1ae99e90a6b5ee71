// The GPU and the CPU reference, fed the same float32 points, agree on F1 and F2.
import { afterAll, describe, expect, test } from 'vitest';
import { createCellularSampler, catalogue } from '../src/index.js';
import * as cpu from '../src/cpu/index.js';
import { webgl2 } from './gl.js';
import { randomPoints } from './random.js';

const SIDE = 256;
const TOLERANCE = 1e-5;
const CENTRES = [0, 289, -289, 1e4, 1e5];
const HALF_WIDTH = 8; // cells on each side of the centre

const samplers = {};
afterAll(() => Object.values(samplers).forEach((s) => s.dispose()));

// The functions that return vec2(F1, F2); the richer ones have their own tests.
const distanceVariants = Object.keys(catalogue).filter((name) => catalogue[name].returns === 'vec2');

describe.each(distanceVariants)('%s on the GPU matches the CPU reference', (variant) => {
  const { dimension: components, defaultJitter } = catalogue[variant];
  const jitters = [...new Set([0, 0.5, defaultJitter, 1])];
  const cases = CENTRES.flatMap((centre) => jitters.map((jitter) => [centre, jitter]));

  test.each(cases)('around %d, jitter %d', (centre, jitter) => {
    const gl = webgl2();
    samplers[variant] ??= createCellularSampler(gl, { variant });
    const points = randomPoints(Math.abs(centre) * 7 + jitter * 1000 + components, SIDE * SIDE, components, centre, HALF_WIDTH);
    const gpu = samplers[variant].sample(points, { jitter });
    expect(gl.getError()).toBe(gl.NO_ERROR);

    let maxF1 = 0;
    let maxF2 = 0;
    for (let n = 0; n < SIDE * SIDE; n++) {
      const p = points.subarray(n * components, (n + 1) * components);
      const [f1, f2] = cpu[variant](p, jitter);
      maxF1 = Math.max(maxF1, Math.abs(gpu[2 * n] - f1));
      maxF2 = Math.max(maxF2, Math.abs(gpu[2 * n + 1] - f2));
    }
    const summary = `${variant} around ${centre}, jitter ${jitter}: ${SIDE * SIDE} points, max |ΔF1| ${maxF1.toExponential(2)}, max |ΔF2| ${maxF2.toExponential(2)}`;
    expect(maxF1, summary).toBeLessThanOrEqual(TOLERANCE);
    expect(maxF2, summary).toBeLessThanOrEqual(TOLERANCE);
  });
});
