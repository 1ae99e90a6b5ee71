// An exhaustive check of a mod-289 search's F1: for every cell of the hash's period, every
// point P of the cell and every jitter up to a cap, is some feature point outside the search
// block strictly nearer than every point inside it? Written in float64 from the layout
// formulas of DESIGN.md, independent of src/cpu, so it checks that code rather than repeats it.
//
// A feature point moves along a segment as jitter grows: point(j) = cell + anchor − j·offset.
// For a point q outside the block and a point p inside it,
//   f(P, j) = |P − p(j)|² − |P − q(j)|²
// is positive exactly where q is nearer than p. It is linear in P, so its maximum over a box
// of P lies at a corner, and quadratic in j, so its maximum over an interval of jitter is at
// an end or at the vertex: the maximum over (box × interval) is computed exactly. If it is
// ≤ 0 for one inner p, q is never nearer than F1 there. A cell of the period is cleared when
// every outer q is ruled out over the whole cell and every jitter; otherwise it is flagged,
// and its (box × interval) is split in halves on every axis until each piece is cleared or
// is small enough to be tested at its centre: a real miss there sets the least jitter at
// which F1 is known wrong, and an unresolved piece bounds the jitter proven exact.
//
// Outer points beyond one ring around the block never matter: `ringBound` checks it.

const SIZE = 289;
const permuteTable = Int32Array.from({ length: SIZE }, (_, x) => ((34 * x + 10) * x) % SIZE);
const mod = (x) => ((x % SIZE) + SIZE) % SIZE;
const permute = (x) => permuteTable[mod(x)];

/** Ties and float64 rounding: q must be nearer than p by this much in squared distance to count. */
export const TIE = 1e-9;

const centredXY = (h) => [(h % 7) / 7 - 3 / 7, (Math.floor(h / 7) % 7) / 7 - 3 / 7];

/** The four layouts of the source document, as DESIGN.md writes them: point = cell + anchor − jitter · offset(h). */
export const layouts = Object.freeze({
  cellular2D: { dimension: 2, anchor: 0.5, offset: centredXY, block: { from: -1, to: 1 } },
  cellular2x2: { dimension: 2, anchor: 0.5, offset: (h) => [(h % 7) / 7 + 1 / 14, (Math.floor(h / 7) % 7) / 7 + 1 / 14], block: { from: 0, to: 1 } },
  cellular3D: { dimension: 3, anchor: 0.5, offset: (h) => [...centredXY(h), Math.floor(h / 49) / 6 - 5 / 12], block: { from: -1, to: 1 } },
  cellular2x2x2: { dimension: 3, anchor: 0, offset: (h) => [...centredXY(h), Math.floor(h / 49) / 6 - 5 / 12], block: { from: 0, to: 1 } },
  // Beyond the source: cellular2D's cells and hash, each point lifted off the plane of P by the 3D z offset.
  cellularSlice2D: { dimension: 2, lifted: true, anchor: 0.5, offset: (h) => [...centredXY(h), Math.floor(h / 49) / 6 - 5 / 12], block: { from: -1, to: 1 } },
});

/** The functions whose F1 is the walked search's: the same points, hash and block. */
export const walkedFunctions = Object.freeze({
  cellular2D: ['cellular2D', 'cellular2DCell', 'cellular2DEdge', 'cellular2DGrad'],
  cellular2x2: ['cellular2x2'],
  cellular3D: ['cellular3D'],
  cellular2x2x2: ['cellular2x2x2'],
  cellularSlice2D: ['cellularSlice2D'],
});

/** The cell hash of the source document: the permute chain over the cell's coordinates. */
const hashOf = (cell) => cell.reduce((h, c, axis) => permute((axis === 0 ? 0 : h) + c), 0);

/**
 * For a layout: the offset of every hash, the inner and outer cell offsets, and a check
 * that the ring beyond the outer cells can never hold a nearer point.
 */
function prepare(layout) {
  const { dimension, block } = layout;
  const offsets = Array.from({ length: SIZE }, (_, h) => layout.offset(h));
  const cellsIn = (from, to) => {
    let cells = [[]];
    for (let axis = 0; axis < dimension; axis++) cells = cells.flatMap((c) => Array.from({ length: to - from + 1 }, (_, k) => [...c, from + k]));
    return cells;
  };
  const inBlock = (c) => c.every((v) => v >= block.from && v <= block.to);
  const inner = cellsIn(block.from, block.to);
  const outer = cellsIn(block.from - 1, block.to + 1).filter((c) => !inBlock(c));
  // Outer points nearest the block first, so a flagged q is found, or ruled out, early.
  const spill = (c) => c.reduce((s, v) => s + Math.max(0, block.from - v, v - block.to), 0);
  outer.sort((a, b) => spill(a) - spill(b));
  return { ...layout, offsets, inner, outer, ringMargin: ringBound(layout, offsets, inner) };
}

/**
 * Proves, for jitter ≤ 1, that no point two rings or more outside the block is nearer than
 * the nearest inner point. Each inner cell's point lies, for every hash and jitter, in a box;
 * F1(P) is at most the farthest P is from the nearest such box, and a point two rings out is
 * at least gap(P) away along one axis. Both are 1-Lipschitz in P, so checking them on a grid
 * of spacing g with a margin of g·√n proves F1 < gap everywhere. Throws if it fails.
 */
function ringBound(layout, offsets, inner) {
  const { dimension, anchor, block, lifted } = layout;
  const low = Array.from({ length: dimension }, (_, a) => Math.min(0, ...offsets.map((o) => -o[a])));
  const high = Array.from({ length: dimension }, (_, a) => Math.max(0, ...offsets.map((o) => -o[a])));
  const lift = lifted ? Math.max(...offsets.map((o) => Math.abs(o[dimension]))) : 0;
  const steps = 32;
  const margin = Math.sqrt(dimension) / steps;
  let tightest = Infinity;
  let P = [[]];
  for (let axis = 0; axis < dimension; axis++) P = P.flatMap((p) => Array.from({ length: steps + 1 }, (_, k) => [...p, k / steps]));
  for (const p of P) {
    const f1Bound = Math.min(...inner.map((c) => Math.hypot(lift, ...c.map((v, a) => Math.max(Math.abs(p[a] - (v + anchor + low[a])), Math.abs(p[a] - (v + anchor + high[a])))))));
    const gap = Math.min(...p.map((v, a) => Math.min(block.to + 2 + anchor + low[a] - v, v - (block.from - 2 + anchor + high[a]))));
    tightest = Math.min(tightest, gap - f1Bound);
  }
  if (!(tightest > margin)) throw new Error(`period-walk: a point two rings out may be nearer (least gap − F1 bound ${tightest} on the grid)`);
  return tightest - margin;
}

/**
 * The largest f(P, j) = |P − p(j)|² − |P − q(j)|² over P in the box [lo, hi] and j in [j0, j1]:
 * over the box's corners, the quadratic's largest value on the interval.
 */
function largestGain(p, op, q, oq, lo, hi, j0, j1) {
  const n = p.length;
  let best = -Infinity;
  for (let corner = 0; corner < 1 << n; corner++) {
    let a = 0;
    let b = 0;
    let c = 0;
    for (let axis = 0; axis < n; axis++) {
      const P = corner & (1 << axis) ? hi[axis] : lo[axis];
      // q − p = alpha + j·beta, 2P − p − q = gamma − j·delta, with point = anchor − j·offset.
      const alpha = q[axis] - p[axis];
      const beta = op[axis] - oq[axis];
      const gamma = 2 * P - p[axis] - q[axis];
      const delta = -(op[axis] + oq[axis]);
      a += alpha * gamma;
      b += beta * gamma - alpha * delta;
      c -= beta * delta;
    }
    let top = Math.max(a + j0 * (b + j0 * c), a + j1 * (b + j1 * c));
    if (c < 0) {
      const vertex = -b / (2 * c);
      if (vertex > j0 && vertex < j1) top = Math.max(top, a + vertex * (b + vertex * c));
    }
    if (top > best) best = top;
  }
  return best;
}

/** The squared distance from P to the point at `anchor` moved by −j·offset. */
const squaredDistance = (P, anchor, offset, j) => P.reduce((s, v, a) => s + (v - anchor[a] + j * offset[a]) ** 2, 0);

// The hash of every cell of the period, padded by PAD cells on each side (wrapping), so a
// neighbour's hash is one array read at a constant stride from its cell's.
const PAD = 2;
const SIDE = SIZE + 2 * PAD;
const paddedHashes = new Map();
function hashesOf(dimension) {
  if (!paddedHashes.has(dimension)) {
    const table = new Int16Array(SIDE ** dimension);
    for (let n = 0; n < table.length; n++) {
      const cell = [];
      for (let axis = dimension - 1, rest = n; axis >= 0; axis--, rest = Math.floor(rest / SIDE)) cell[axis] = (rest % SIDE) - PAD;
      table[n] = hashOf(cell);
    }
    paddedHashes.set(dimension, table);
  }
  return paddedHashes.get(dimension);
}
const indexOf = (cell) => cell.reduce((n, v) => n * SIDE + v + PAD, 0);
const strideOf = (offset) => offset.reduce((n, v) => n * SIDE + v, 0);

/**
 * Walks every cell of the period (or the cells given).
 * @param {keyof typeof layouts} name
 * @param {{ jitterCap?: number, depth?: number, cells?: Iterable<number[]> | null, onMiss?: (miss: object) => void, onUnresolved?: (piece: object) => void, sample?: { jitter: number, points: number, random: () => number } | null }} [options]
 *   jitterCap: the largest jitter checked; depth: how many halvings a flagged piece may take;
 *   cells: walk only these cells, each in 0..288 per axis (default: the whole period);
 *   sample: instead, at one jitter, flag the cells where a miss is possible and measure
 *   misses at `points` random P in each flagged cell (the others provably have none)
 * @returns {{ cells: number, flagged: number, unresolved: number, firstMiss: object | null, provenUpTo: number, ringMargin: number }}
 *   provenUpTo: no walked cell has a miss at any jitter below it; firstMiss: the least-jitter
 *   miss found (its cell, P in the cell, the jitter, the block's F1 and the true F1)
 */
export function walkPeriod(name, { jitterCap = 1, depth = 7, cells = null, onMiss = () => {}, onUnresolved = () => {}, sample = null } = {}) {
  if (sample) jitterCap = sample.jitter;
  const jitterFloor = sample ? sample.jitter : 0;
  const layout = prepare(layouts[name]);
  const { dimension, anchor, offsets, inner, outer, lifted } = layout;
  const hashes = hashesOf(dimension);
  // A lifted layout's points, and P, gain a z coordinate: P's is 0, the points' anchor 0.
  const space = lifted ? [0] : [];
  const innerAnchors = inner.map((c) => [...c.map((v) => v + anchor), ...space]);
  const outerAnchors = outer.map((c) => [...c.map((v) => v + anchor), ...space]);
  const innerStrides = inner.map(strideOf);
  const outerStrides = outer.map(strideOf);
  // For each outer point, the inner ones by distance between anchors: the one beside it first.
  const squaredGap = (a, b) => a.reduce((s, v, k) => s + (v - b[k]) ** 2, 0);
  const order = outer.map((q) => inner.map((_, i) => i).sort((i, k) => squaredGap(inner[i], q) - squaredGap(inner[k], q)));
  const innerOffsets = new Array(inner.length);
  const outerOffsets = new Array(outer.length);
  const unitLo = [...new Array(dimension).fill(0), ...space];
  const unitHi = [...new Array(dimension).fill(1), ...space];
  // Whether each outer point survives its nearest inner point over the whole cell and jitters
  // up to the cap, for every pair of hashes: the common case, read from a table.
  const beside = new Uint8Array(outer.length * SIZE * SIZE);
  outer.forEach((_, o) => {
    const p = innerAnchors[order[o][0]];
    for (let hq = 0; hq < SIZE; hq++) {
      for (let hp = 0; hp < SIZE; hp++) beside[(o * SIZE + hq) * SIZE + hp] = largestGain(p, offsets[hp], outerAnchors[o], offsets[hq], unitLo, unitHi, jitterFloor, jitterCap) > TIE ? 1 : 0;
    }
  });

  let cap = jitterCap; // the least jitter of a miss found so far: nothing above it is searched
  let provenUpTo = jitterCap;
  let firstMiss = null;
  let walked = 0;
  let flagged = 0;
  let unresolved = 0;

  const sampled = { points: 0, misses: 0, largestError: 0 };
  const sampleCell = (cell) => {
    for (let n = 0; n < sample.points; n++) {
      const P = unitLo.map((v, a) => (a < dimension ? sample.random() : v));
      const miss = missAt(P, sample.jitter, cell);
      sampled.points++;
      if (miss) {
        sampled.misses++;
        sampled.largestError = Math.max(sampled.largestError, miss.blockF1 - miss.trueF1);
        onMiss(miss);
      }
    }
  };

  const survives = (o, lo, hi, j0, j1) => {
    for (const i of order[o]) if (largestGain(innerAnchors[i], innerOffsets[i], outerAnchors[o], outerOffsets[o], lo, hi, j0, j1) <= TIE) return false;
    return true;
  };

  const missAt = (P, j, cell) => {
    let f1 = Infinity;
    for (let i = 0; i < inner.length; i++) f1 = Math.min(f1, squaredDistance(P, innerAnchors[i], innerOffsets[i], j));
    let best = Infinity;
    for (let o = 0; o < outer.length; o++) best = Math.min(best, squaredDistance(P, outerAnchors[o], outerOffsets[o], j));
    return best < f1 - TIE ? { cell: [...cell], P, jitter: j, blockF1: Math.sqrt(f1), trueF1: Math.sqrt(best) } : null;
  };

  const resolve = (cell, candidates) => {
    const stack = [{ lo: unitLo, hi: unitHi, j0: 0, j1: cap, level: 0, candidates }];
    while (stack.length > 0) {
      const piece = stack.pop();
      if (piece.j0 >= cap) continue;
      const j1 = Math.min(piece.j1, cap);
      const left = piece.candidates.filter((o) => survives(o, piece.lo, piece.hi, piece.j0, j1));
      if (left.length === 0) continue;
      if (piece.level === depth) {
        const centre = piece.lo.map((v, a) => (v + piece.hi[a]) / 2);
        const miss = missAt(centre, (piece.j0 + j1) / 2, cell) ?? missAt(piece.hi, j1, cell) ?? missAt(piece.lo, j1, cell);
        if (miss) {
          onMiss(miss);
          if (miss.jitter < cap) {
            cap = miss.jitter;
            firstMiss = miss;
          }
        } else {
          unresolved++;
          provenUpTo = Math.min(provenUpTo, piece.j0);
          onUnresolved({ cell: [...cell], lo: piece.lo, hi: piece.hi, j0: piece.j0, j1, outer: left.map((o) => outer[o]) });
        }
        continue;
      }
      // Halve every axis of P and the jitter interval; the lower jitters are taken first.
      const jm = (piece.j0 + j1) / 2;
      for (const [a, b] of [[jm, j1], [piece.j0, jm]]) {
        for (let corner = 0; corner < 1 << dimension; corner++) {
          const lo = piece.lo.map((v, k) => (corner & (1 << k) ? (v + piece.hi[k]) / 2 : v));
          const hi = piece.hi.map((v, k) => (corner & (1 << k) ? v : (piece.lo[k] + v) / 2));
          stack.push({ lo, hi, j0: a, j1: b, level: piece.level + 1, candidates: left });
        }
      }
    }
  };

  const candidates = [];
  const walkCell = (cell) => {
    walked++;
    const at = indexOf(cell);
    candidates.length = 0;
    let loaded = false;
    for (let o = 0; o < outer.length; o++) {
      const hq = hashes[at + outerStrides[o]];
      if (beside[(o * SIZE + hq) * SIZE + hashes[at + innerStrides[order[o][0]]]] === 0) continue;
      if (!loaded) {
        for (let i = 0; i < inner.length; i++) innerOffsets[i] = offsets[hashes[at + innerStrides[i]]];
        for (let k = 0; k < outer.length; k++) outerOffsets[k] = offsets[hashes[at + outerStrides[k]]];
        loaded = true;
      }
      if (survives(o, unitLo, unitHi, jitterFloor, cap)) candidates.push(o);
    }
    if (candidates.length === 0) return;
    flagged++;
    if (sample) sampleCell(cell);
    else resolve(cell, candidates.slice());
  };

  if (cells) for (const cell of cells) walkCell(cell);
  else {
    const cell = new Array(dimension).fill(0);
    const total = SIZE ** dimension;
    for (let n = 0; n < total; n++) {
      for (let axis = dimension - 1, rest = n; axis >= 0; axis--, rest = Math.floor(rest / SIZE)) cell[axis] = rest % SIZE;
      walkCell(cell);
    }
  }
  if (sample) return { cells: walked, flagged, ...sampled, rate: sampled.misses / (sample.points * walked), ringMargin: layout.ringMargin };
  return { cells: walked, flagged, unresolved, firstMiss, provenUpTo: Math.min(provenUpTo, cap), ringMargin: layout.ringMargin };
}
