// The 4D cell search on the CPU: cellular4D's feature points (the centred mod-289 family of
// families.js with its w offsets), or cellularPeriodic4D's (the same offsets, the cell
// indices wrapped by the period and a seed hashed in: the TILED family), under any metric
// and over any block around P, every float operation rounded to float32 in the GLSL's order.
// It gives F1 and F2 only (no winning cells), so the GLSL's visiting order does not matter:
// the min/max network's values do not depend on it. Cells that cannot hold F1 or F2 are
// skipped, as in search.js.
import { f32, mod289, permute } from './float32.js';
import { MOD289, TILED, TABLE_ORIGIN } from './families.js';
import { wrap } from './tiling.js';
import { compare4, distance } from './metric.js';
import { CENTRE_OUT_LOW, CENTRE_OUT_HIGH, REACH_MARGIN, axisGap, joinGaps, SKIP_FACTOR } from './cell-order.js';

const inBlock = (block, v) => v >= block.from && v <= block.to;

/**
 * F1 and F2 of cellular4D's (or cellularPeriodic4D's) feature points over the block around P = cell + fraction.
 * @param {Readonly<import('./families.js').CellFamily>} family a mod-289 family (its x, y, z and w tables), plain or TILED
 * @param {number} metric a code of metric.js (EUCLIDEAN for cellular4D)
 * @param {ArrayLike<number>} cell floor(P) per axis, any integers (MOD289: reduced mod 289; TILED: wrapped by the period)
 * @param {ArrayLike<number>} fraction P − cell per axis, float32
 * @param {number} jitter
 * @param {Readonly<import('../catalogue.js').CellularBlock>} block
 * @returns {[number, number]} [F1, F2] under the metric, float32 values
 */
export function search4D(family, metric, cell, fraction, jitter, block) {
  const { hash, offsetX, offsetY, offsetZ, offsetW, period, seed } = family;
  if ((hash !== MOD289 && hash !== TILED) || block.quadrant) throw new Error('search4D searches the mod-289 centred points over a block around P\'s cell');
  const tiled = hash === TILED;
  jitter = f32(jitter);
  const reach = jitter * Math.max(...family.reach, ...offsetW.map(Math.abs)) + REACH_MARGIN;
  const gap = (c) => axisGap(c, reach, metric);
  const [pix, piy, piz, piw] = tiled ? Array.from(cell) : Array.from(cell, mod289);
  const [px, py, pz, pw] = Array.from(fraction, (f) => f32(f - 0.5));
  let f1 = Infinity;
  let f2 = Infinity;
  for (const i of px < 0 ? CENTRE_OUT_LOW : CENTRE_OUT_HIGH) {
    if (!inBlock(block, i)) continue;
    const cx = f32(px - i);
    const gx = gap(cx);
    if (gx > f2 * SKIP_FACTOR) continue;
    const hx = tiled ? permute(f32(permute(wrap(f32(pix + i), period[0])) + seed)) : permute(f32(pix + i));
    for (const j of py < 0 ? CENTRE_OUT_LOW : CENTRE_OUT_HIGH) {
      if (!inBlock(block, j)) continue;
      const cy = f32(py - j);
      const gxy = joinGaps(gx, gap(cy), metric);
      if (gxy > f2 * SKIP_FACTOR) continue;
      const hxy = tiled ? permute(f32(hx + wrap(f32(piy + j), period[1]))) : permute(f32(f32(hx + piy) + j));
      for (const k of pz < 0 ? CENTRE_OUT_LOW : CENTRE_OUT_HIGH) {
        if (!inBlock(block, k)) continue;
        const cz = f32(pz - k);
        const gxyz = joinGaps(gxy, gap(cz), metric);
        if (gxyz > f2 * SKIP_FACTOR) continue;
        const hxyz = tiled ? permute(f32(hxy + wrap(f32(piz + k), period[2]))) : permute(f32(f32(hxy + piz) + k));
        for (const l of pw < 0 ? CENTRE_OUT_LOW : CENTRE_OUT_HIGH) {
          if (!inBlock(block, l)) continue;
          const cw = f32(pw - l);
          if (joinGaps(gxyz, gap(cw), metric) > f2 * SKIP_FACTOR) continue;
          const h = (tiled ? permute(f32(hxyz + wrap(f32(piw + l), period[3]))) : permute(f32(f32(hxyz + piw) + l))) + TABLE_ORIGIN;
          const d = compare4(f32(cx + f32(jitter * offsetX[h])), f32(cy + f32(jitter * offsetY[h])), f32(cz + f32(jitter * offsetZ[h])), f32(cw + f32(jitter * offsetW[h])), metric);
          if (d < f1) {
            f2 = f1;
            f1 = d;
          } else if (d < f2) f2 = d;
        }
      }
    }
  }
  return [distance(f1, metric), distance(f2, metric)];
}
