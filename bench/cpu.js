// The CPU harness: M samples/s of the float32 reference, the float64 fast path and
// fastnoise-lite's cellular noise (Jordan Peck, MIT, npm fastnoise-lite), all over the same
// raster of points, repeats interleaved as on the GPU.
import FastNoiseLite from 'fastnoise-lite';
import * as cpu from '../src/cpu/index.js';
import { catalogue } from '../src/catalogue.js';
import { summarise } from './stats.js';

const SCALE = 1 / 32;
const Z = 0.5;

/** The pixel centres of a side × side image, cells 32 pixels wide, as x, y, z triples. */
function raster(side) {
  const points = new Float64Array(side * side * 3);
  for (let n = 0; n < side * side; n++) {
    points[3 * n] = ((n % side) + 0.5) * SCALE;
    points[3 * n + 1] = (Math.floor(n / side) + 0.5) * SCALE;
    points[3 * n + 2] = Z;
  }
  return points;
}

// Each case gets its own copy of the loop, made by new Function, so V8's inline caches see
// one noise function each instead of a megamorphic call shared by all of them.
// `step` adds the noise at x, y, z to `sink`, which keeps the work from being optimised away.
function makeLoop(step) {
  return new Function('noise', 'points', 'passes', `
    let sink = 0;
    for (let pass = 0; pass < passes; pass++) {
      for (let n = 0; n < points.length; n += 3) {
        const x = points[n], y = points[n + 1], z = points[n + 2];
        ${step}
      }
    }
    return sink;`);
}

function fastNoiseLite(dimensions) {
  const noise = new FastNoiseLite();
  noise.SetNoiseType(FastNoiseLite.NoiseType.Cellular);
  noise.SetFrequency(1);
  noise.SetCellularDistanceFunction(FastNoiseLite.CellularDistanceFunction.Euclidean);
  noise.SetCellularReturnType(FastNoiseLite.CellularReturnType.Distance2);
  noise.SetCellularJitter(1);
  return {
    id: `fastnoise-lite ${dimensions}D`,
    label: `fastnoise-lite cellular ${dimensions}D (Euclidean, Distance2, frequency 1, jitter 1)`,
    reference: null,
    noise,
    loop: makeLoop(`sink += noise.GetNoise(x, y${dimensions === 3 ? ', z' : ''});`),
  };
}

/** Every CPU case: { id, label, reference, noise, loop }. */
export function cpuCases() {
  const cases = [];
  for (const [variant, fast] of Object.entries(cpu.fastFunctions)) {
    const { dimension, defaultJitter } = catalogue[variant];
    const args = dimension === 3 ? `[x, y, z], ${defaultJitter}` : `[x, y], ${defaultJitter}`;
    const loop = () => makeLoop(`const F = noise(${args}); sink += F[0] + F[1];`);
    cases.push({ id: `${variant} reference`, label: `${variant}, float32 reference`, reference: null, noise: cpu[variant], loop: loop() });
    cases.push({ id: `${variant} fast`, label: `${fast.name}, float64`, reference: `${variant} reference`, noise: fast, loop: loop() });
  }
  cases.push(fastNoiseLite(2), fastNoiseLite(3));
  return cases;
}

/**
 * Times every CPU case: a warm-up pass, as many passes over the raster as fill `seconds`,
 * then `repeats` interleaved rounds.
 * @param {{ repeats: number, seconds: number, side?: number, log?: (line: string) => void }} options
 */
export function benchCPU({ repeats, seconds, side = 256, log = () => {} }) {
  const points = raster(side);
  const count = points.length / 3;
  const cases = cpuCases().map((entry) => ({ ...entry, samples: [] }));
  const time = ({ loop, noise }, passes) => {
    const start = performance.now();
    const sink = loop(noise, points, passes);
    const elapsed = (performance.now() - start) / 1000;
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
    rows: cases.map(({ id, label, reference, passes, samples }) => ({ id, label, reference, passes, samples, ...summarise(samples) })),
  };
}
