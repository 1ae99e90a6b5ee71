// Summaries of repeated timings: the median, and the spread that decides whether two
// medians differ at all.

/** The median of a non-empty list of numbers. */
export function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const middle = sorted.length >> 1;
  return sorted.length % 2 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
}

/** (max − min) / median: how far apart repeats of the same measurement land. */
export function spread(values) {
  return (Math.max(...values) - Math.min(...values)) / median(values);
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
  return { ratio, differs: Math.abs(ratio - 1) > noise };
}
