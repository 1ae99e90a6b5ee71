// The 2x2 and 2x2x2 searches picked by quadrant find the exact F1 at every jitter up to
// their bound (7/12 in 2D, 42/107 in 3D; the argument is in their GLSL headers), and not
// above it. "Exact" is bit for bit: the fast search and the brute force compute each
// point's distance the same way, so a missed nearest point shows as any difference.
// The reference cellular2x2x2 is in the list too: its points sit symmetrically about each
// cube's lower corner, and the 8 corners it searches always surround P, so the same
// argument, and the same bound, holds for it.
import { describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { catalogue } from '../src/catalogue.js';
import { randomPoints } from './random.js';

const BOUND_2D = 7 / 12;
const BOUND_3D = 42 / 107;
const cases = [
  ['cellular2x2Exact', BOUND_2D],
  ['cellular2x2x2Exact', BOUND_3D],
  ['cellular2x2ExactInt', BOUND_2D],
  ['cellular2x2x2ExactInt', BOUND_3D],
  ['cellular2x2x2', BOUND_3D],
  ['cellular2x2x2Int', BOUND_3D],
];

/** How many of n random points get an F1 other than the brute force's. */
function wrongF1(variant, jitter, n, seed) {
  const components = catalogue[variant].dimension;
  const fast = cpu[variant];
  const points = randomPoints(seed, n, components, 0, 1000);
  let wrong = 0;
  for (let i = 0; i < components * n; i += components) {
    const p = Array.from(points.subarray(i, i + components));
    if (fast(p, jitter)[0] !== cpu.bruteForce(variant, p, jitter)[0]) wrong++;
  }
  return wrong;
}

test.each(cases.filter(([variant]) => variant.includes('Exact')))('%s defaults to its bound', (variant, bound) => {
  expect(catalogue[variant].defaultJitter).toBe(bound);
});

describe.each(cases)('%s', (variant, bound) => {
  test('F1 is exact on 10^6 random points at the bound', { timeout: 120000 }, () => {
    const wrong = wrongF1(variant, bound, 1e6, 61);
    console.log(`${variant}, jitter ${bound.toFixed(4)} (the bound): ${wrong} wrong F1 in 10^6 points`);
    expect(wrong).toBe(0);
  });

  test.each([0.25, bound / 2])('F1 is exact on 10^5 random points at jitter %d', { timeout: 60000 }, (jitter) => {
    expect(wrongF1(variant, jitter, 1e5, 67)).toBe(0);
  });

  test('F1 is wrong at some points at jitter 1, above the bound', { timeout: 60000 }, () => {
    const wrong = wrongF1(variant, 1, 1e5, 71);
    console.log(`${variant}, jitter 1: ${wrong} wrong F1 in 10^5 points`);
    expect(wrong).toBeGreaterThan(0);
  });
});
