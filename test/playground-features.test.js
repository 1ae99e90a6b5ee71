// The playground asks the renderer only for what the current function can take.
import { expect, test } from 'vitest';
import { featureParams, featuresOf } from '../playground/features.js';
import { defaults, settingsFromHash } from '../playground/settings.js';

test('the configurable form, its metric and its parameters only where the function has one', () => {
  const tiled = { ...defaults, configurable: true, metric: 'chebyshev', periodX: 6, periodY: 4, periodZ: 3, seed: 5 };
  expect(featuresOf({ ...tiled, variant: 'cellular2D' })).toEqual({ configurable: true, metric: 'chebyshev', fractal: null });
  expect(featureParams({ ...tiled, variant: 'cellular2D' })).toEqual({ period: [6, 4], seed: 5 });
  expect(featureParams({ ...tiled, variant: 'cellular3D' })).toEqual({ period: [6, 4, 3], seed: 5 });
  expect(featuresOf({ ...tiled, variant: 'cellular2x2' })).toEqual({ configurable: false, metric: 'euclidean', fractal: null });
  expect(featureParams({ ...tiled, variant: 'cellular2x2' })).toEqual({});
});

test('a fractal sum over any function, with its three parameters', () => {
  const summed = { ...defaults, variant: 'cellular2DEdge', output: 'value', fractal: 'ridged', octaves: 6, lacunarity: 2.5, gain: 0.4 };
  expect(featuresOf(summed).fractal).toBe('ridged');
  expect(featureParams(summed)).toEqual({ octaves: 6, lacunarity: 2.5, gain: 0.4 });
});

test('the hash takes the new settings, and refuses a fractional period, seed or octave count', () => {
  const { settings, ignored } = settingsFromHash('#configurable=1&metric=manhattan&periodX=7&seed=3&fractal=fbm&octaves=5&gain=0.7');
  expect(settings).toMatchObject({ configurable: true, metric: 'manhattan', periodX: 7, seed: 3, fractal: 'fbm', octaves: 5, gain: 0.7 });
  expect(ignored).toEqual([]);
  expect(settingsFromHash('#periodX=2.5&seed=17&octaves=1.5&metric=taxicab&fractal=turbulence').ignored).toEqual(['periodX', 'seed', 'octaves', 'metric', 'fractal']);
});
