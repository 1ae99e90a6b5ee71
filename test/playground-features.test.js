// The playground asks the renderer only for what the current function can take, and a
// fractal sum stops at the first octave whose cells would be under MIN_CELL_PIXELS wide.
import { expect, test } from 'vitest';
import { featureParams, featuresOf, MIN_CELL_PIXELS, octavesDrawn } from '../playground/features.js';
import { defaults, freshSettings } from '../playground/settings.js';

const PIXELS_PER_UNIT = 48;

test('the configurable form, its metric and its parameters only where the function has one', () => {
  const tiled = { ...defaults, configurable: true, metric: 'chebyshev', periodX: 6, periodY: 4, periodZ: 3, periodW: 2, seed: 5 };
  expect(featuresOf({ ...tiled, variant: 'cellular2D' })).toEqual({ configurable: true, metric: 'chebyshev', fractal: null });
  expect(featureParams({ ...tiled, variant: 'cellular2D' }, PIXELS_PER_UNIT)).toEqual({ period: [6, 4], seed: 5 });
  expect(featureParams({ ...tiled, variant: 'cellular3D' }, PIXELS_PER_UNIT)).toEqual({ period: [6, 4, 3], seed: 5 });
  expect(featureParams({ ...tiled, variant: 'cellular4D' }, PIXELS_PER_UNIT)).toEqual({ period: [6, 4, 3, 2], seed: 5 });
  expect(featuresOf({ ...tiled, variant: 'cellular2x2' })).toEqual({ configurable: false, metric: 'euclidean', fractal: null });
  expect(featureParams({ ...tiled, variant: 'cellular2x2' }, PIXELS_PER_UNIT)).toEqual({});
});

test('a fractal sum over any function, with its three parameters', () => {
  const summed = { ...defaults, variant: 'cellular2DEdge', output: 'value', fractal: 'ridged', octaves: 3, lacunarity: 2.5, gain: 0.4 };
  expect(featuresOf(summed).fractal).toBe('ridged');
  expect(featureParams(summed, PIXELS_PER_UNIT)).toEqual({ octaves: 3, lacunarity: 2.5, gain: 0.4 });
});

test('octaves finer than MIN_CELL_PIXELS are not drawn; the finest drawn one is not', () => {
  for (const lacunarity of [1.5, 2, 3.7]) {
    for (const pixels of [4, 48, 300, 2000]) {
      const noise = { ...freshSettings(), fractal: 'ridged', octaves: 12, lacunarity };
      const drawn = octavesDrawn(noise, pixels);
      const cellOf = (octave) => pixels / lacunarity ** octave; // octave 0 is the first
      expect(cellOf(drawn - 1), `lacunarity ${lacunarity}, ${pixels} px per unit`).toBeGreaterThanOrEqual(MIN_CELL_PIXELS * (1 - 1e-12));
      if (drawn < noise.octaves) expect(cellOf(drawn)).toBeLessThan(MIN_CELL_PIXELS);
      expect(featureParams(noise, pixels).octaves).toBe(drawn);
    }
  }
  // Never none, and no cut where every octave has the same cells.
  expect(octavesDrawn({ octaves: 5, lacunarity: 2 }, 0.5)).toBe(1);
  expect(octavesDrawn({ octaves: 5, lacunarity: 1 }, 0.5)).toBe(5);
});
