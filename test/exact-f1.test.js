// The 2x2 and 2x2x2 searches picked by quadrant: their block alone holds the exact F1 at
// every jitter up to their bound (7/12 in 2D, 42/107 in 3D; the argument is in their GLSL
// headers), and not above it, where the Exact functions add the ring around the block, so
// they stay exact. "Exact" is bit for bit: the fast search and the brute force compute each
// point's distance the same way, so a missed nearest point shows as any difference.
// The reference cellular2x2x2 is in the list too: its points sit symmetrically about each
// cube's lower corner, and the 8 corners it searches always surround P, so the same
// argument, and the same bound, holds for it.
//
// The points are not random: they are where a miss is likeliest (test/worst-points.js).
// For every block in a window of cells, P sits on one face of the block and halfway between
// the anchors on the other axes, the tight case of the headers' argument; of those, the
// tests take the points where a float64 model puts the nearest point beyond the face
// closest to beating the nearest point in the block. Random points (npm run accuracy counts
// 10^6 of them per function) almost never come this close. The 2D window is the 289 x 289
// period of cellular2x2Exact's hash, so it holds every neighbourhood that function has; the
// 3D windows and the integer hash's are samples.
import { describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { catalogue } from '../src/catalogue.js';
import { familyOf } from '../src/cpu/families.js';
import { exactSearch } from '../src/cpu/exact-search.js';
import { EUCLIDEAN } from '../src/cpu/metric.js';
import { worstPoints } from './worst-points.js';

const BOUND_2D = 7 / 12;
const BOUND_3D = 42 / 107;
const POINTS = 1000; // per jitter: the lowest margins; the brute force of each costs little
// Blocks per axis in the window: 289, the period, in 2D; in 3D, 24^3 blocks keep the model
// under a second.
const WINDOW = { 2: 289, 3: 24 };
const cases = [
  ['cellular2x2Exact', BOUND_2D],
  ['cellular2x2x2Exact', BOUND_3D],
  ['cellular2x2ExactInt', BOUND_2D],
  ['cellular2x2x2ExactInt', BOUND_3D],
  ['cellular2x2x2', BOUND_3D],
  ['cellular2x2x2Int', BOUND_3D],
];
// Squared distances near 1 in float32 round by about 2^-24 each: margins within this of 0
// are ties, which the model cannot call.
const TIE = 2 ** -16;
// A thousandth above the bound: where the tight case, if the hash holds it, must miss.
const ABOVE = 1 + 2 ** -10;

/** F1 of the function's block alone, without the rings an Exact function adds above its bound. */
function blockAlone(variant) {
  const family = familyOf(variant);
  const block = { ...catalogue[variant].block, rings: 0 };
  return (p, jitter) => {
    const cell = p.map(Math.floor);
    return exactSearch(family, EUCLIDEAN, cell, p.map((v, axis) => Math.fround(v - cell[axis])), jitter, block);
  };
}

/** The indices of the points where `search` (the function, or its block alone) gives an F1 that is not the brute force's. */
function wrongF1(variant, jitter, points, search = cpu[variant]) {
  const components = catalogue[variant].dimension;
  const wrong = [];
  for (let i = 0; i < points.length; i += components) {
    const p = Array.from(points.subarray(i, i + components));
    if (search(p, jitter)[0] !== cpu.bruteForce(variant, p, jitter)[0]) wrong.push(i / components);
  }
  return wrong;
}

test.each(cases.filter(([variant]) => variant.includes('Exact')))('%s defaults to its bound', (variant, bound) => {
  expect(catalogue[variant].defaultJitter).toBe(bound);
});

const models = {};
/** The worst points of a case at one of its jitters; one pass of the model ranks them all. */
function worstAt([variant, bound], jitter) {
  const jitters = [0.25, bound / 2, bound, bound * ABOVE, 1];
  const { dimension, hash, points } = catalogue[variant];
  // 'corner': the points sit about each cube's lower corner; the others about its centre.
  const anchor = points === 'corner' ? 0 : 0.5;
  models[variant] ??= worstPoints({ dimensions: dimension, family: hash, anchor, size: WINDOW[dimension], jitters, count: POINTS });
  return models[variant][jitters.indexOf(jitter)];
}

describe.each(cases)('%s', (...spec) => {
  const [variant, bound] = spec;

  test.each([0.25, bound / 2, bound])(`F1 is exact at the ${POINTS} worst points at jitter %f, up to the bound`, (jitter) => {
    const { points, margins } = worstAt(spec, jitter);
    // The headers' argument: nothing beyond the block is nearer, whatever the offsets.
    expect(margins[0], 'the model puts a point beyond the block nearer').toBeGreaterThanOrEqual(-TIE);
    const wrong = wrongF1(variant, jitter, points);
    expect(wrong.length, `${variant}, jitter ${jitter.toFixed(4)}: wrong F1 at ${wrong.length} of ${POINTS} points, lowest margin ${margins[0].toExponential(2)}`).toBe(0);
  });

  const exact = catalogue[variant].block.rings > 0;
  test(`at jitter 1, above the bound, the block alone is wrong exactly where the model puts a point beyond it nearer${exact ? '; the function, with its ring, is right everywhere' : ''}`, () => {
    const { points, margins } = worstAt(spec, 1);
    const nearerOutside = margins.flatMap((margin, n) => (margin < -TIE ? [n] : []));
    expect(nearerOutside.length).toBeGreaterThan(0);
    const undecided = new Set(margins.flatMap((margin, n) => (Math.abs(margin) <= TIE ? [n] : [])));
    expect(wrongF1(variant, 1, points, exact ? blockAlone(variant) : cpu[variant]).filter((n) => !undecided.has(n))).toEqual(nearerOutside);
    if (exact) expect(wrongF1(variant, 1, points)).toEqual([]);
  });
});

// The tight case needs the block's nearest cells' points at their extremes away from P and
// the outside one's at its extreme towards it. cellular2x2Exact's hash has 7 offsets per
// axis, the extremes among them, and its period holds every neighbourhood: the case is
// there. (The other hashes' windows come no closer than the lowest margins reported above.)
test('cellular2x2Exact: the bound is tight: the worst point is a tie, and a thousandth above the bound the block alone is wrong there, the function right', () => {
  const spec = cases[0];
  const [variant, bound] = spec;
  const { points, margins } = worstAt(spec, bound);
  expect(Math.abs(margins[0]), `lowest margin at the bound ${margins[0].toExponential(2)}`).toBeLessThanOrEqual(TIE);
  expect(wrongF1(variant, bound * ABOVE, points.subarray(0, 2), blockAlone(variant))).toEqual([0]);
  expect(wrongF1(variant, bound * ABOVE, points.subarray(0, 2))).toEqual([]);
});
