// Summaries of repeated timings: the median, and the spread that decides whether two
// medians differ at all.

/** The median of a non-empty list of numbers. */
export function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const middle = sorted.length >> 1;
  return sorted.length % 2 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
}

/** The q-quantile of sorted values, interpolating between neighbours. */
function quantile(sorted, q) {
  const at = (sorted.length - 1) * q;
  const below = Math.floor(at);
  return sorted[below] + (sorted[Math.min(below + 1, sorted.length - 1)] - sorted[below]) * (at - below);
}

/**
 * The interquartile range over the median: how far apart repeats of the same measurement
 * land. Robust to the odd repeat that another process on the machine slowed down.
 */
export function spread(values) {
  const sorted = [...values].sort((a, b) => a - b);
  return (quantile(sorted, 0.75) - quantile(sorted, 0.25)) / median(values);
}

/** { median, spread } of repeated throughputs. */
export function summarise(values) {
  return { median: median(values), spread: spread(values) };
}

/**
 * Compares a with b (each { median, spread }): their ratio, and whether the difference is
 * real, i.e. larger than the spread either one shows between its own repeats.
 */
export function compare(a, b) {
  const ratio = a.median / b.median;
  const noise = Math.max(a.spread, b.spread);
  return { ratio, noise, differs: Math.abs(ratio - 1) > noise };
}
