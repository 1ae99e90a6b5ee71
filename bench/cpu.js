// The CPU harness: M samples/s of the float32 reference, the float64 fast path and
// fastnoise-lite's cellular noise (Jordan Peck, MIT, npm fastnoise-lite), all over the same
// raster of points, repeats interleaved as on the GPU. The fast functions and fastnoise-lite
// are also timed at other point spacings and called through a closure, since a ratio that
// holds for one harness only says little (issue 14).
import FastNoiseLite from 'fastnoise-lite';
import * as cpu from '../src/cpu/index.js';
import { catalogue } from '../src/catalogue.js';
import { summarise } from './stats.js';
import { clockNamed } from './clocks.js';

const Z = 0.5;

/**
 * The point spacings, in cells along x and y: pixels of cells 32 pixels wide (the main
 * raster), the spacing of issue 14's second harness, and ten times it (every point in a new
 * cell, so the hashes and branches change at each).
 */
export const SPACINGS = { 'texel': [1 / 32, 1 / 32], '0.137': [0.137, 0.113], '1.37': [1.37, 1.13] };

/** The points of a side × side raster at `spacing`, as x, y, z triples (z a little different at each). */
function raster(side, [sx, sy]) {
  const points = new Float64Array(side * side * 3);
  for (let n = 0; n < side * side; n++) {
    points[3 * n] = ((n % side) + 0.5) * sx;
    points[3 * n + 1] = (Math.floor(n / side) + 0.5) * sy;
    points[3 * n + 2] = sx === SPACINGS.texel[0] ? Z : Z + (n % 7) * sy;
  }
  return points;
}

// Each case gets its own copy of the loop, made by new Function, so V8's inline caches see
// one noise function each instead of a megamorphic call shared by all of them. The source
// names the case: V8 gives copies of the same source text one shared feedback vector, which
// made the fast functions' call polymorphic with the float32 reference's (issue 14).
// `step` adds the noise at x, y, z to `sink`, which keeps the work from being optimised away.
function makeLoop(step, id) {
  return new Function('noise', 'points', 'passes', `// ${id}
    let sink = 0;
    for (let pass = 0; pass < passes; pass++) {
      for (let n = 0; n < points.length; n += 3) {
        const x = points[n], y = points[n + 1], z = points[n + 2];
        ${step}
      }
    }
    return sink;`);
}

// The closure call shape: one loop shared by every case, calling f(x, y, z), as a user's
// code that takes "a noise function" does. (V8 sees many closures at that call.)
const closureLoop = new Function('noise', 'points', 'passes', `
  let sink = 0;
  for (let pass = 0; pass < passes; pass++) {
    for (let n = 0; n < points.length; n += 3) sink += noise(points[n], points[n + 1], points[n + 2]);
  }
  return sink;`);

function fastNoiseLiteNoise() {
  const noise = new FastNoiseLite();
  noise.SetNoiseType(FastNoiseLite.NoiseType.Cellular);
  noise.SetFrequency(1);
  noise.SetCellularDistanceFunction(FastNoiseLite.CellularDistanceFunction.Euclidean);
  noise.SetCellularReturnType(FastNoiseLite.CellularReturnType.Distance2);
  noise.SetCellularJitter(1);
  return noise;
}

function fastNoiseLite(dimensions) {
  return {
    id: `fastnoise-lite ${dimensions}D`,
    label: `fastnoise-lite cellular ${dimensions}D (Euclidean, Distance2, frequency 1, jitter 1)`,
    reference: null,
    noise: fastNoiseLiteNoise(),
    loop: makeLoop(`sink += noise.GetNoise(x, y${dimensions === 3 ? ', z' : ''});`, `fastnoise-lite ${dimensions}D`),
  };
}

/**
 * fastCellular2D/3D and fastnoise-lite at every spacing, called directly and through a
 * closure: { id, label, reference, noise, loop, spacing }. The direct texel cases are the
 * main rows.
 */
function robustnessCases() {
  const cases = [];
  const lite = fastNoiseLiteNoise();
  for (const dimensions of [2, 3]) {
    const fast = dimensions === 2 ? cpu.fastCellular2D : cpu.fastCellular3D;
    const point = dimensions === 2 ? '[x, y]' : '[x, y, z]';
    const closures = {
      fast: dimensions === 2 ? (x, y) => sum(fast([x, y], 1)) : (x, y, z) => sum(fast([x, y, z], 1)),
      lite: dimensions === 2 ? (x, y) => lite.GetNoise(x, y) : (x, y, z) => lite.GetNoise(x, y, z),
    };
    for (const spacing of Object.keys(SPACINGS)) {
      for (const shape of ['direct', 'closure']) {
        if (spacing === 'texel' && shape === 'direct') continue;
        const id = (who) => `${who}, ${spacing}, ${shape}`;
        const where = `points ${spacing === 'texel' ? '1/32' : `${SPACINGS[spacing][0]} × ${SPACINGS[spacing][1]}`} cells apart, called ${shape === 'direct' ? 'directly' : 'through a closure'}`;
        cases.push({
          id: id(fast.name),
          label: `${fast.name}, ${where}`,
          reference: id(`fastnoise-lite ${dimensions}D`),
          spacing,
          noise: shape === 'direct' ? fast : closures.fast,
          loop: shape === 'direct' ? makeLoop(`const F = noise(${point}, 1); sink += F[0] + F[1];`, id(fast.name)) : closureLoop,
        });
        cases.push({
          id: id(`fastnoise-lite ${dimensions}D`),
          label: `fastnoise-lite ${dimensions}D, ${where}`,
          reference: null,
          spacing,
          noise: shape === 'direct' ? lite : closures.lite,
          loop: shape === 'direct' ? makeLoop(`sink += noise.GetNoise(x, y${dimensions === 3 ? ', z' : ''});`, id(`fastnoise-lite ${dimensions}D`)) : closureLoop,
        });
      }
    }
  }
  return cases;
}

const sum = (F) => F[0] + F[1];

/** Every CPU case: { id, label, reference, noise, loop }. */
export function cpuCases() {
  const cases = [];
  for (const [variant, fast] of Object.entries(cpu.fastFunctions)) {
    const { dimension, defaultJitter } = catalogue[variant];
    const args = dimension === 3 ? `[x, y, z], ${defaultJitter}` : `[x, y], ${defaultJitter}`;
    const loop = (id) => makeLoop(`const F = noise(${args}); sink += F[0] + F[1];`, id);
    cases.push({ id: `${variant} reference`, label: `${variant}, float32 reference`, reference: null, noise: cpu[variant], loop: loop(`${variant} reference`) });
    cases.push({ id: `${variant} fast`, label: `${fast.name}, float64`, reference: `${variant} reference`, noise: fast, loop: loop(`${variant} fast`) });
  }
  cases.push(fastNoiseLite(2), fastNoiseLite(3), ...robustnessCases());
  return cases;
}

/**
 * Times every CPU case: a warm-up pass, as many passes over the raster as fill `seconds`,
 * then `repeats` interleaved rounds. `clock` names the clock of bench/clocks.js.
 * @param {{ repeats: number, seconds: number, side?: number, clock?: 'wall' | 'cpu', log?: (line: string) => void }} options
 */
export function benchCPU({ repeats, seconds, side = 256, clock = 'wall', log = () => {} }) {
  const readClock = clockNamed(clock);
  const rasters = Object.fromEntries(Object.entries(SPACINGS).map(([name, spacing]) => [name, raster(side, spacing)]));
  const count = side * side;
  const cases = cpuCases().map((entry) => ({ ...entry, samples: [] }));
  const time = ({ loop, noise, spacing = 'texel' }, passes) => {
    const start = readClock();
    const sink = loop(noise, rasters[spacing], passes);
    const elapsed = readClock() - start;
    if (!Number.isFinite(sink)) throw new Error(`a CPU case returned a non-finite sum (${sink})`);
    return elapsed;
  };
  for (const entry of cases) {
    time(entry, 1);
    entry.passes = Math.max(1, Math.ceil(seconds / time(entry, 1)));
  }
  for (let round = 0; round < repeats; round++) {
    for (let n = 0; n < cases.length; n++) {
      const entry = cases[(n + round) % cases.length];
      entry.samples.push((count * entry.passes) / time(entry, entry.passes) / 1e6);
    }
    log(`CPU round ${round + 1}/${repeats} done`);
  }
  return {
    points: count,
    repeats,
    clock,
    rows: cases.map(({ id, label, reference, passes, samples }) => ({ id, label, reference, passes, samples, ...summarise(samples) })),
  };
}
