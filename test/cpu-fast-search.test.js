// The fast functions visit cells nearest first and skip the 3D cubes that cannot come
// nearer than F2; both must leave F1 and F2 exactly those of every cell of the block,
// visited plainly, in the same double arithmetic.
import { describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { catalogue } from '../src/catalogue.js';
import { familyOf, TABLE_ORIGIN } from '../src/cpu/families.js';
import { permute } from '../src/cpu/float32.js';
import { random } from './random.js';

const mod289 = (cell) => ((cell % 289) + 289) % 289;

/** F1 and F2 of every cell of `name`'s block, the distances computed as fast.js does. */
function plainSearch(name, p, jitter) {
  const { dimension, block } = catalogue[name];
  const { offsetX, offsetY, offsetZ, anchor } = familyOf(name);
  const cell = p.map(Math.floor);
  const distances = [];
  const range = [];
  for (let i = block.from; i <= block.to; i++) range.push(i);
  for (const i of range) {
    for (const j of range) {
      for (const k of dimension === 3 ? range : [0]) {
        const hxy = permute(permute(mod289(cell[0]) + i) + mod289(cell[1]) + j);
        if (dimension === 2) {
          const dx = p[0] - cell[0] - (i + 0.5) + jitter * offsetX[hxy + TABLE_ORIGIN];
          const dy = p[1] - cell[1] - (j + 0.5) + jitter * offsetY[hxy + TABLE_ORIGIN];
          distances.push(dx * dx + dy * dy);
        } else {
          const h = permute(hxy + mod289(cell[2]) + k) + TABLE_ORIGIN;
          const dx = p[0] - cell[0] - anchor - i + jitter * offsetX[h];
          const dy = p[1] - cell[1] - anchor - j + jitter * offsetY[h];
          const dz = p[2] - cell[2] - anchor - k + jitter * offsetZ[h];
          distances.push(dx * dx + dy * dy + dz * dz);
        }
      }
    }
  }
  distances.sort((a, b) => a - b);
  return [Math.sqrt(distances[0]), Math.sqrt(distances[1])];
}

const POINTS = 20000;
// Cells near the origin and far from it, on both sides; fractions anywhere, and on the
// middle and the edges of a cell, where the order of the visit turns.
const CENTRES = [0, -300, 1e5, -3e6];
const FRACTIONS = [0.5, 0, 2 ** -40, 1 - 2 ** -40];

describe.each(Object.keys(cpu.fastFunctions))('fast %s', (name) => {
  const fast = cpu.fastFunctions[name];
  const { dimension } = catalogue[name];

  test.each([...new Set([0, 0.25, catalogue[name].defaultJitter, 1])])('equals the plain search bit for bit, jitter %s', (jitter) => {
    const next = random(dimension * 1000 + jitter * 100);
    let differ = 0;
    let first = '';
    for (let n = 0; n < POINTS; n++) {
      const centre = CENTRES[n % CENTRES.length];
      const p = Array.from({ length: dimension }, () => {
        const cell = centre + Math.floor(next() * 16 - 8);
        return cell + (next() < 0.2 ? FRACTIONS[Math.floor(next() * FRACTIONS.length)] : next());
      });
      const got = fast(p, jitter);
      const want = plainSearch(name, p, jitter);
      if (!Object.is(got[0], want[0]) || !Object.is(got[1], want[1])) {
        differ++;
        first ||= `at [${p}]: [${got}] against [${want}]`;
      }
    }
    expect(differ, `${differ} of ${POINTS} points differ; first ${first}`).toBe(0);
  });
});
