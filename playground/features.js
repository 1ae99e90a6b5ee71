// The renderer options and draw parameters of the configurable functions and fractal sums,
// from one noise's settings: only what its function can take, so that switching to a
// function without a configurable form keeps drawing. A fractal sum stops at the octave
// whose cells would be narrower than MIN_CELL_PIXELS: finer octaves only alias, and a
// ridged sum of many of them averages out to a flat grey.
import { catalogue, takesIntSeed } from '../src/index.js';

/** The narrowest cell, in target pixels, that an octave may have and still be drawn. */
export const MIN_CELL_PIXELS = 2;

/** The program's features: { configurable, metric, fractal }, and the exponent of a Minkowski metric. */
export function featuresOf({ variant, configurable, metric, minkowski, fractal }) {
  const tiled = configurable && Boolean(catalogue[variant].configurable);
  // The edge and gradient forms tile and take a seed, but keep the Euclidean metric.
  const drawnMetric = tiled && !catalogue[catalogue[variant].configurable].euclideanOnly ? metric : 'euclidean';
  return { configurable: tiled, metric: drawnMetric, ...(drawnMetric === 'minkowski' ? { minkowski } : {}), fractal: fractal === 'none' ? null : fractal };
}

/**
 * The octaves of the noise's fractal sum that are drawn on a target of `pixelsPerUnit`
 * pixels per noise unit: at most `octaves`, at least one.
 */
export function octavesDrawn({ octaves, lacunarity }, pixelsPerUnit) {
  if (lacunarity <= 1) return octaves; // every octave has the first one's cells
  const fitting = 1 + Math.floor(Math.log(pixelsPerUnit / MIN_CELL_PIXELS) / Math.log(lacunarity));
  return Math.min(octaves, Math.max(1, fitting));
}

/** The draw parameters the noise's features take, on a target of `pixelsPerUnit` pixels per noise unit. */
export function featureParams(noise, pixelsPerUnit) {
  const { configurable, fractal } = featuresOf(noise);
  const period = [noise.periodX, noise.periodY, noise.periodZ, noise.periodW].slice(0, catalogue[noise.variant].dimension);
  return {
    ...(configurable ? { period, seed: noise.seed } : takesIntSeed(noise.variant) ? { seed: noise.intSeed } : {}),
    ...(catalogue[noise.variant].parameter === 'smoothness' ? { smoothness: noise.smoothness } : {}),
    ...(fractal ? { octaves: octavesDrawn(noise, pixelsPerUnit), lacunarity: noise.lacunarity, gain: noise.gain } : {}),
  };
}
