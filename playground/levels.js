// The levels: which values the ramp's ends stand for. By default [0, 1] (the tone's own
// range), and [-0.5, 0.5] for A − B so that no difference shows as mid-ramp. Normalised,
// they follow the view's own values, as the analysis last measured them: lowest to
// highest, and for A − B symmetric about 0, so the sign of a difference keeps its colour.

/**
 * @param {{ mode: string, normalise: boolean }} settings
 * @param {{ low: number, high: number } | null} range the measured range of what the view
 *   shows (of A, of A and B together, or of A − B), or null before the first measurement
 * @returns {{ low: number, high: number, scale: number }} scale: 1 / (high − low)
 */
export function levelsOf({ mode, normalise }, range) {
  const difference = mode === 'difference';
  let [low, high] = difference ? [-0.5, 0.5] : [0, 1];
  if (normalise && range) {
    if (difference) {
      const reach = Math.max(Math.abs(range.low), Math.abs(range.high));
      if (reach > 0) [low, high] = [-reach, reach];
    } else if (range.high > range.low) {
      [low, high] = [range.low, range.high];
    } else {
      [low, high] = [range.low - 0.5, range.low + 0.5]; // a flat field: show it mid-ramp
    }
  }
  return { low, high, scale: 1 / (high - low) };
}
