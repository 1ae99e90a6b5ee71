// The value analysis and the levels, in Node: the histogram counts every value once, the
// differences of A and B are counted as the GPU subtracts, and the levels follow the range.
import { expect, test } from 'vitest';
import { analysisSize, BINS, channel, differences, histogram, MAX_SAMPLES, statistics } from '../playground/analysis.js';
import { levelsOf } from '../playground/levels.js';
import { random } from './random.js';

const values = (count, next) => Float32Array.from({ length: count }, next);

test('the analysis grid keeps the view\'s aspect within MAX_SAMPLES', () => {
  for (const [width, height] of [[640, 360], [1170, 2532], [4096, 16], [100, 50]]) {
    const [w, h] = analysisSize(width, height);
    expect(w * h).toBeLessThanOrEqual(MAX_SAMPLES);
    expect(w <= width && h <= height).toBe(true);
    expect(Math.abs(w / h - width / height) / (width / height)).toBeLessThan(0.05 + 1 / h);
  }
});

test('the histogram counts each value once: in a bin, or below or above the range', () => {
  const next = random(7);
  const v = values(20_000, () => next() * 1.4 - 0.2);
  const h = histogram(v, 0, 1, BINS);
  expect(h.counts.reduce((a, b) => a + b, 0) + h.below + h.above).toBe(v.length);
  expect(h.below).toBe(v.filter((x) => x < 0).length);
  expect(h.above).toBe(v.filter((x) => x > 1).length);
  // Bin k holds [k / BINS, (k + 1) / BINS); the top one takes 1 itself.
  for (const k of [0, 17, BINS - 1]) expect(h.counts[k]).toBe(v.filter((x) => x >= k / BINS && (k === BINS - 1 ? x <= 1 : x < (k + 1) / BINS)).length);
});

test('statistics, differences and a read-back channel', () => {
  const a = Float32Array.of(0.25, 0.5, 1, 0.125);
  const b = Float32Array.of(0.25, 0.75, 1, 0);
  expect(statistics(a)).toEqual({ count: 4, low: 0.125, high: 1, mean: (0.25 + 0.5 + 1 + 0.125) / 4 });
  const d = differences(a, b);
  expect([...d.values]).toEqual([0, -0.25, 0, 0.125]);
  expect([d.differing, d.largest]).toEqual([2, 0.25]);
  expect([...channel(Float32Array.of(1, 0, 0, 1, 2, 0, 0, 1))]).toEqual([1, 2]);
});

test('levels: [0, 1], or the measured range when normalised; A − B symmetric about 0', () => {
  const range = { low: 0.2, high: 0.7 };
  expect(levelsOf({ mode: 'single', normalise: false }, range)).toEqual({ low: 0, high: 1, scale: 1 });
  expect(levelsOf({ mode: 'single', normalise: true }, range)).toEqual({ low: 0.2, high: 0.7, scale: 1 / (0.7 - 0.2) });
  expect(levelsOf({ mode: 'single', normalise: true }, null)).toEqual({ low: 0, high: 1, scale: 1 });
  expect(levelsOf({ mode: 'difference', normalise: false }, range)).toEqual({ low: -0.5, high: 0.5, scale: 1 });
  expect(levelsOf({ mode: 'difference', normalise: true }, { low: -0.1, high: 0.3 })).toEqual({ low: -0.3, high: 0.3, scale: 1 / 0.6 });
  // A flat field or no difference at all: shown mid-ramp, not divided by zero.
  expect(levelsOf({ mode: 'single', normalise: true }, { low: 0.4, high: 0.4 }).scale).toBe(1);
  expect(levelsOf({ mode: 'difference', normalise: true }, { low: 0, high: 0 })).toEqual({ low: -0.5, high: 0.5, scale: 1 });
});
