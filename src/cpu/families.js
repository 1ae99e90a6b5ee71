// The families of feature points the CPU searches: how a cell is hashed and where its hash
// puts the point. A family is plain data (one shape for all, so the search loops that read
// it stay monomorphic); every catalogue function maps to one by its hash, points and
// dimension. The float32 search (search.js) and the float64 fast path (fast.js) read the
// same tables.
import { f32, THREE_SEVENTHS, HALF_SEVENTH, FIVE_TWELFTHS, SIX_SEVENTHS, FIVE_SIXTHS } from './float32.js';
import { centredOffset2D, shiftedOffset2D, offset3D, offset4D } from './feature-points.js';
import { seedTerm } from './tiling.js';
import { mixSeed } from './pcg.js';
import { catalogue } from '../catalogue.js';

/** The cell hashes: the source's permute chain mod 289; the same with wrapped indices and a seed; pcg3d of the int32 cell. */
export const MOD289 = 0;
export const TILED = 1;
export const PCG3D = 2;

// The mod-289 hashes are integers; float32 mod289 gives a few just outside 0..288 (down to
// -8), so the offset tables start below 0: the offset of hash h is table[h + TABLE_ORIGIN].
export const TABLE_ORIGIN = 16;
const TABLE_LENGTH = TABLE_ORIGIN + 289 + TABLE_ORIGIN;

/** Lane `lane` of the offsets `offsetOf` gives every hash the tables cover. */
function offsetTable(offsetOf, lane) {
  const out = new Float64Array(4);
  return Float64Array.from({ length: TABLE_LENGTH }, (_, n) => {
    offsetOf(n - TABLE_ORIGIN, out);
    return out[lane];
  });
}

const CENTRED = [offsetTable(centredOffset2D, 0), offsetTable(centredOffset2D, 1)];
const SHIFTED = [offsetTable(shiftedOffset2D, 0), offsetTable(shiftedOffset2D, 1)];
const DEPTH = offsetTable(offset3D, 2);
const WIDTH_4D = offsetTable(offset4D, 3);

// pcg3d offsets are f32(f32(unit(h) · scale) + bias) per axis (glsl/cellular-pcg.glsl).
const PCG_CENTRED = [SIX_SEVENTHS, -THREE_SEVENTHS];
const PCG_SHIFTED = [SIX_SEVENTHS, HALF_SEVENTH];
const PCG_DEPTH = [FIVE_SIXTHS, -FIVE_TWELFTHS];

/**
 * @typedef {object} CellFamily
 * @property {number} hash MOD289, TILED or PCG3D
 * @property {number} anchor where in its cell a point's offset starts, per axis (0.5: the centre, 0: the lower corner)
 * @property {boolean} lifted whether 2D points also sit off the plane, by the z offset
 * @property {Float64Array} offsetX offset per mod-289 hash + TABLE_ORIGIN (pcg3d: unused)
 * @property {Float64Array} offsetY
 * @property {Float64Array} offsetZ
 * @property {Float64Array} offsetW 4D only: the w offset per mod-289 hash + TABLE_ORIGIN
 * @property {Float64Array} scale pcg3d offset scale per axis
 * @property {Float64Array} bias pcg3d offset bias per axis
 * @property {Float64Array} reach the largest |offset| per axis, so a point lies within jitter · reach of its anchor
 * @property {Float64Array} period TILED: the period per axis
 * @property {number} seed TILED: the seed as the hash adds it
 * @property {number} intSeed PCG3D: the int32 seed, mixed (pcg.js mixSeed): pcg3d's third input in 2D, added after its first round in 3D
 */

/** @returns {Readonly<CellFamily>} */
function family({ hash = MOD289, anchor = 0.5, lifted = false, xy = CENTRED, pcgXY = PCG_CENTRED, period = [289, 289, 289, 289], seed = 0 }) {
  const reach =
    hash === PCG3D
      ? [pcgXY, pcgXY, PCG_DEPTH].map(([scale, bias]) => Math.max(Math.abs(bias), Math.abs(scale + bias)))
      : [...xy, DEPTH].map((table) => Math.max(...table.map(Math.abs)));
  return Object.freeze({
    hash,
    anchor,
    lifted,
    offsetX: xy[0],
    offsetY: xy[1],
    offsetZ: DEPTH,
    offsetW: WIDTH_4D,
    scale: Float64Array.of(pcgXY[0], pcgXY[0], PCG_DEPTH[0]),
    bias: Float64Array.of(pcgXY[1], pcgXY[1], PCG_DEPTH[1]),
    reach: Float64Array.from(reach),
    period: Float64Array.from(period),
    seed: f32(seedTerm(seed)),
    intSeed: 0,
  });
}

// By the catalogue's hash, then points: each layout's family ('corner' is 3D only, 'shifted' 2D only).
const FAMILIES = Object.freeze({
  mod289: { centred: family({}), shifted: family({ xy: SHIFTED }), corner: family({ anchor: 0 }), slice: family({ lifted: true }) },
  pcg3d: { centred: family({ hash: PCG3D }), shifted: family({ hash: PCG3D, pcgXY: PCG_SHIFTED }), corner: family({ hash: PCG3D, anchor: 0 }) },
});

/**
 * The family of a catalogue function's feature points.
 * @param {import('../catalogue.js').CellularFunction} name
 * @returns {Readonly<CellFamily>}
 */
export function familyOf(name) {
  const { hash, points } = catalogue[name];
  const family = FAMILIES[hash][points];
  if (family === undefined) throw new Error(`src/cpu/families.js has no family for ${name}'s ${hash} ${points} points: add it there`);
  return family;
}

/**
 * A mod-289 family with its cell indices wrapped by `period` and a seed hashed in: the
 * configurable functions' points.
 * @param {number[]} period per axis
 * @param {number} seed
 * @param {boolean} [lifted] 2D points also off the plane by the z offset (cellularPeriodicSlice2D's)
 * @returns {Readonly<CellFamily>}
 */
export function tiledFamily(period, seed, lifted = false) {
  // One call after another usually asks for the same tiling: keep the last one.
  const key = `${period} ${seed} ${lifted}`;
  if (key !== lastTiling.key) lastTiling = { key, family: family({ hash: TILED, lifted, period: [...period, 289, 289, 289].slice(0, 4), seed }) };
  return lastTiling.family;
}

let lastTiling = { key: '', family: FAMILIES.mod289.centred };

// The last seeded family of each base: calls one after another usually share their seed.
const lastSeeded = new WeakMap();
/**
 * An integer-hash family with the int32 `seed`.
 * @param {Readonly<CellFamily>} base
 * @param {number} seed an int32
 * @returns {Readonly<CellFamily>}
 */
export function seededFamily(base, seed) {
  if (seed === 0) return base;
  const last = lastSeeded.get(base);
  if (last?.seed === seed) return last.family;
  const family = Object.freeze({ ...base, intSeed: mixSeed(seed) });
  lastSeeded.set(base, { seed, family });
  return family;
}
