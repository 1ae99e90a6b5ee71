// cellular2DF3 and cellular3DF3 on the CPU: the three nearest distances over the cells
// within `radius` of P's cell, with the rounding of glsl/cellular2DF3.glsl and
// cellular3DF3.glsl (the squared distances of cellular2D and cellular3D, a square root each).
// The configurable forms (cellularPeriodic2DF3/3DF3) keep three of their tiled, seeded
// points' compared values under the metric, over cellularPeriodic2D's (3D's) block and rings.
import { f32, fract } from './float32.js';
import { cellOf, cellDelta } from './nearest-cells.js';
import { offsetsWithin, shellAt, reachesShellThree } from './smooth.js';
import { compare2, compare3, distance } from './metric.js';
import { outsideBound } from './exact-search.js';

const BLOCKS = new Map();

/**
 * [F1, F2, F3] at P over the cells within `radius` (1: the functions' 3x3 and 3x3x3 blocks;
 * 3: enough for the true F3, see README, Accuracy); with `configured`, over a tiled family's
 * points under its metric (for measuring the configurable forms).
 * @param {ArrayLike<number>} p [x, y] or [x, y, z]
 * @param {number} jitter
 * @param {number} [radius]
 * @param {{ family: Readonly<import('./families.js').CellFamily>, metric: number } | null} [configured]
 * @returns {[number, number, number]}
 */
export function nearestThree(p, jitter, radius = 1, configured = null) {
  const key = `${p.length} ${radius}`;
  if (!BLOCKS.has(key)) BLOCKS.set(key, offsetsWithin(p.length, radius));
  const { pi, pf } = cellOf(p, configured?.family);
  const F = [Infinity, Infinity, Infinity];
  for (const c of BLOCKS.get(key)) {
    const v = cellDelta(pi, pf, c, f32(jitter), configured?.family);
    let d = f32(v[0] * v[0]);
    for (let axis = 1; axis < v.length; axis++) d = f32(d + f32(v[axis] * v[axis]));
    if (configured) d = v.length === 2 ? compare2(v[0], v[1], configured.metric) : compare3(v[0], v[1], v[2], configured.metric);
    if (d < F[0]) F.splice(0, 0, d);
    else if (d < F[1]) F.splice(1, 0, d);
    else if (d < F[2]) F.splice(2, 0, d);
    F.length = 3;
  }
  return /** @type {[number, number, number]} */ (F.map((d) => (configured ? distance(d, configured.metric) : f32(Math.sqrt(d)))));
}

/**
 * [F1, F2, F3] under the metric at P, as cellularPeriodic2DF3/3DF3: the three least compared
 * values over the 3x3 (3x3x3) block, the ring two away where F1 exceeds the bound of
 * cellular-outside.glsl, and in 3D under Manhattan and Minkowski the shell three away where
 * F1 still does; the GLSL's min/max insertion, so F1 and F2 are cellularPeriodic2D's (3D's).
 * @param {ArrayLike<number>} p
 * @param {number} jitter
 * @param {Readonly<import('../catalogue.js').CellularBlock>} block
 * @param {{ family: Readonly<import('./families.js').CellFamily>, metric: number }} configured
 * @returns {[number, number, number]}
 */
export function nearestThreeConfigured(p, jitter, block, { family, metric }) {
  const n = p.length;
  const j = f32(jitter);
  const { pi, pf } = cellOf(p, family);
  const fraction = Array.from(p, (v) => fract(f32(v)));
  const F = [100, 100, 100];
  const keep = (c) => {
    const v = cellDelta(pi, pf, c, j, family);
    const d = n === 2 ? compare2(v[0], v[1], metric) : compare3(v[0], v[1], v[2], metric);
    F[2] = Math.min(F[2], Math.max(F[1], d));
    F[1] = Math.min(F[1], Math.max(F[0], d));
    F[0] = Math.min(F[0], d);
  };
  offsetsWithin(n, 1).forEach(keep);
  const ring = distance(F[0], metric) > outsideBound(block, 0, fraction, j);
  if (ring) shellAt(n, 2).forEach(keep);
  if (ring && reachesShellThree(n, metric) && F[0] > outsideBound(block, 1, fraction, j)) shellAt(n, 3).forEach(keep);
  return /** @type {[number, number, number]} */ (F.map((d) => distance(d, metric)));
}

/** The F3 function of either dimension, as richFunction calls it; configured: the configurable form's. */
export const cellularF3 = (p, jitter, block, configured = null) => (configured ? nearestThreeConfigured(p, jitter, block, configured) : nearestThree(p, jitter, block.to));
