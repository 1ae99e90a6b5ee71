// Worst-case points for the quadrant searches (cellular2x2Exact and kin): the points where a
// miss of the true F1 is most likely, picked by a float64 model of the block and the cells
// around it. The model reads each cell's feature point with the CPU reference's own hash
// and offset functions, so the cells it ranks are the cells the search sees; the tests then
// compare only the search with the brute force.
import { f32, fract, mod289, permute } from '../src/cpu/float32.js';
import { centredOffset2D, offset3D } from '../src/cpu/feature-points.js';
import { pcg3d, unit } from '../src/cpu/pcg.js';

const SIX_SEVENTHS = f32(6 / 7);
const THREE_SEVENTHS = f32(3 / 7);
const FIVE_SIXTHS = f32(5 / 6);
const FIVE_TWELFTHS = f32(5 / 12);
const hash = new Uint32Array(3);

/**
 * Each hash family's (the catalogue's `hash`) feature-point offset at jitter 1 for the cell
 * `r` steps from P's cell, written into `out`, hashed as the searches hash it: the
 * permutation polynomial chains mod289(floor(P)) + r axis by axis; pcg3d hashes the integer
 * cell floor(P) + r.
 */
export const families = {
  mod289(P, r, out) {
    let h = permute(f32(mod289(Math.floor(P[0])) + r[0]));
    for (let axis = 1; axis < P.length; axis++) h = permute(f32(f32(h + mod289(Math.floor(P[axis]))) + r[axis]));
    (P.length === 2 ? centredOffset2D : offset3D)(h, out);
  },
  pcg3d(P, r, out) {
    pcg3d((Math.floor(P[0]) + r[0]) | 0, (Math.floor(P[1]) + r[1]) | 0, P.length === 3 ? (Math.floor(P[2]) + r[2]) | 0 : 0, hash);
    for (let axis = 0; axis < 2; axis++) out[axis] = f32(f32(unit(hash[axis]) * SIX_SEVENTHS) - THREE_SEVENTHS);
    if (P.length === 3) out[2] = f32(f32(unit(hash[2]) * FIVE_SIXTHS) - FIVE_TWELFTHS);
  },
};

const below = (x) => {
  const f = new Float32Array([x]);
  new Int32Array(f.buffer)[0] -= 1;
  return f[0];
};

/**
 * The candidates: for each block of 2^d cells with lower cell in [0, size)^d and each of its
 * 2d faces, P on that face (on the anchor plane of the block's lower cells, or a float32 step
 * inside the plane of its upper cells) and halfway between the anchors on every other axis.
 * That is the tight case of the headers' argument: the cells beyond the face are nearest to
 * P, and the block's own points can be farthest from it.
 */
function candidates(dimensions, anchor, size) {
  const count = size ** dimensions * 2 * dimensions;
  const points = new Float32Array(count * dimensions);
  const faces = new Int8Array(count);
  const c = new Array(dimensions);
  let n = 0;
  for (let block = 0; block < size ** dimensions; block++) {
    for (let axis = 0, m = block; axis < dimensions; axis++, m = Math.floor(m / size)) c[axis] = m % size;
    for (let face = 0; face < dimensions; face++) {
      for (const side of [-1, 1]) {
        for (let axis = 0; axis < dimensions; axis++) {
          const at = c[axis] + anchor + (axis !== face ? 0.5 : side < 0 ? 0 : 1);
          points[n * dimensions + axis] = axis === face && side > 0 ? below(at) : at;
        }
        faces[n++] = side * (face + 1);
      }
    }
  }
  return { points, faces, count };
}

/**
 * For each of `jitters`, the `count` candidate points where the nearest point beyond the
 * block's face comes nearest to beating the nearest point in the block, as
 * { points: Float32Array, margins } with margins[n] = (that outside d²) - (inside d²) at
 * point n in the model's float64, lowest first: negative where the 2^d search must miss F1.
 * @param {{ dimensions: 2 | 3, family: keyof families, anchor: number, size: number, jitters: number[], count: number }} options
 */
export function worstPoints({ dimensions, family, anchor, size, jitters, count }) {
  const offsetOf = families[family];
  const all = candidates(dimensions, anchor, size);
  const margins = jitters.map(() => new Float64Array(all.count));
  const P = new Array(dimensions);
  const r = new Array(dimensions);
  const lower = new Array(dimensions);
  const out = new Float64Array(3);
  const inside = new Float64Array(jitters.length);
  const outside = new Float64Array(jitters.length);
  // Lowers best[t] to the squared distance from P to cell r's point at jitters[t].
  const nearer = (best) => {
    offsetOf(P, r, out);
    jitters.forEach((jitter, t) => {
      let d = 0;
      for (let axis = 0; axis < dimensions; axis++) d += (fract(P[axis]) - (r[axis] + anchor) + f32(jitter) * out[axis]) ** 2;
      best[t] = Math.min(best[t], d);
    });
  };
  for (let n = 0; n < all.count; n++) {
    for (let axis = 0; axis < dimensions; axis++) {
      P[axis] = all.points[n * dimensions + axis];
      // The search's block, from P's cell: down one where P is below its cell's anchor.
      lower[axis] = fract(P[axis]) < anchor ? -1 : 0;
    }
    const face = Math.abs(all.faces[n]) - 1;
    const beyond = all.faces[n] < 0 ? lower[face] - 1 : lower[face] + 2;
    inside.fill(Infinity);
    outside.fill(Infinity);
    for (let corner = 0; corner < 2 ** dimensions; corner++) {
      for (let axis = 0; axis < dimensions; axis++) r[axis] = lower[axis] + ((corner >> axis) & 1);
      nearer(inside);
      if ((corner >> face) & 1) continue;
      r[face] = beyond;
      nearer(outside);
    }
    margins.forEach((m, t) => (m[n] = outside[t] - inside[t]));
  }
  return margins.map((m) => {
    const threshold = Float64Array.from(m).sort()[count - 1];
    const chosen = [];
    for (let n = 0; n < all.count && chosen.length < count; n++) if (m[n] <= threshold) chosen.push(n);
    chosen.sort((a, b) => m[a] - m[b]);
    return {
      points: Float32Array.from(chosen.flatMap((n) => Array.from(all.points.subarray(n * dimensions, (n + 1) * dimensions)))),
      margins: chosen.map((n) => m[n]),
    };
  });
}
