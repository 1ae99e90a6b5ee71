// What lets the brute-force searches skip cells without changing a bit of their answer.
//
// Cell offsets nearest first, so F2 is small early. The F1 and F2 values of a search
// do not depend on the order it visits cells in, only on which cells it visits.
export const CENTRE_OUT = [0, -1, 1, -2, 2];

// Every layout keeps its feature point within jitter of the cell's anchor on each axis
// (offsets are at most 13/14 in units of jitter), so along an axis on which P is c from the
// anchor, the point is at least |c| - jitter away.
/** A lower bound on the squared distance along one axis to a point of the cell. */
export const axisGap = (c, jitter) => {
  const gap = Math.abs(c) - jitter;
  return gap > 0 ? gap * gap : 0;
};

// A cell whose bound exceeds F2 by this factor is farther than F2 even after the float32
// rounding of its distance (a few parts in 10^7), so skipping it leaves F1 and F2 as they are.
export const SKIP_FACTOR = 1 + 1e-5;
