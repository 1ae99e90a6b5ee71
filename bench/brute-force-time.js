// Times the brute force (5×5 and 5×5×5 searches) of the current CPU reference against the
// one at another checkout, e.g. the code before the search was made generic:
//   git worktree add /tmp/old-cpu 7bc992b && ln -s "$PWD/node_modules" /tmp/old-cpu/
//   node bench/brute-force-time.js /tmp/old-cpu
// Both run over the same fixed random points at jitter 1, interleaved, each timing the
// median of ROUNDS rounds. With no argument it times the current code only.
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';
import * as cpu from '../src/cpu/index.js';
import { random } from '../test/random.js';

const COUNT = 200000;
const ROUNDS = 7;
const JITTER = 1;

const next = random(2024);
const points2 = Array.from({ length: COUNT }, () => [(next() * 2 - 1) * 1000, (next() * 2 - 1) * 1000]);
const points3 = points2.map(([x, y]) => [x, y, (next() * 2 - 1) * 1000]);

// Each case: the points, and the brute force of each code base as a function of one point.
const current = {
  cellular2D: (p) => cpu.bruteForce('cellular2D', p, JITTER),
  cellular3D: (p) => cpu.bruteForce('cellular3D', p, JITTER),
  cellular2DInt: (p) => cpu.bruteForce('cellular2DInt', p, JITTER),
};

async function before(folder) {
  const old = await import(pathToFileURL(resolve(folder, 'src/cpu/index.js')).href);
  return {
    cellular2D: ([x, y]) => old.exactCellular2D(x, y, JITTER),
    cellular3D: ([x, y, z]) => old.exactCellular3D(x, y, z, JITTER),
    cellular2DInt: ([x, y]) => old.exactCellular2DInt(x, y, JITTER),
  };
}

/** Seconds for one pass of `bruteForce` over `points`; the sum keeps the work from being dropped. */
function time(bruteForce, points) {
  const start = performance.now();
  let sum = 0;
  for (const p of points) sum += bruteForce(p)[1];
  const seconds = (performance.now() - start) / 1000;
  if (!Number.isFinite(sum)) throw new Error('non-finite F2 sum');
  return seconds;
}

const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

const sides = { after: current };
if (process.argv[2]) sides.before = await before(process.argv[2]);
for (const name of Object.keys(current)) {
  const points = name === 'cellular3D' ? points3 : points2;
  const samples = Object.fromEntries(Object.keys(sides).map((side) => [side, []]));
  for (const side of Object.keys(sides)) time(sides[side][name], points); // warm-up
  for (let round = 0; round < ROUNDS; round++) {
    const order = round % 2 ? Object.keys(sides).reverse() : Object.keys(sides);
    for (const side of order) samples[side].push(time(sides[side][name], points));
  }
  const parts = Object.entries(samples).map(([side, s]) => `${side} ${(median(s) * 1000).toFixed(0)} ms`);
  console.log(`${name} brute force, ${COUNT} points, median of ${ROUNDS}: ${parts.join(', ')}`);
}
