// The settings of the configurable functions' tests, GLSL (periodic.test.js) and WGSL
// (wgsl-features.test.js): the period and seed of each centre's comparison with the CPU, per
// dimension, and the periods and point pairs of the tile-border checks.
export const SETTINGS = {
  2: [
    { period: [3, 5], seed: 0 },
    { period: [16, 16], seed: 1 },
    { period: [289, 289], seed: 9 },
    { period: [100, 37], seed: 16 },
    { period: [1, 289], seed: 7 },
  ],
  3: [
    { period: [3, 5, 7], seed: 0 },
    { period: [16, 16, 16], seed: 1 },
    { period: [289, 289, 289], seed: 9 },
    { period: [100, 37, 2], seed: 16 },
    { period: [1, 289, 64], seed: 7 },
  ],
  4: [
    { period: [3, 5, 7, 2], seed: 0 },
    { period: [16, 16, 16, 16], seed: 1 },
    { period: [289, 289, 289, 289], seed: 9 },
    { period: [100, 37, 2, 289], seed: 16 },
    { period: [1, 289, 64, 5], seed: 7 },
  ],
};

// Tile borders: points whose coordinates lie on a 1/64 grid stay exact in float32 when a
// period is added (|P| < 2^17), so both sides of a border see the same fract(P) bit for bit.
const GRID = 64;
export const PERIODS = {
  2: [[1, 1], [2, 3], [7, 7], [16, 10], [100, 37], [289, 289]],
  3: [[1, 1, 1], [2, 3, 5], [7, 16, 10], [100, 37, 289]],
};

/** Points on each border face of the tile [0, period) and the same points moved by whole periods. */
export function borderPairs(period, next) {
  const pairs = [];
  for (let axis = 0; axis < period.length; axis++) {
    for (let n = 0; n < 48; n++) {
      const p = period.map((size) => Math.floor(next() * size * GRID) / GRID);
      p[axis] = n % 2 === 0 ? 0 : 1 / GRID; // on the border, or one step inside it
      for (const times of [1, -3, 7]) {
        const q = p.slice();
        q[axis] += times * period[axis];
        pairs.push([p, q]);
      }
      const corner = p.map((c, i) => c + period[i]);
      pairs.push([p, corner]);
    }
  }
  // Far from the origin too: the same tile position 10^5 / period tiles away on every axis.
  const far = period.map((size) => Math.round(1e5 / size) * size);
  for (let n = 0; n < 64; n++) {
    const p = period.map((size) => Math.floor(next() * size * GRID) / GRID);
    pairs.push([p, p.map((c, i) => c + far[i])]);
  }
  return pairs;
}
