// The conditional rings and shells of the configurable functions, run on the GPU. Most of
// them are never taken at any natural point (the 3D shell three away and the 4D shells three
// and four away need F1 past 2.07 and 3.07, which no tested point reaches), so here each
// function's GLSL is drawn with every ring condition forced true, against the CPU searching
// every cell those loops cover (F1 and F2 are then the lowest two over the whole widened
// block on both sides). Then the same functions with GLSL ES 1.00's constant trip counts
// (every ring loop runs, its body guarded by the condition), at natural conditions, against
// the CPU reference as it is.
import { afterAll, describe, expect, test } from 'vitest';
import { createCellularSampler, catalogue } from '../src/index.js';
import * as snippets from '../src/generated/glsl.js';
import * as cpu from '../src/cpu/index.js';
import { exactSearch } from '../src/cpu/exact-search.js';
import { cellularCell } from '../src/cpu/cell.js';
import { cellularGrad } from '../src/cpu/gradient.js';
import { smoothF1, offsetsWithin } from '../src/cpu/smooth.js';
import { nearestThree } from '../src/cpu/f3.js';
import { cellDelta, cellOf } from '../src/cpu/nearest-cells.js';
import { webgl2 } from './gl.js';
import { describeDeltas, expectAgreement, measure, pointsAround } from './gpu-compare.js';
import { SETTINGS } from './periodic-settings.js';
import { FAR_METRICS, configuredOf, shellCells, shellLowest, shellSmooth } from './far-shells.js';

const TOLERANCE = 1e-5;
const EVERY_METRIC = [{ metric: 'euclidean' }, { metric: 'manhattan' }, { metric: 'chebyshev' }, { metric: 'minkowski', minkowski: 3 }, { metric: 'minkowski', minkowski: 1.1 }];
const EUCLIDEAN_ONLY = [{ metric: 'euclidean' }];
const COUNT = { 2: 4096, 3: 1024, 4: 256 };
// Two of each dimension's settings: a small period (every tile border near) and an untiled seed.
const PICKED = [0, 3];
const label = ({ metric, minkowski }) => (metric === 'minkowski' ? `minkowski p ${minkowski}` : metric);

// Each ring condition of a snippet, "bool name = condition;", as the search files state it.
const CONDITION = /^(\s*bool \w+ = )([^;]+);/gm;
// GLSL ES 3.00's run-time trip count, and ES 1.00's constant one (glsl/cellular-outside.glsl).
const ES300_RING = '#define CELLULAR_RING(count, taken) ((taken) ? (count) : 0)';
const ES100_RING = '#define CELLULAR_RING(count, taken) (count)';

/** Whether a configurable 3D or 4D search compiles its shells beyond the ring two away (Manhattan and Minkowski). */
const farShells = ({ metric }) => metric === 'manhattan' || metric === 'minkowski';

/** How many cells from P's cell the widest search of `drawn` reaches under this metric, every loop taken. */
function reach(drawn, options) {
  const { dimension, block } = catalogue[drawn];
  if (drawn.endsWith('Smooth')) return block.to + (farShells(options) && dimension === 3 ? 1 : 0);
  if (!farShells(options)) return 2;
  return { 2: 2, 3: 3, 4: 4 }[dimension];
}

const wide = (radius) => Object.freeze({ from: -radius, to: radius, quadrant: false, rings: 0, provenFrom: 0 });

/** P = cell + fraction of a float32 point, as the GLSL's floor and fract see it. */
function split(p) {
  const cell = Array.from(p, Math.floor);
  return { cell, fraction: Array.from(p, (v, axis) => Math.fround(v - cell[axis])) };
}

/**
 * The CPU function that searches every cell the forced GLSL searches: `drawn` over the block
 * of `radius` cells around P's cell (around a's cell for the sphere radius's neighbour).
 */
function forcedReference(drawn, radius) {
  const { returns, value } = catalogue[drawn];
  if (value === 'sphere radius') {
    const around = offsetsWithin(catalogue[drawn].dimension, 2).filter((c) => c.some((v) => v !== 0));
    return (p, jitter, options) => {
      const { family } = configuredOf(drawn, options);
      const point = Array.from(p);
      const { pi, pf } = cellOf(point, family);
      const A = cellularCell(point, jitter, wide(radius), configuredOf(drawn, options)).nearest.map((v, axis) => Math.floor(v) - Math.floor(point[axis]));
      const j = Math.fround(jitter);
      const a = cellDelta(pi, pf, A, j, family);
      let d2 = 100;
      for (const c of around) {
        const b = cellDelta(pi, pf, c.map((v, axis) => v + A[axis]), j, family);
        let sum = 0;
        for (let axis = 0; axis < a.length; axis++) sum = Math.fround(sum + Math.fround(Math.fround(b[axis] - a[axis]) ** 2));
        d2 = Math.min(d2, sum);
      }
      return Math.fround(0.5 * Math.fround(Math.sqrt(d2)));
    };
  }
  if (drawn.endsWith('Smooth')) return (p, jitter, options) => smoothF1(Array.from(p), jitter, options.smoothness, radius, configuredOf(drawn, options));
  if (returns === 'vec3') return (p, jitter, options) => nearestThree(Array.from(p), jitter, radius, configuredOf(drawn, options));
  if (returns.endsWith('CellResult')) return (p, jitter, options) => cellularCell(Array.from(p), jitter, wide(radius), configuredOf(drawn, options));
  if (returns.endsWith('GradResult')) return (p, jitter, options) => cellularGrad(Array.from(p), jitter, wide(radius), configuredOf(drawn, options));
  return (p, jitter, options) => {
    const { family, metric } = configuredOf(drawn, options);
    const { cell, fraction } = split(p);
    return exactSearch(family, metric, cell, fraction, jitter, wide(radius));
  };
}

// Every configurable function with a conditional ring, under the metrics it takes. Edge is
// left to edge.test.js (its outer ring) and the Edge work beside this.
const FUNCTIONS = [
  ['cellular2D', EVERY_METRIC],
  ['cellular3D', EVERY_METRIC],
  ['cellular4D', EVERY_METRIC],
  ['cellular2DCell', EVERY_METRIC],
  ['cellular3DCell', EVERY_METRIC],
  ['cellular3DSmooth', EVERY_METRIC],
  ['cellular2DF3', EVERY_METRIC],
  ['cellular3DF3', EVERY_METRIC],
  ['cellular2DGrad', EUCLIDEAN_ONLY],
  ['cellular3DGrad', EUCLIDEAN_ONLY],
  ['cellular2DSphereRadius', EUCLIDEAN_ONLY],
  ['cellular3DSphereRadius', EUCLIDEAN_ONLY],
  ['cellularSlice2D', EUCLIDEAN_ONLY],
];

const samplers = [];
afterAll(() => samplers.forEach((s) => s.dispose()));

/** The WebGL2 sampler of `variant`'s configurable counterpart, its snippet passed through `patch`. */
function patchedSampler(variant, options, patch) {
  const drawn = catalogue[variant].configurable;
  const gpu = createCellularSampler(webgl2(), { variant, configurable: true, ...options, snippets: { ...snippets, [drawn]: patch(snippets[drawn]) } });
  samplers.push(gpu);
  return gpu;
}

/** Samples a patched program and measures it against `reference`, printing and asserting every float within TOLERANCE. */
function expectPatchedAgreement(variant, options, patch, reference, what) {
  const drawn = catalogue[variant].configurable;
  const { dimension } = catalogue[drawn];
  const gpu = patchedSampler(variant, options, patch);
  for (const n of PICKED) {
    const setting = SETTINGS[dimension][n];
    for (const jitter of [0.6, 1]) {
      const points = pointsAround(n * 31 + jitter * 10 + dimension, dimension, n === 0 ? 0 : 1e4, COUNT[dimension]);
      const smoothness = drawn.endsWith('Smooth') ? 0.6 : undefined;
      const values = gpu.sample(points, { jitter, ...setting, ...(smoothness === undefined ? {} : { smoothness }) });
      expect(webgl2().getError()).toBe(webgl2().NO_ERROR);
      const comparison = measure(values, variant, points, { jitter, configurable: true, ...options, ...setting, smoothness }, reference);
      const message = `${drawn} ${label(options)} ${what}, period ${setting.period}, seed ${setting.seed}, jitter ${jitter}`;
      console.log(describeDeltas(message, comparison));
      expectAgreement(comparison, message, TOLERANCE);
    }
  }
}

describe.each(FUNCTIONS)('configurable %s', (variant, metricsTaken) => {
  const drawn = catalogue[variant].configurable;

  test.each(metricsTaken.map((options) => [label(options), options]))('every ring condition forced true matches the CPU searching those cells, %s', (name, options) => {
    const radius = reach(drawn, options);
    let forced = 0;
    const patch = (source) => {
      const patched = source.replace(CONDITION, (_, head) => {
        forced++;
        return `${head}true;`;
      });
      expect(forced, `${drawn}: ring conditions found`).toBeGreaterThan(0);
      return patched;
    };
    expectPatchedAgreement(variant, options, patch, forcedReference(drawn, radius), `rings forced (CPU over ${2 * radius + 1} cells a side)`);
  });

  test.each(metricsTaken.map((options) => [label(options), options]))('with GLSL ES 1.00\'s constant trip counts matches the CPU, %s', (name, options) => {
    const patch = (source) => {
      expect(source).toContain(ES300_RING);
      return source.replace(ES300_RING, ES100_RING);
    };
    expectPatchedAgreement(variant, options, patch, cpu[drawn], 'ES 1.00 trip counts');
  });
});

test('the forced patch changes what a search returns where the ring matters, so it reaches the GPU', () => {
  // Under Manhattan at jitter 1 the 3D ring two away holds a nearer F2 at some points; forcing
  // it must then move F2 on the GPU: the patch is not silently lost.
  const options = { metric: 'manhattan' };
  const setting = SETTINGS[3][0];
  const points = pointsAround(5, 3, 0, 1024);
  const natural = patchedSampler('cellular3D', options, (s) => s).sample(points, { jitter: 1, ...setting });
  const forced = patchedSampler('cellular3D', options, (s) => s.replace(CONDITION, (_, head) => `${head}true;`)).sample(points, { jitter: 1, ...setting });
  let moved = 0;
  for (let n = 0; n < natural.length; n += 2) if (forced[n + 1] < natural[n + 1]) moved++;
  expect(moved, 'points whose F2 the forced rings lowered').toBeGreaterThan(0);
});

// Forced, the far shells (3D: three away; 4D: three and four away) ran, but at no tested point
// did one of their points become F1, F2 or F3, so a shell loop that visited the wrong cells,
// or computed too large a distance, would still pass above. Here each far shell alone is
// drawn: the result is reset just before its loop, so what comes back is that shell's own
// lowest values, against the CPU over exactly those cells.

const SHELL_3D = 'bool shell = ring && compared.x > cellularOutsideBlock(Pc, 1.0, jitter);';
const SHELL3_4D = 'bool shell3 = ring && compared.x > cellularOutsideBlock(Pc, 1.0, jitter);';
const SHELL4_4D = 'bool shell4 = shell3 && compared.x > cellularOutsideBlock(Pc, 2.0, jitter);';
const FAR_SHELLS = [
  ['cellular3D', 'the shell three away', [[SHELL_3D, 'bool shell = true; compared = vec2(10000.0);']], shellLowest('cellularPeriodic3D', 3, 2)],
  ['cellular4D', 'the shell three away', [[SHELL3_4D, 'bool shell3 = true; compared = vec2(10000.0);'], [SHELL4_4D, 'bool shell4 = false;']], shellLowest('cellularPeriodic4D', 3, 2)],
  ['cellular4D', 'the shell four away', [[SHELL3_4D, 'bool shell3 = false;'], [SHELL4_4D, 'bool shell4 = true; compared = vec2(10000.0);']], shellLowest('cellularPeriodic4D', 4, 2)],
  ['cellular3DCell', 'the shell three away', [['bool shell = ring && dist.x > cellularOutsideBlock(Pc, 1.0, jitter);', 'bool shell = true; dist = vec2(10000.0);']], shellCells('cellularPeriodic3DCell', 3)],
  ['cellular3DF3', 'the shell three away', [['bool shell = ring && F.x > cellularOutsideBlock(Pc, 1.0, jitter);', 'bool shell = true; F = vec3(10000.0);']], shellLowest('cellularPeriodic3DF3', 3, 3)],
  ['cellular3DSmooth', 'the shell three away', [['bool shell = nearest > cellularOutsideBlock(Pc, 1.0, jitter);', 'bool shell = true; nearest = 100.0; sum = 0.0;']], shellSmooth('cellularPeriodic3DSmooth', 3)],
];

describe.each(FAR_SHELLS)('configurable %s, %s alone', (variant, shell, replacements, reference) => {
  test.each(FAR_METRICS.map((options) => [label(options), options]))('matches the CPU over that shell\'s cells, %s', (name, options) => {
    const patch = (source) =>
      replacements.reduce((patched, [from, to]) => {
        expect(patched, `${variant}: the line to patch`).toContain(from);
        return patched.replace(from, to);
      }, source);
    expectPatchedAgreement(variant, options, patch, reference, `${shell} alone`);
  });
});
