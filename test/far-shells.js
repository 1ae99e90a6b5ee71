// The CPU side of a far shell searched alone (test/forced-rings.test.js, and its WGSL twin in
// wgsl-features.test.js): the compared values from P to the points of the cells exactly k
// cells from P's cell (Chebyshev) of a configurable function's tiled family, their lowest
// two or three, and smooth F1 over them.
import { catalogue } from '../src/catalogue.js';
import { tiledFamily, TABLE_ORIGIN } from '../src/cpu/families.js';
import { metricCode, compare3, compare4, distance } from '../src/cpu/metric.js';
import { f32, permute, K_289 } from '../src/cpu/float32.js';
import { wrap } from '../src/cpu/tiling.js';
import { shellAt, metricLength } from '../src/cpu/smooth.js';
import { cellDelta, cellHash, cellOf, cellOffset } from '../src/cpu/nearest-cells.js';

/** The tiled family and metric code of a configurable call's options, as the CPU entry points read them. */
export const configuredOf = (drawn, { period, seed, metric = 'euclidean', minkowski = 3 }) => ({
  family: tiledFamily(period, seed, catalogue[drawn].points === 'slice'),
  metric: metricCode(metric, minkowski),
});

/** The metrics under which the 3D and 4D configurable searches compile their far shells. */
export const FAR_METRICS = [{ metric: 'manhattan' }, { metric: 'minkowski', minkowski: 3 }, { metric: 'minkowski', minkowski: 1.1 }];

/** The compared values under `metric` from P to the points of the cells exactly `k` cells from P's (Chebyshev), of a tiled 3D or 4D family. */
export function shellCompared(family, metric, p, jitter, k) {
  const j = f32(jitter);
  if (p.length === 3) {
    const { pi, pf } = cellOf(Array.from(p), family);
    return shellAt(3, k).map((c) => {
      const v = cellDelta(pi, pf, c, j, family);
      return compare3(v[0], v[1], v[2], metric);
    });
  }
  // 4D: the hash chain of glsl/cellularPeriodic4D.glsl's cellularPeriodic4DPoint.
  const { period, seed, offsetX, offsetY, offsetZ, offsetW } = family;
  const cell = Array.from(p, Math.floor);
  const pc = Array.from(p, (v, axis) => f32(f32(v - cell[axis]) - 0.5));
  const index = (axis, c) => wrap(f32(cell[axis] + c), period[axis]);
  const values = [];
  for (let x = -k; x <= k; x++) {
    for (let y = -k; y <= k; y++) {
      for (let z = -k; z <= k; z++) {
        for (let w = -k; w <= k; w++) {
          if (Math.max(Math.abs(x), Math.abs(y), Math.abs(z), Math.abs(w)) !== k) continue;
          const hx = permute(f32(permute(index(0, x)) + seed));
          const h = permute(f32(permute(f32(permute(f32(hx + index(1, y))) + index(2, z))) + index(3, w))) + TABLE_ORIGIN;
          const d = (axis, c, offset) => f32(f32(pc[axis] - c) + f32(j * offset[h]));
          values.push(compare4(d(0, x, offsetX), d(1, y, offsetY), d(2, z, offsetZ), d(3, w, offsetW), metric));
        }
      }
    }
  }
  return values;
}

/** The lowest `count` distances of one shell, as [F1, F2(, F3)]. */
export function shellLowest(drawn, k, count) {
  return (p, jitter, options) => {
    const { family, metric } = configuredOf(drawn, options);
    return shellCompared(family, metric, p, jitter, k)
      .sort((a, b) => a - b)
      .slice(0, count)
      .map((d) => distance(d, metric));
  };
}

/** Smooth F1 over one shell's points alone, in float64 from their float32 distances. */
export function shellSmooth(drawn, k) {
  return (p, jitter, options) => {
    const { family, metric } = configuredOf(drawn, options);
    const { pi, pf } = cellOf(Array.from(p), family);
    const distances = shellAt(3, k).map((c) => metricLength(cellDelta(pi, pf, c, f32(jitter), family), metric));
    const nearest = Math.min(...distances);
    const t = f32(options.smoothness * 0.125);
    return nearest - t * Math.log(distances.reduce((sum, d) => sum + Math.exp((nearest - d) / t), 0));
  };
}


/**
 * cellularPeriodic3DCell's result over one 3D shell alone: its nearest two points (the first
 * strictly nearest in the GLSL's loop order), where they lie, and their cells' values, as
 * src/cpu/cell.js writes them.
 */
export function shellCells(drawn, k) {
  return (p, jitter, options) => {
    const { family, metric } = configuredOf(drawn, options);
    const point = Array.from(p);
    const { pi, pf } = cellOf(point, family);
    const j = f32(jitter);
    let first = { d: Infinity, c: null };
    let second = { d: Infinity, c: null };
    for (const c of shellAt(3, k)) {
      const v = cellDelta(pi, pf, c, j, family);
      const d = compare3(v[0], v[1], v[2], metric);
      if (d < first.d) [first, second] = [{ d, c }, first];
      else if (d < second.d) second = { d, c };
    }
    const hashes = [first, second].map(({ c }) => cellHash(pi, c, family));
    const where = ({ c }, h) => c.map((ci, axis) => f32(Math.floor(f32(point[axis])) + f32(f32(ci + 0.5) - f32(j * cellOffset(h, 3)[axis]))));
    return {
      F: [distance(first.d, metric), distance(second.d, metric)],
      nearest: where(first, hashes[0]),
      second: where(second, hashes[1]),
      value: hashes.map((h) => f32(permute(h) * K_289)),
    };
  };
}
