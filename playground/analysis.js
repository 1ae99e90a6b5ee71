// The value analysis: the view's field drawn again on a coarse grid of at most
// MAX_SAMPLES pixel centres (same view, same octaves), read back, and summed up: lowest,
// highest and mean value, a histogram, and for A − B how many samples differ and by how
// much. Plain arithmetic on arrays, so the tests run the same code on the CPU's values.

/** The most samples the analysis grid has: enough for a smooth histogram, cheap beside the view. */
export const MAX_SAMPLES = 1 << 15;

/** The histogram's bins. */
export const BINS = 64;

/** The analysis grid of a width × height view: the same aspect, at most MAX_SAMPLES pixels. */
export function analysisSize(width, height) {
  const shrink = Math.min(1, Math.sqrt(MAX_SAMPLES / (width * height)));
  return [Math.max(1, Math.floor(width * shrink)), Math.max(1, Math.floor(height * shrink))];
}

/** Every 4th float of RGBA pixels, from `channel`: the values of an R32F read-back. */
export function channel(pixels, channel = 0) {
  const values = new Float32Array(pixels.length / 4);
  for (let n = 0; n < values.length; n++) values[n] = pixels[4 * n + channel];
  return values;
}

/** Lowest, highest and mean of `values`. */
export function statistics(values) {
  let low = Infinity;
  let high = -Infinity;
  let sum = 0;
  for (const v of values) {
    if (v < low) low = v;
    if (v > high) high = v;
    sum += v;
  }
  return { count: values.length, low, high, mean: sum / values.length };
}

/**
 * The histogram of `values` over [low, high] in `bins` equal bins; values outside are
 * counted in `below` and `above`, not in the end bins, so the ends show what the ramp shows.
 */
export function histogram(values, low, high, bins = BINS) {
  const counts = new Array(bins).fill(0);
  let below = 0;
  let above = 0;
  const perBin = bins / (high - low);
  for (const v of values) {
    if (v < low) below++;
    else if (v > high) above++;
    else counts[Math.min(bins - 1, Math.floor((v - low) * perBin))]++;
  }
  return { low, high, counts, below, above };
}

/** A − B per sample (in float32, as the GPU subtracts), how many differ, and the largest |A − B|. */
export function differences(a, b) {
  const values = new Float32Array(a.length);
  let differing = 0;
  let largest = 0;
  for (let n = 0; n < a.length; n++) {
    values[n] = a[n] - b[n];
    if (values[n] !== 0) differing++;
    largest = Math.max(largest, Math.abs(values[n]));
  }
  return { values, differing, largest };
}
