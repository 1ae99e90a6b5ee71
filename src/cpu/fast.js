// The cellular functions on the CPU in plain float64 arithmetic: the same feature points
// as the float32 reference, read from lookup tables, with the distances in doubles.
// Several times faster than the reference; use it when speed matters more than matching
// the GPU bit for bit. For inputs that are float32 values (what a GPU would see), F1 and
// F2 agree with the reference's to within FAST_AGREEMENT. Other inputs are used at full
// double precision, so far from the origin they give the noise the float32 functions
// would give at the nearest float32 point, only without its rounding.
import { permute } from './float32.js';
import { familyOf, TABLE_ORIGIN } from './families.js';
import { isPlainPoint } from './point.js';
import { checkPoint } from '../checks.js';
import { checkJitter } from './entry-points.js';
import { catalogue } from '../catalogue.js';

/**
 * The largest |F − F_reference| of the fast functions on float32 inputs, for F1 and F2
 * alike: four float32 ulps of a distance in [1, 2). The reference rounds each of a
 * distance's few operations to float32; the test finds at most about 1.5 such ulps.
 */
export const FAST_AGREEMENT = 4 * 2 ** -23;

// permute(x) for every x the searches ask for: a cell coordinate (0..288) plus an offset
// (-1..1), then a hash (0..288) plus a coordinate plus an offset. The hash is an integer
// polynomial mod 289, exact in float32, so the table holds the reference's values; and a
// plain integer modulo finds the same cells as the reference's float32 mod289, whose
// occasional 289 in place of 0 (for some negative multiples of 289) hashes the same.
const PERMUTE_FROM = -1;
const PERMUTE = Int32Array.from({ length: 288 + 288 + 1 - PERMUTE_FROM + 1 }, (_, n) => permute(n + PERMUTE_FROM));

/** An integer cell mod 289, in 0..288 (-0 for -0). */
function mod289(cell) {
  const m = cell % 289;
  return m < 0 ? m + 289 : m;
}

// The families' offsets of hashes 0..288, each read through the last permute of the chain:
// the offset of permute(n + PERMUTE_FROM) at n, so a cell costs one lookup less.
const lane = (table) => table.subarray(TABLE_ORIGIN, TABLE_ORIGIN + 289);
const permuted = (table) => Float64Array.from(PERMUTE, (h) => lane(table)[h]);
const CENTRED = familyOf('cellular2D');
const SHIFTED = familyOf('cellular2x2');
const CENTRED_X = permuted(CENTRED.offsetX);
const CENTRED_Y = permuted(CENTRED.offsetY);
const SHIFTED_X = permuted(SHIFTED.offsetX);
const SHIFTED_Y = permuted(SHIFTED.offsetY);
const OFFSET_Z = permuted(CENTRED.offsetZ);
const REACH_XY = Math.max(...lane(CENTRED.offsetX).map(Math.abs), ...lane(CENTRED.offsetY).map(Math.abs));

// Order and branches, measured (notes/issue-14-perfcpu.md): the F1/F2 updates' mispredicted
// branches cost more than the arithmetic, so the searches visit cells nearest first (P's
// own, then the side P leans to, then the other), after which most cells fail `d < f2`
// and the branch is guessed right. Any visiting order gives the same F1 and F2: they are
// the two least of the same distances.

/**
 * The 3x3 search (`count` 3: cells -1..1, nearest first) or the 2x2 (`count` 2: cells 0..1),
 * every cell: a skip test costs more here than the cells it saves.
 */
function search2D(x, y, jitter, offsetX, offsetY, count) {
  const fx = Math.floor(x);
  const fy = Math.floor(y);
  const pix = mod289(fx) - PERMUTE_FROM;
  const piy = mod289(fy) - PERMUTE_FROM;
  const pfx = x - fx;
  const pfy = y - fy;
  // The second cell along each axis: the side P leans to (for 2x2, cell 1); the third the other.
  const sx = count === 2 || pfx >= 0.5 ? 1 : -1;
  const sy = count === 2 || pfy >= 0.5 ? 1 : -1;
  let f1 = Infinity;
  let f2 = Infinity;
  for (let a = 0; a < count; a++) {
    const i = a === 0 ? 0 : a === 1 ? sx : -sx;
    const hx = PERMUTE[pix + i] + piy;
    const cx = pfx - (i + 0.5);
    for (let b = 0; b < count; b++) {
      const j = b === 0 ? 0 : b === 1 ? sy : -sy;
      const h = hx + j;
      const dx = cx + jitter * offsetX[h];
      const dy = pfy - (j + 0.5) + jitter * offsetY[h];
      const d = dx * dx + dy * dy;
      if (d < f1) {
        f2 = f1;
        f1 = d;
      } else if (d < f2) f2 = d;
    }
  }
  return [Math.sqrt(f1), Math.sqrt(f2)];
}

// The 3D searches visit cubes nearest first along each axis and skip the rest of a column
// or row once no point in it can come nearer than the F2 found so far. (Worley's 1996
// algorithm prunes so; the GLSL does not, since on a GPU the branch costs more. Testing each
// cube along z too was slower.) The skip is exact in floating point: for a cube at gap g ≥ 0
// along an axis, |c + jitter·o| rounds to at least |c| − jitter·reach rounded, since rounding
// is monotone and |jitter·o| ≤ jitter·reach once rounded; so each rounded square, and their
// rounded sum, is at least the skip test's, and a skipped cube's distance is ≥ F2. Along the
// order the gaps only grow, so what follows a skipped cube is skipped too. The orders are for
// a search of -1..1 and of 0..1, with P below or above the middle.
const THREE = [Int8Array.of(0, -1, 1), Int8Array.of(0, 1, -1)];
const TWO = [Int8Array.of(0, 1), Int8Array.of(1, 0)];

/** The squared distance along one axis from P to the nearest place a point can take. */
function gapSquared(c, reach) {
  const gap = Math.abs(c) - reach;
  return gap > 0 ? gap * gap : 0;
}

function search3D(x, y, z, jitter, anchor, orders) {
  const fx = Math.floor(x);
  const fy = Math.floor(y);
  const fz = Math.floor(z);
  const pix = mod289(fx) - PERMUTE_FROM;
  const piy = mod289(fy) - PERMUTE_FROM;
  const piz = mod289(fz) - PERMUTE_FROM;
  const px = x - fx - anchor;
  const py = y - fy - anchor;
  const pz = z - fz - anchor;
  const middle = 0.5 - anchor;
  const columns = orders[px < middle ? 0 : 1];
  const rows = orders[py < middle ? 0 : 1];
  const layers = orders[pz < middle ? 0 : 1];
  const reachXY = jitter * REACH_XY;
  let f1 = Infinity;
  let f2 = Infinity;
  for (let a = 0; a < columns.length; a++) {
    const i = columns[a];
    const cx = px - i;
    const gx = gapSquared(cx, reachXY);
    if (gx >= f2) break;
    const hx = PERMUTE[pix + i] + piy;
    for (let b = 0; b < rows.length; b++) {
      const j = rows[b];
      const cy = py - j;
      if (gx + gapSquared(cy, reachXY) >= f2) break;
      const hxy = PERMUTE[hx + j] + piz;
      for (let c = 0; c < layers.length; c++) {
        const k = layers[c];
        const h = hxy + k;
        const dx = cx + jitter * CENTRED_X[h];
        const dy = cy + jitter * CENTRED_Y[h];
        const dz = pz - k + jitter * OFFSET_Z[h];
        const d = dx * dx + dy * dy + dz * dz;
        // Far cubes mostly fail the first test, which is then guessed right.
        if (d < f2) {
          if (d < f1) {
            f2 = f1;
            f1 = d;
          } else f2 = d;
        }
      }
    }
  }
  return [Math.sqrt(f1), Math.sqrt(f2)];
}

// The float32 reference's families, by the catalogue name whose points each fast function finds.
if (familyOf('cellular3D') !== CENTRED || familyOf('cellular2x2x2').offsetX !== CENTRED.offsetX) {
  throw new Error('fast.js assumes the 3D families share cellular2D\'s x, y offsets');
}
const ANCHOR_3D = { cellular3D: familyOf('cellular3D').anchor, cellular2x2x2: familyOf('cellular2x2x2').anchor };

/** What the fast twins read of the catalogue, once: a lookup per call would cost more than a 2×2 search. */
const facts = (name) => ({ label: `fast ${name}`, dimension: catalogue[name].dimension, ...catalogue[name].block });
const FACTS_2D = facts('cellular2D');
const FACTS_2X2 = facts('cellular2x2');
const FACTS_3D = facts('cellular3D');
const FACTS_2X2X2 = facts('cellular2x2x2');

/** Checks the arguments of a fast twin; P is used as given, unrounded. */
function check({ label, dimension }, p, jitter) {
  if (!isPlainPoint(p, dimension)) checkPoint(p, dimension, `${label}: point`);
  checkJitter(jitter, label);
}

/**
 * cellular2D in float64: F1 and F2 over a 3x3 cell search, within FAST_AGREEMENT of cellular2D.
 * @param {[number, number]} p [x, y]
 * @param {number} [jitter] in limits.jitter; cellular2D's catalogue defaultJitter if left out
 * @returns {[number, number]} [F1, F2]
 */
export function fastCellular2D(p, jitter = catalogue.cellular2D.defaultJitter) {
  check(FACTS_2D, p, jitter);
  return search2D(p[0], p[1], jitter, CENTRED_X, CENTRED_Y, 3);
}

/**
 * cellular2x2 in float64: F1 and F2 over a 2x2 cell search, within FAST_AGREEMENT of cellular2x2.
 * @param {[number, number]} p [x, y]
 * @param {number} [jitter] in limits.jitter; cellular2x2's catalogue defaultJitter if left out
 * @returns {[number, number]} [F1, F2]
 */
export function fastCellular2x2(p, jitter = catalogue.cellular2x2.defaultJitter) {
  check(FACTS_2X2, p, jitter);
  return search2D(p[0], p[1], jitter, SHIFTED_X, SHIFTED_Y, 2);
}

/**
 * cellular3D in float64: F1 and F2 over a 3x3x3 cell search, within FAST_AGREEMENT of cellular3D.
 * @param {[number, number, number]} p [x, y, z]
 * @param {number} [jitter] in limits.jitter; cellular3D's catalogue defaultJitter if left out
 * @returns {[number, number]} [F1, F2]
 */
export function fastCellular3D(p, jitter = catalogue.cellular3D.defaultJitter) {
  check(FACTS_3D, p, jitter);
  return search3D(p[0], p[1], p[2], jitter, ANCHOR_3D.cellular3D, THREE);
}

/**
 * cellular2x2x2 in float64: F1 and F2 over a 2x2x2 cell search, within FAST_AGREEMENT of cellular2x2x2.
 * @param {[number, number, number]} p [x, y, z]
 * @param {number} [jitter] in limits.jitter; cellular2x2x2's catalogue defaultJitter if left out
 * @returns {[number, number]} [F1, F2]
 */
export function fastCellular2x2x2(p, jitter = catalogue.cellular2x2x2.defaultJitter) {
  check(FACTS_2X2X2, p, jitter);
  return search3D(p[0], p[1], p[2], jitter, ANCHOR_3D.cellular2x2x2, TWO);
}

/** The fast float64 twin of each catalogue function that has one, by the catalogue name. */
export const fastFunctions = Object.freeze({
  cellular2D: fastCellular2D,
  cellular2x2: fastCellular2x2,
  cellular3D: fastCellular3D,
  cellular2x2x2: fastCellular2x2x2,
});
