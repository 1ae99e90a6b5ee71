// The cell search on the CPU. The fast functions and the exact brute force share it: they
// differ only in which cells they visit, so a point they both see has one distance,
// bit for bit. The GLSL's min/max network is exact, so plain comparisons give its result.
// Cells that cannot hold F1 or F2 are skipped (see cell-order.js): the brute force then
// costs little more than the fast search.
import { f32, fract, mod289, permute } from './float32.js';
import { offset3D } from './feature-points.js';
import { CENTRE_OUT, axisGap, SKIP_FACTOR } from './cell-order.js';

const offset = new Float64Array(3);

/**
 * F1 and F2 of the 2D feature points of cells i, j in [from, to] around P's cell, with
 * anchors at the cell centres and offsets from `offsetOf`. With `quadrant`, the range
 * moves down by one on each axis where P is in the lower half of its cell.
 */
export function search2D(x, y, jitter, offsetOf, from, to, quadrant = false) {
  x = f32(x);
  y = f32(y);
  jitter = f32(jitter);
  const pix = mod289(Math.floor(x));
  const piy = mod289(Math.floor(y));
  const pfx = fract(x);
  const pfy = fract(y);
  const sx = quadrant && pfx < 0.5 ? -1 : 0;
  const sy = quadrant && pfy < 0.5 ? -1 : 0;
  let f1 = Infinity;
  let f2 = Infinity;
  for (const i of CENTRE_OUT) {
    if (i < from + sx || i > to + sx) continue;
    const cx = f32(pfx - (i + 0.5));
    const gapX = axisGap(cx, jitter);
    if (gapX > f2 * SKIP_FACTOR) continue;
    const hx = permute(f32(pix + i));
    for (const j of CENTRE_OUT) {
      if (j < from + sy || j > to + sy) continue;
      const cy = f32(pfy - (j + 0.5));
      if (gapX + axisGap(cy, jitter) > f2 * SKIP_FACTOR) continue;
      offsetOf(permute(f32(f32(hx + piy) + j)), offset);
      const dx = f32(cx + f32(jitter * offset[0]));
      const dy = f32(cy + f32(jitter * offset[1]));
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
 * F1 and F2 of the 3D feature points of cells i, j, k in [from, to] around P, with
 * anchors at `anchor` (0.5: cube centres, 0: lower corners) inside each cube. With
 * `quadrant`, the range moves down by one on each axis where P is below its anchor.
 */
export function search3D(x, y, z, jitter, anchor, from, to, quadrant = false) {
  x = f32(x);
  y = f32(y);
  z = f32(z);
  jitter = f32(jitter);
  const pix = mod289(Math.floor(x));
  const piy = mod289(Math.floor(y));
  const piz = mod289(Math.floor(z));
  const px = f32(fract(x) - anchor);
  const py = f32(fract(y) - anchor);
  const pz = f32(fract(z) - anchor);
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
    const hx = permute(f32(pix + i));
    for (const j of CENTRE_OUT) {
      if (j < from + sy || j > to + sy) continue;
      const cy = f32(py - j);
      const gapXY = gapX + axisGap(cy, jitter);
      if (gapXY > f2 * SKIP_FACTOR) continue;
      const hxy = permute(f32(f32(hx + piy) + j));
      for (const k of CENTRE_OUT) {
        if (k < from + sz || k > to + sz) continue;
        const cz = f32(pz - k);
        if (gapXY + axisGap(cz, jitter) > f2 * SKIP_FACTOR) continue;
        offset3D(permute(f32(f32(hxy + piz) + k)), offset);
        const dx = f32(cx + f32(jitter * offset[0]));
        const dy = f32(cy + f32(jitter * offset[1]));
        const dz = f32(cz + f32(jitter * offset[2]));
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
