// The searches that are exact in F1 (a block with rings, catalogue.js): where F1 exceeds a
// bound on how near any point outside the block can be, the search adds the ring of cells
// around it, as the GLSL's ring loops do, and decides so in the same float32 operations
// (glsl/cellular-outside.glsl). The widened search visits the block's cells first, so the
// GLSL's tie rule still holds (search.js).
import { f32, THREE_SEVENTHS } from './float32.js';
import { search2D, search3D } from './search.js';
import { search4D } from './search4D.js';

// Rounding: the bound gives up 1/1024 of a cell, far more than the float32 rounding of it
// and of the distances it is compared with (a few parts in 10^7 of a cell).
const CENTRED_BASE = 2 - 1 / 1024;
const QUADRANT_BASE = 1 - 1 / 1024;

/**
 * No feature point outside `block` grown by `ring` rings is nearer P than this, along some
 * axis: points lie within jitter·3/7 of their anchor on each axis. For the 3×3 block around
 * P's cell, the anchors outside it are at least 2 + ring − |fract(P) − 0.5| away on the axis
 * P leans farthest on; for the 2×2 block picked by P's quadrant, 1 + ring + |fract(P) − 0.5|
 * on the axis P leans least on.
 * @param {Readonly<import('../catalogue.js').CellularBlock>} block
 * @param {number} ring
 * @param {ArrayLike<number>} fractions fract(P) per axis, float32
 * @param {number} jitter float32
 */
export function outsideBound(block, ring, fractions, jitter) {
  const reach = f32(jitter * THREE_SEVENTHS);
  let lean = block.quadrant ? Infinity : 0;
  for (let axis = 0; axis < fractions.length; axis++) {
    const c = Math.abs(f32(fractions[axis] - 0.5));
    lean = block.quadrant ? Math.min(lean, c) : Math.max(lean, c);
  }
  return block.quadrant ? f32(f32(ring + QUADRANT_BASE - reach) + lean) : f32(f32(ring + CENTRED_BASE - reach) - lean);
}

const grown = new Map();
/** `block` with `rings` more rings of cells around it. */
function grow(block, rings) {
  const key = `${block.from} ${block.to} ${block.quadrant} ${rings}`;
  if (!grown.has(key)) grown.set(key, Object.freeze({ from: block.from - rings, to: block.to + rings, quadrant: block.quadrant, rings: 0, provenFrom: 0 }));
  return grown.get(key);
}

/**
 * The search of search2D, search3D or search4D over `block`, widened ring by ring where the block asks.
 * @param {Readonly<import('./families.js').CellFamily>} family
 * @param {number} metric
 * @param {ArrayLike<number>} cell floor(P) per axis
 * @param {ArrayLike<number>} fraction P − cell per axis, float32
 * @param {number} jitter
 * @param {Readonly<import('../catalogue.js').CellularBlock>} block
 * @param {Int32Array | null} [winners]
 * @returns {[number, number]}
 */
export function exactSearch(family, metric, cell, fraction, jitter, block, winners = null) {
  const over = (b, first) => {
    if (cell.length === 2) return search2D(family, metric, cell[0], cell[1], fraction[0], fraction[1], jitter, b, winners, first);
    if (cell.length === 3) return search3D(family, metric, cell[0], cell[1], cell[2], fraction[0], fraction[1], fraction[2], jitter, b, winners, first);
    return search4D(family, metric, cell, fraction, jitter, b);
  };
  let F = over(block, null);
  const j = f32(jitter);
  if (block.rings === 0 || !(j > f32(block.provenFrom))) return F;
  for (let ring = 0; ring < block.rings && F[0] > outsideBound(block, ring, fraction, j); ring++) F = over(grow(block, ring + 1), block);
  return F;
}
