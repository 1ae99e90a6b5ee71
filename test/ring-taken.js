// Whether an exact search adds its first ring at a point, as the GLSL and the CPU decide it:
// the block's F1 above the bound of glsl/cellular-outside.glsl (above the block's provenFrom
// jitter). Tests use it to tell the points where an exact function may differ from the plain
// search of the same points from those where it must equal it bit for bit.
import { catalogue } from '../src/catalogue.js';
import { familyOf, tiledFamily } from '../src/cpu/families.js';
import { exactSearch, outsideBound } from '../src/cpu/exact-search.js';
import { metricCodes } from '../src/cpu/metric.js';

/**
 * @param {import('../src/catalogue.js').CellularFunction} name
 * @param {number[]} cell floor(P) per axis
 * @param {number[]} fraction P − cell per axis, float32
 * @param {number} jitter
 * @param {string} [metric] a configurable function's metric
 * @returns {{ ring: boolean, missed: boolean }} whether the ring is taken, and whether the block alone misses F1
 */
export function ringFacts(name, cell, fraction, jitter, metric = 'euclidean') {
  const { block, role, dimension } = catalogue[name];
  const family = role === 'configurable' ? tiledFamily(Array(dimension).fill(289), 0) : familyOf(name);
  const alone = exactSearch(family, metricCodes[metric], cell, fraction, jitter, { ...block, rings: 0 })[0];
  const ring = block.rings > 0 && Math.fround(jitter) > Math.fround(block.provenFrom) && alone > outsideBound(block, 0, fraction, Math.fround(jitter));
  return { ring, missed: alone !== exactSearch(family, metricCodes[metric], cell, fraction, jitter, block)[0] };
}

/** ringFacts for a plain point [x, y(, z)]. */
export function takesRing(name, point, jitter) {
  const p = Array.from(point, Math.fround);
  const cell = p.map(Math.floor);
  return ringFacts(name, cell, p.map((v, axis) => Math.fround(v - cell[axis])), jitter).ring;
}
