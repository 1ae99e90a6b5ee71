// cellular2DSphereRadius and cellular3DSphereRadius on the CPU: half the distance from P's
// nearest feature point a to the point nearest a, with the search and the rounding of
// glsl/cellular2DSphereRadius.glsl and cellular3DSphereRadius.glsl: the 3x3 (3x3x3) cells
// around a's cell, then the ring two from it where the bound about a asks.
import { f32, THREE_SEVENTHS } from './float32.js';
import { nearestCells, cellDelta, cellHash, cellOffset } from './nearest-cells.js';
import { offsetsWithin } from './smooth.js';

// As glsl/cellular-outside.glsl's cellularOutsideBlock with no ring: 2 - 1/1024.
const BASE = 2 - 1 / 1024;

const AROUND = { 2: offsetsWithin(2, 1), 3: offsetsWithin(3, 1) };
const RING = { 2: offsetsWithin(2, 2).filter((c) => Math.max(...c.map(Math.abs)) === 2), 3: offsetsWithin(3, 2).filter((c) => Math.max(...c.map(Math.abs)) === 2) };

/** The squared distance from a to the point of cell c, both given as P minus the point. */
function squaredTo(a, pi, pf, c, jitter, family) {
  const b = cellDelta(pi, pf, c, jitter, family);
  let d2 = 0;
  for (let axis = 0; axis < a.length; axis++) {
    const v = f32(b[axis] - a[axis]);
    d2 = f32(d2 + f32(v * v));
  }
  return d2;
}

/**
 * The sphere-radius function of either dimension, and whether the ring was searched.
 * @param {ArrayLike<number>} p [x, y] or [x, y, z]
 * @param {number} jitter
 * @param {Readonly<import('../catalogue.js').CellularBlock>} block the block P's nearest point is searched in
 * @param {Readonly<import('./families.js').CellFamily>} [family] the points: cellular2D's and cellular3D's, or a tiled family of theirs
 * @returns {{ radius: number, ring: boolean }}
 */
export function sphereRadiusSearch(p, jitter, block, family = undefined) {
  jitter = f32(jitter);
  const { nearest, pi, pf } = nearestCells(p, jitter, block, family);
  const a = cellDelta(pi, pf, nearest, jitter, family);
  const shifted = (c) => c.map((v, axis) => v + nearest[axis]);
  let d2 = 100;
  for (const c of AROUND[p.length]) if (c.some((v) => v !== 0)) d2 = Math.min(d2, squaredTo(a, pi, pf, shifted(c), jitter, family));
  const lean = Math.max(...cellOffset(cellHash(pi, nearest, family), p.length).map((o) => Math.abs(f32(jitter * o))));
  const ring = f32(Math.sqrt(d2)) > f32(f32(BASE - f32(jitter * THREE_SEVENTHS)) - lean);
  if (ring) for (const c of RING[p.length]) d2 = Math.min(d2, squaredTo(a, pi, pf, shifted(c), jitter, family));
  return { radius: f32(0.5 * f32(Math.sqrt(d2))), ring };
}

/** The sphere-radius function of either dimension: p is [x, y] or [x, y, z]; configured: the configurable form's tiled family (Euclidean). */
export const cellularSphereRadius = (p, jitter, block, configured = null) => sphereRadiusSearch(p, jitter, block, configured?.family).radius;
