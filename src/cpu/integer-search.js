// The cell search of the integer-hash family on the CPU: P given as an int32 cell index and
// a float32 fraction, each cell's feature point from pcg3d of its index. As in search.js,
// the fast functions and the exact brute force differ only in which cells they visit, and
// every float operation rounds to float32 in the GLSL's order, and cells that cannot hold
// F1 or F2 are skipped (see cell-order.js).
import { f32 } from './float32.js';
import { pcg3d, unit } from './pcg.js';
import { CENTRE_OUT, axisGap, SKIP_FACTOR } from './cell-order.js';

const SIX_SEVENTHS = f32(6 / 7);
const THREE_SEVENTHS = f32(3 / 7);
const HALF_SEVENTH = f32(0.5 / 7);
const FIVE_SIXTHS = f32(5 / 6);
const FIVE_TWELFTHS = f32(5 / 12);

const hash = new Uint32Array(3);

/** Offsets from the cell centre in [-3/7, 3/7): cellular2DInt, cellular3DInt and kin. */
export const centred = (h) => f32(f32(unit(h) * SIX_SEVENTHS) - THREE_SEVENTHS);
/** Offsets from the cell centre in [1/14, 13/14): cellular2x2Int. */
export const shifted = (h) => f32(f32(unit(h) * SIX_SEVENTHS) + HALF_SEVENTH);
/** Offsets along z in [-5/12, 5/12): the 3D functions. */
const depth = (h) => f32(f32(unit(h) * FIVE_SIXTHS) - FIVE_TWELFTHS);

/**
 * F1 and F2 of the feature points of cells i, j in [from, to] around `cell`, offsets from
 * `offsetOf`; P = cell + (fx, fy). With `quadrant`, the range moves down by one on each
 * axis where the fraction is below a half.
 */
export function searchInt2D(cellX, cellY, fx, fy, jitter, offsetOf, from, to, quadrant = false) {
  fx = f32(fx);
  fy = f32(fy);
  jitter = f32(jitter);
  const sx = quadrant && fx < 0.5 ? -1 : 0;
  const sy = quadrant && fy < 0.5 ? -1 : 0;
  let f1 = Infinity;
  let f2 = Infinity;
  for (const i of CENTRE_OUT) {
    if (i < from + sx || i > to + sx) continue;
    const cx = f32(fx - (i + 0.5));
    const gapX = axisGap(cx, jitter);
    if (gapX > f2 * SKIP_FACTOR) continue;
    for (const j of CENTRE_OUT) {
      if (j < from + sy || j > to + sy) continue;
      const cy = f32(fy - (j + 0.5));
      if (gapX + axisGap(cy, jitter) > f2 * SKIP_FACTOR) continue;
      pcg3d((cellX + i) | 0, (cellY + j) | 0, 0, hash);
      const dx = f32(cx + f32(jitter * offsetOf(hash[0])));
      const dy = f32(cy + f32(jitter * offsetOf(hash[1])));
      const d = f32(f32(dx * dx) + f32(dy * dy));
      if (d < f1) {
        f2 = f1;
        f1 = d;
      } else if (d < f2) f2 = d;
    }
  }
  return [f32(Math.sqrt(f1)), f32(Math.sqrt(f2))];
}

/**
 * F1 and F2 of the feature points of cubes i, j, k in [from, to] around `cell`, anchored at
 * `anchor` (0.5: centres, 0: lower corners); P = cell + (fx, fy, fz). With `quadrant`, the
 * range moves down by one on each axis where P is below its anchor.
 */
export function searchInt3D(cellX, cellY, cellZ, fx, fy, fz, jitter, anchor, from, to, quadrant = false) {
  jitter = f32(jitter);
  const px = f32(f32(fx) - anchor);
  const py = f32(f32(fy) - anchor);
  const pz = f32(f32(fz) - anchor);
  const sx = quadrant && px < 0 ? -1 : 0;
  const sy = quadrant && py < 0 ? -1 : 0;
  const sz = quadrant && pz < 0 ? -1 : 0;
  let f1 = Infinity;
  let f2 = Infinity;
  for (const i of CENTRE_OUT) {
    if (i < from + sx || i > to + sx) continue;
    const cx = f32(px - i);
    const gapX = axisGap(cx, jitter);
    if (gapX > f2 * SKIP_FACTOR) continue;
    for (const j of CENTRE_OUT) {
      if (j < from + sy || j > to + sy) continue;
      const cy = f32(py - j);
      const gapXY = gapX + axisGap(cy, jitter);
      if (gapXY > f2 * SKIP_FACTOR) continue;
      for (const k of CENTRE_OUT) {
        if (k < from + sz || k > to + sz) continue;
        const cz = f32(pz - k);
        if (gapXY + axisGap(cz, jitter) > f2 * SKIP_FACTOR) continue;
        pcg3d((cellX + i) | 0, (cellY + j) | 0, (cellZ + k) | 0, hash);
        const dx = f32(cx + f32(jitter * centred(hash[0])));
        const dy = f32(cy + f32(jitter * centred(hash[1])));
        const dz = f32(cz + f32(jitter * depth(hash[2])));
        const d = f32(f32(f32(dx * dx) + f32(dy * dy)) + f32(dz * dz));
        if (d < f1) {
          f2 = f1;
          f1 = d;
        } else if (d < f2) f2 = d;
      }
    }
  }
  return [f32(Math.sqrt(f1)), f32(Math.sqrt(f2))];
}
