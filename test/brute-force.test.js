// The brute force skips cells that cannot hold F1 or F2 (src/cpu/cell-order.js). Here a
// plain search of all 5x5 (5x5x5) cells, written out with the same float32 steps, checks
// that the skipping never changes a bit of F1 or F2.
import { describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { f32, fract, mod289, permute } from '../src/cpu/float32.js';
import { centredOffset2D, shiftedOffset2D, offset3D } from '../src/cpu/feature-points.js';
import { pcg3d } from '../src/cpu/pcg.js';
import { wrap, seededHashX } from '../src/cpu/tiling.js';
import { random } from './random.js';

const offset = new Float64Array(3);
const hash = new Uint32Array(3);
// glsl/cellular-pcg.glsl's offsets, written out.
const unit = (h) => (h >>> 8) * 2 ** -24;
const centred = (h) => f32(f32(unit(h) * f32(6 / 7)) - f32(3 / 7));
const shifted = (h) => f32(f32(unit(h) * f32(6 / 7)) + f32(0.5 / 7));
const depth = (h) => f32(f32(unit(h) * f32(5 / 6)) - f32(5 / 12));
const COMPARE = {
  euclidean: (d) => d.reduce((sum, v) => f32(sum + f32(v * v)), 0),
  manhattan: (d) => d.reduce((sum, v) => f32(sum + Math.abs(v)), 0),
  chebyshev: (d) => Math.max(...d.map(Math.abs)),
};

/** The two smallest of all 25 or 125 squared distances, as [F1, F2]. */
function lowestTwo(distances) {
  distances.sort((a, b) => a - b);
  return [f32(Math.sqrt(distances[0])), f32(Math.sqrt(distances[1]))];
}

function plain2D(x, y, jitter, offsetOf) {
  [x, y, jitter] = [f32(x), f32(y), f32(jitter)];
  const distances = [];
  for (let i = -2; i <= 2; i++) {
    for (let j = -2; j <= 2; j++) {
      offsetOf(permute(f32(f32(permute(f32(mod289(Math.floor(x)) + i)) + mod289(Math.floor(y))) + j)), offset);
      const dx = f32(f32(fract(x) - (i + 0.5)) + f32(jitter * offset[0]));
      const dy = f32(f32(fract(y) - (j + 0.5)) + f32(jitter * offset[1]));
      distances.push(f32(f32(dx * dx) + f32(dy * dy)));
    }
  }
  return lowestTwo(distances);
}

function plain3D(x, y, z, jitter, anchor, integer) {
  const p = [x, y, z].map(f32);
  jitter = f32(jitter);
  const cell = p.map(Math.floor);
  const c = p.map((v) => f32(fract(v) - anchor));
  const distances = [];
  for (let i = -2; i <= 2; i++) {
    for (let j = -2; j <= 2; j++) {
      for (let k = -2; k <= 2; k++) {
        let o;
        if (integer) {
          pcg3d((cell[0] + i) | 0, (cell[1] + j) | 0, (cell[2] + k) | 0, hash);
          o = [centred(hash[0]), centred(hash[1]), depth(hash[2])];
        } else {
          const [hx, hy, hz] = cell.map(mod289);
          offset3D(permute(f32(f32(permute(f32(f32(permute(f32(hx + i)) + hy) + j)) + hz) + k)), offset);
          o = [...offset];
        }
        const d = [i, j, k].map((n, axis) => f32(f32(c[axis] - n) + f32(jitter * o[axis])));
        distances.push(f32(f32(f32(d[0] * d[0]) + f32(d[1] * d[1])) + f32(d[2] * d[2])));
      }
    }
  }
  return lowestTwo(distances);
}

/** cellularPeriodic2D/3D's points over every cell, tiled and seeded, under a metric: the lowest two compared values as distances. */
function plainTiled(p, jitter, { period, seed, metric }) {
  p = p.map(f32);
  jitter = f32(jitter);
  const cell = p.map(Math.floor);
  const inside = p.map((v) => f32(fract(v) - (p.length === 2 ? 0 : 0.5)));
  const compared = [];
  const visit = (c) => {
    let h = seededHashX(wrap(f32(cell[0] + c[0]), period[0]), seed);
    for (let axis = 1; axis < p.length; axis++) h = permute(f32(h + wrap(f32(cell[axis] + c[axis]), period[axis])));
    offset3D(h, offset);
    const d = c.map((n, axis) =>
      p.length === 2
        ? f32(f32(inside[axis] - (n + 0.5)) + f32(jitter * offset[axis]))
        : f32(f32(inside[axis] - n) + f32(jitter * offset[axis])),
    );
    compared.push(COMPARE[metric](d));
  };
  for (let i = -2; i <= 2; i++) {
    for (let j = -2; j <= 2; j++) {
      if (p.length === 2) visit([i, j]);
      else for (let k = -2; k <= 2; k++) visit([i, j, k]);
    }
  }
  compared.sort((a, b) => a - b);
  return metric === 'euclidean' ? [f32(Math.sqrt(compared[0])), f32(Math.sqrt(compared[1]))] : [compared[0], compared[1]];
}

function plainInt2D(x, y, jitter, offsetOf) {
  [x, y, jitter] = [f32(x), f32(y), f32(jitter)];
  const distances = [];
  for (let i = -2; i <= 2; i++) {
    for (let j = -2; j <= 2; j++) {
      pcg3d((Math.floor(x) + i) | 0, (Math.floor(y) + j) | 0, 0, hash);
      const dx = f32(f32(fract(x) - (i + 0.5)) + f32(jitter * offsetOf(hash[0])));
      const dy = f32(f32(fract(y) - (j + 0.5)) + f32(jitter * offsetOf(hash[1])));
      distances.push(f32(f32(dx * dx) + f32(dy * dy)));
    }
  }
  return lowestTwo(distances);
}

const cases = [
  ['cellular2D', (x, y, _, j) => plain2D(x, y, j, centredOffset2D), (x, y, _, j) => cpu.bruteForce('cellular2D', [x, y], j)],
  ['cellular2x2', (x, y, _, j) => plain2D(x, y, j, shiftedOffset2D), (x, y, _, j) => cpu.bruteForce('cellular2x2', [x, y], j)],
  ['cellular3D', (x, y, z, j) => plain3D(x, y, z, j, 0.5, false), (x, y, z, j) => cpu.bruteForce('cellular3D', [x, y, z], j)],
  ['cellular2x2x2', (x, y, z, j) => plain3D(x, y, z, j, 0, false), (x, y, z, j) => cpu.bruteForce('cellular2x2x2', [x, y, z], j)],
  ['cellular2DInt', (x, y, _, j) => plainInt2D(x, y, j, centred), (x, y, _, j) => cpu.bruteForce('cellular2DInt', [x, y], j)],
  ['cellular2x2Int', (x, y, _, j) => plainInt2D(x, y, j, shifted), (x, y, _, j) => cpu.bruteForce('cellular2x2Int', [x, y], j)],
  ['cellular3DInt', (x, y, z, j) => plain3D(x, y, z, j, 0.5, true), (x, y, z, j) => cpu.bruteForce('cellular3DInt', [x, y, z], j)],
  ['cellular2x2x2Int', (x, y, z, j) => plain3D(x, y, z, j, 0, true), (x, y, z, j) => cpu.bruteForce('cellular2x2x2Int', [x, y, z], j)],
];

// The tiled families, one case per metric: the bound per axis differs by metric.
for (const metric of ['euclidean', 'manhattan', 'chebyshev']) {
  const options = (n, axes) => ({ period: [3, 7, 284].slice(0, axes).map((p) => p + (n % 5)), seed: n % 17, metric });
  cases.push(
    [`cellularPeriodic2D ${metric}`, (x, y, _, j, n) => plainTiled([x, y], j, options(n, 2)), (x, y, _, j, n) => cpu.bruteForce('cellularPeriodic2D', [x, y], j, options(n, 2))],
    [`cellularPeriodic3D ${metric}`, (x, y, z, j, n) => plainTiled([x, y, z], j, options(n, 3)), (x, y, z, j, n) => cpu.bruteForce('cellularPeriodic3D', [x, y, z], j, options(n, 3))],
  );
}

describe.each(cases)('the %s brute force', (name, plain, skipping) => {
  test('equals a search of every cell, bit for bit, on 10^4 points', { timeout: 60000 }, () => {
    const next = random(29);
    let differ = 0;
    for (let n = 0; n < 10000; n++) {
      const [x, y, z] = [0, 1, 2].map(() => (next() * 2 - 1) * 3000);
      const jitter = [0, 0.25, 0.5, 0.8, 1][n % 5];
      const a = plain(x, y, z, jitter, n);
      const b = skipping(x, y, z, jitter, n);
      if (a[0] !== b[0] || a[1] !== b[1]) differ++;
    }
    expect(differ).toBe(0);
  });
});
