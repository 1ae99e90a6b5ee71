// What lets the searches skip cells without changing a bit of their answer.
//
// Cell offsets nearest first, so F2 is small early. The F1 and F2 values of a search
// do not depend on the order it visits cells in, only on which cells it visits (which cells
// win a tie is settled by the GLSL's order separately, see search.js).
import { EUCLIDEAN, CHEBYSHEV } from './metric.js';

// P's own cell first, then on each ring the side P leans to: for P below its anchor, and above.
// Out to 4 cells: the widest search (cellularPeriodic4D's shell four away under Manhattan);
// a search skips the offsets outside its block.
export const CENTRE_OUT_LOW = [0, -1, 1, -2, 2, -3, 3, -4, 4];
export const CENTRE_OUT_HIGH = [0, 1, -1, 2, -2, 3, -3, 4, -4];

// A family's feature points stay within `reach` of their cell's anchor on each axis
// (families.js: the largest offset there, times jitter), so along an axis on which P is c
// from the anchor, the point is at least |c| - reach away; the float32 rounding of the
// point's delta can take at most REACH_MARGIN off that.
export const REACH_MARGIN = 1e-6;

/** A lower bound, in the metric's compared units, on the distance along one axis to a point of the cell. */
export function axisGap(c, reach, metric) {
  const gap = Math.abs(c) - reach;
  if (gap <= 0) return 0;
  return metric === EUCLIDEAN ? gap * gap : gap;
}

/**
 * The bound over two axes from each axis's: squared and absolute gaps add, Chebyshev takes
 * the larger, and so does Minkowski (a negative code), which is at least Chebyshev.
 */
export const joinGaps = (a, b, metric) => (metric === CHEBYSHEV || metric < 0 ? Math.max(a, b) : a + b);

// A cell whose bound exceeds F2 by this factor is farther than F2 even after the float32
// rounding of its distance (a few parts in 10^7), so skipping it leaves F1 and F2 as they are.
export const SKIP_FACTOR = 1 + 1e-5;
