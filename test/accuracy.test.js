// npm run accuracy covers every function of the catalogue, and its counts react to
// real errors: a small run, checked against what the exact-F1 argument predicts.
import { expect, test } from 'vitest';
import { catalogue } from '../src/catalogue.js';
import { exactOf, formatTable, hasDistances, measure } from '../bench/accuracy.js';

test('every function that returns F1 and F2 has a brute force over its own feature points', () => {
  const missing = Object.keys(catalogue).filter((variant) => hasDistances(variant) && !exactOf(variant));
  expect(missing, 'add their layouts to exactCellular2D/3D (or the Int ones) in src/cpu').toEqual([]);
});

test('counts errors where they exist and none where F1 is exact', { timeout: 60000 }, () => {
  const reference = measure('cellular2x2', 1, 20000);
  const exact = measure('cellular2x2Exact', 7 / 12, 20000);
  expect(reference.f1Wrong).toBeGreaterThan(0);
  expect(reference.f1MaxError).toBeGreaterThan(1e-3);
  expect(exact.f1Wrong).toBe(0);
  expect(exact.f2Wrong).toBeGreaterThan(0);
  const table = formatTable([{ variant: 'cellular2x2', jitter: 1, ...reference }]);
  expect(table).toMatch(/^function\s+jitter\s+F1 wrong/);
  expect(table).toMatch(/cellular2x2\s+1\s+\d/);
});
