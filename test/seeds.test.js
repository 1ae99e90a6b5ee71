// Seeds: every seed keeps the hash's distribution, and any two of the 17 seeds give
// uncorrelated patterns; so do any two int32 seeds of the integer-hash functions.
import { expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { permute } from '../src/cpu/float32.js';
import { seededHashX } from '../src/cpu/tiling.js';
import { mixSeed } from '../src/cpu/pcg.js';
import { familyOf } from '../src/cpu/families.js';
import { exactSearch } from '../src/cpu/exact-search.js';
import { EUCLIDEAN } from '../src/cpu/metric.js';
import { catalogue } from '../src/catalogue.js';

const SEEDS = [...Array(17).keys()];

test.each(SEEDS)('seed %d: over the 289 × 289 cells every hash value occurs exactly 289 times', (seed) => {
  // permute is a bijection of 0..288, so each stage, the seed's included, maps a uniform
  // hash to a uniform hash: the feature points of any seed are distributed as the plain ones.
  const counts = new Array(289).fill(0);
  for (let ix = 0; ix < 289; ix++) for (let iy = 0; iy < 289; iy++) counts[permute(seededHashX(ix, seed) + iy)]++;
  expect(counts.every((count) => count === 289)).toBe(true);
});

function pearson(a, b) {
  const n = a.length;
  const mean = (v) => v.reduce((s, x) => s + x, 0) / n;
  const [ma, mb] = [mean(a), mean(b)];
  let ab = 0;
  let aa = 0;
  let bb = 0;
  for (let i = 0; i < n; i++) {
    ab += (a[i] - ma) * (b[i] - mb);
    aa += (a[i] - ma) ** 2;
    bb += (b[i] - mb) ** 2;
  }
  return ab / Math.sqrt(aa * bb);
}

// F1 at a point depends only on the 3 × 3 (× 3) cells around it, so points 5 cells apart see
// disjoint cells: if two seeds are independent, their F1 at N such points are N independent
// pairs, and Pearson's r is about normal with standard deviation 1/√N. |r| < 4/√N then fails
// by chance with probability 6e-5 per pair. All points of one set share their offset inside
// the cell, so the grid itself (a corner is farther from its point than a centre) does not
// correlate the seeds; three offsets are tested. Over all 136 pairs the root mean square
// of r must also stay near 1/√N (independent pairs: within about 6% of it; the bound is
// 1.5/√N), which catches a weak correlation shared by many pairs that no single pair shows.
const SPACING = 5;
const OFFSETS = [[0.5, 0.5, 0.5, 0.5], [0.1, 0.8, 0.35, 0.6], [0.9, 0.3, 0.75, 0.2]];

function field(dimension, seed, offset, jitter = 1) {
  const values = [];
  if (dimension === 2) {
    for (let a = 0; a < 58; a++) {
      for (let b = 0; b < 58; b++) values.push(cpu.cellularPeriodic2D([a * SPACING + offset[0], b * SPACING + offset[1]], jitter, { seed })[0]);
    }
  } else if (dimension === 4) {
    // cellularPeriodic4D: 32 × 8 × 4 × 4 points, as many as in 3D. The seed enters the x hash
    // only, so the points of one x column share it: with 8 columns (8^4 points) we measured
    // max |r| 0.075 and rms 0.022 at one offset, most likely because two seeds' column hashes
    // can coincide by chance for an eighth of the points; with 32 columns rms r is 1/√N.
    for (let a = 0; a < 32; a++) {
      for (let b = 0; b < 8; b++) {
        for (let c = 0; c < 4; c++) {
          for (let d = 0; d < 4; d++) values.push(cpu.cellularPeriodic4D([a * SPACING + offset[0], b * SPACING + offset[1], c * SPACING + offset[2], d * SPACING + offset[3]], jitter, { seed })[0]);
        }
      }
    }
  } else {
    for (let a = 0; a < 16; a++) {
      for (let b = 0; b < 16; b++) {
        for (let c = 0; c < 16; c++) {
          values.push(cpu.cellularPeriodic3D([a * SPACING + offset[0], b * SPACING + offset[1], c * SPACING + offset[2]], jitter, { seed })[0]);
        }
      }
    }
  }
  return values;
}

test.each([2, 3, 4])('%dD: F1 of any two seeds is uncorrelated, |r| < 4/√N', { timeout: 60000 }, (dimension) => {
  for (const offset of OFFSETS) {
    const fields = Object.fromEntries(SEEDS.map((seed) => [seed, field(dimension, seed, offset)]));
    const N = fields[0].length;
    const bound = 4 / Math.sqrt(N);
    const rs = [];
    for (const [i, s] of SEEDS.entries()) {
      for (const t of SEEDS.slice(i + 1)) {
        const r = pearson(fields[s], fields[t]);
        rs.push(r);
        expect(Math.abs(r), `seeds ${s} and ${t}, offset ${offset}`).toBeLessThan(bound);
      }
    }
    const worst = Math.max(...rs.map(Math.abs));
    const rms = Math.sqrt(rs.reduce((sum, r) => sum + r * r, 0) / rs.length);
    expect(rms, `${dimension}D offset ${offset.slice(0, dimension)}: ${rs.length} seed pairs, N = ${N}, max |r| ${worst.toFixed(4)} < ${bound.toFixed(4)}, rms r ${rms.toFixed(4)} (1/√N = ${(1 / Math.sqrt(N)).toFixed(4)})`).toBeLessThan(1.5 / Math.sqrt(N));
  }
});

// The integer-hash functions take any int32 seed (2D: as pcg3d's third input; 3D: added inside
// pcg3d after its first round), mixed first. Seventeen seeds:
// neighbours (0, 1, 2, -1), the extremes, powers of two (one bit apart from 0) and others;
// each pair must pass the same bounds as the 17 mod-289 seeds, at the same points.
const INT_SEEDS = [0, 1, 2, 3, -1, -2, 2 ** 31 - 1, -(2 ** 31), 2 ** 16, 2 ** 24, 2 ** 30, 17, 289, 1664525, 1013904223, 123456789, -987654321];

function intField(variant, seed, offset) {
  const values = [];
  if (catalogue[variant].dimension === 2) {
    for (let a = 0; a < 58; a++) for (let b = 0; b < 58; b++) values.push(cpu[variant]([a * SPACING + offset[0], b * SPACING + offset[1]], 1, { seed })[0]);
    return values;
  }
  for (let a = 0; a < 16; a++) {
    for (let b = 0; b < 16; b++) for (let c = 0; c < 16; c++) values.push(cpu[variant]([a * SPACING + offset[0], b * SPACING + offset[1], c * SPACING + offset[2]], 1, { seed })[0]);
  }
  return values;
}

test.each(['cellular2DInt', 'cellular2x2Int', 'cellular3DInt', 'cellular2x2x2Int'])('%s: F1 of any two int32 seeds is uncorrelated, |r| < 4/√N', { timeout: 30000 }, (variant) => {
  for (const offset of OFFSETS) {
    const fields = INT_SEEDS.map((seed) => intField(variant, seed, offset));
    const N = fields[0].length;
    const bound = 4 / Math.sqrt(N);
    const rs = [];
    for (let i = 0; i < INT_SEEDS.length; i++) {
      for (let k = i + 1; k < INT_SEEDS.length; k++) {
        const r = pearson(fields[i], fields[k]);
        rs.push(r);
        expect(Math.abs(r), `${variant} seeds ${INT_SEEDS[i]} and ${INT_SEEDS[k]}, offset ${offset}`).toBeLessThan(bound);
      }
    }
    const worst = Math.max(...rs.map(Math.abs));
    const rms = Math.sqrt(rs.reduce((sum, r) => sum + r * r, 0) / rs.length);
    const summary = `${variant} offset ${offset.slice(0, catalogue[variant].dimension)}: ${rs.length} seed pairs, N = ${N}, max |r| ${worst.toFixed(4)} < ${bound.toFixed(4)}, rms r ${rms.toFixed(4)} (1/√N = ${(1 / Math.sqrt(N)).toFixed(4)})`;
    console.log(summary);
    expect(rms, summary).toBeLessThan(1.5 / Math.sqrt(N));
  }
});

test('why the seed is mixed first: unmixed, seeds differing in the top bit alone correlate', () => {
  // As pcg3d's third input unmixed, 0x7fffffff and -1 differ in bit 31 only, and pcg3d's
  // multiplies carry that bit no higher: r is far outside the bound. Mixed (mixSeed), it is not.
  const base = familyOf('cellular2DInt');
  const { block } = catalogue.cellular2DInt;
  const raw = (intSeed) => {
    const family = { ...base, intSeed };
    const values = [];
    for (let a = 0; a < 58; a++) for (let b = 0; b < 58; b++) values.push(exactSearch(family, EUCLIDEAN, [a * SPACING, b * SPACING], [0.5, 0.5], 1, block)[0]);
    return values;
  };
  const unmixed = pearson(raw(2 ** 31 - 1), raw(-1));
  const mixed = pearson(raw(mixSeed(2 ** 31 - 1)), raw(mixSeed(-1)));
  const summary = `cellular2DInt seeds 0x7fffffff and -1, N = 3364: unmixed r ${unmixed.toFixed(3)}, mixed r ${mixed.toFixed(3)}, bound ${(4 / 58).toFixed(3)}`;
  console.log(summary);
  expect(Math.abs(unmixed), summary).toBeGreaterThan(4 / 58);
  expect(Math.abs(mixed), summary).toBeLessThan(4 / 58);
});

test('the int32 seed statistic sees a real dependence (one seed, jitter 1 against 0.8)', () => {
  const at = (jitter) => {
    const values = [];
    for (let a = 0; a < 58; a++) for (let b = 0; b < 58; b++) values.push(cpu.cellular2DInt([a * SPACING + 0.1, b * SPACING + 0.8], jitter, { seed: 12345 })[0]);
    return values;
  };
  const r = pearson(at(1), at(0.8));
  expect(r, `cellular2DInt seed 12345, jitter 1 vs 0.8: r ${r.toFixed(3)}`).toBeGreaterThan(4 / 58);
});

test.each([2, 3])('%dD: the statistic sees a real dependence (one seed, jitter 1 against 0.8)', (dimension) => {
  const r = pearson(field(dimension, 3, OFFSETS[1]), field(dimension, 3, OFFSETS[1], 0.8));
  expect(r, `${dimension}D seed 3, jitter 1 vs 0.8: r ${r.toFixed(3)}`).toBeGreaterThan(4 / Math.sqrt(dimension === 2 ? 58 * 58 : 16 ** 3));
});

test('why 17 seeds: the hash itself relates rows 17·k apart, as a seed 17 apart would', () => {
  // permute(x + 17) = permute(x) + 170 (mod 289): the polynomial is linear modulo 17, so
  // moving along y by a multiple of 17 shifts every hash by a constant. cellular2D's F1
  // then correlates with itself 51 cells away, and not 50 cells away.
  for (let x = 0; x < 289; x++) expect(permute(x + 17)).toBe((permute(x) + 170) % 289);
  const at = (dy) => {
    const values = [];
    for (let a = 0; a < 58; a++) for (let b = 0; b < 58; b++) values.push(cpu.cellular2D([a * SPACING + 0.1, b * SPACING + 0.8 + dy])[0]);
    return values;
  };
  const here = at(0);
  const [r51, r50] = [pearson(here, at(51)), pearson(here, at(50))];
  const summary = `cellular2D F1 against itself moved along y, N = ${here.length}: 51 cells r ${r51.toFixed(3)}, 50 cells r ${r50.toFixed(3)}`;
  expect(Math.abs(r51), summary).toBeGreaterThan(4 / Math.sqrt(here.length));
  expect(Math.abs(r50), summary).toBeLessThan(4 / Math.sqrt(here.length));
});
