// The float64 fast path agrees with the float32 reference to FAST_AGREEMENT.
import { describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { catalogue } from '../src/catalogue.js';
import { randomPoints } from './random.js';

const POINTS = 20000;
const CENTRES = [0, 289, -289, 1e4, 1e5];
const HALF_WIDTH = 8;

describe.each(Object.keys(cpu.fastFunctions))('fast %s agrees with the float32 reference', (variant) => {
  const { dimension: components, defaultJitter } = catalogue[variant];
  const fast = cpu.fastFunctions[variant];
  const cases = CENTRES.flatMap((centre) => [...new Set([0, 0.5, defaultJitter, 1])].map((jitter) => [centre, jitter]));

  test.each(cases)('around %d, jitter %d', (centre, jitter) => {
    const points = randomPoints(Math.abs(centre) * 3 + jitter * 100 + components, POINTS, components, centre, HALF_WIDTH);
    let max = 0;
    for (let n = 0; n < POINTS; n++) {
      const p = points.subarray(n * components, (n + 1) * components);
      const [r1, r2] = cpu[variant](p, jitter);
      const [f1, f2] = fast(p, jitter);
      max = Math.max(max, Math.abs(f1 - r1), Math.abs(f2 - r2));
    }
    expect(max, `fast ${variant} around ${centre}, jitter ${jitter}: ${POINTS} points, max |ΔF| ${max.toExponential(2)}`).toBeLessThanOrEqual(cpu.FAST_AGREEMENT);
  });
});
