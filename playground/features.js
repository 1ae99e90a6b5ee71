// The renderer options and draw parameters of the configurable functions and fractal sums,
// from the settings: only what the current function can take, so that switching to a
// function without a configurable form keeps drawing.
import { catalogue } from '../src/index.js';

/** The program's features: { configurable, metric, fractal }. */
export function featuresOf({ variant, configurable, metric, fractal }) {
  const tiled = configurable && Boolean(catalogue[variant].configurable);
  return { configurable: tiled, metric: tiled ? metric : 'euclidean', fractal: fractal === 'none' ? null : fractal };
}

/** The draw parameters those features take. */
export function featureParams(settings) {
  const { configurable, fractal } = featuresOf(settings);
  const period = [settings.periodX, settings.periodY, settings.periodZ].slice(0, (catalogue[settings.variant].dimension === 3) ? 3 : 2);
  return {
    ...(configurable ? { period, seed: settings.seed } : {}),
    ...(fractal ? { octaves: settings.octaves, lacunarity: settings.lacunarity, gain: settings.gain } : {}),
  };
}
