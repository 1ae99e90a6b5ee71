// cellular2DEdge and cellular3DEdge: the true distance to the Voronoi border, against a
// float64 brute force, and the same on the GPU as on the CPU reference.
import { afterAll, describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { bisectorDistance as bisector32, edgeSearch } from '../src/cpu/edge.js';
import { cellDelta, nearestCells } from '../src/cpu/nearest-cells.js';
import { catalogue } from '../src/catalogue.js';
import { createFloatTarget, createProgramFromSources, renderProgramSources } from '../src/index.js';
import { webgl2 } from './gl.js';
import { randomPoints } from './random.js';
import { bisectorDistance, exactEdge, featureDeltas } from './voronoi.js';
import { compare, disposeSamplers, expectAgreement, pointsAround } from './gpu-compare.js';

const TOLERANCE = 1e-5;
afterAll(disposeSamplers);

// How far the float32 edge can be from the float64 one, from the operations it performs.
// u = 2^-24 is float32's unit roundoff. Every vector below has components under 4 in size
// (points at most 3 cells from P's cell, offsets under 3/7), so one rounding costs at most
// 2u (half an ulp of [2, 4)), 4u for the difference b - a (under 8).
// - a delta P - point: fract(P) is exact; subtracting the anchor, scaling the offset by
//   jitter and adding round three times: under 5u per component (6u with 3D's fract - 0.5).
// - b - a: 2 x 6u inherited + 4u = 16u; 0.5 (a + b): (12u + 2u) / 2 = 7u per component.
// - normalize(b - a): two points of different cells are at least 1/7 apart (jitter <= 1
//   keeps each point 1/14 inside its cell), so the direction is off by at most
//   7 sqrt(d) 16u, plus 4u for the square root and division.
// - the dot product of the midpoint (length under 4 sqrt(d)) with the unit vector: the
//   midpoint's error times 1, plus 4 sqrt(d) times the direction's error, plus d products
//   under 4 (2u each) and d - 1 sums under 8 (4u each): under 6u d.
// The minimum over bisectors moves by no more than the largest single error; a near tie
// for the nearest point makes both sides nearly 0, which this bound also covers.
const u = 2 ** -24;
const edgeBound = (d) => {
  const direction = 7 * Math.sqrt(d) * 16 * u + 4 * u;
  return 7 * u * Math.sqrt(d) + 4 * Math.sqrt(d) * direction + 6 * u * d;
};

const cases = [
  ['cellular2DEdge', 'cellular2D', 2, 3000],
  ['cellular3DEdge', 'cellular3D', 3, 400],
];

describe.each(cases)('%s', (variant, plain, components, count) => {
  const points = randomPoints(components * 47, count, components, 0, 300);
  const point = (n) => Array.from(points.subarray(n * components, (n + 1) * components));

  // R, the farthest any P can be from its nearest point: at a cell corner with every
  // point around it pushed to the far corner of its box (13/14 of a cell; 11/12 in z).
  const R = Math.hypot(...[13 / 14, 13 / 14, 11 / 12].slice(0, components));
  // A border point Q at distance e from P has its two nearest points within R of it, and
  // e <= R - F1 (P lies between a and the border along the ray from a), so every point that
  // shapes P's cell is within 2R of P. A point k cells away is at least k - 13/14 away.
  const radius = Math.floor(2 * R + 13 / 14);

  test('equals the float64 brute force over every point that can shape P\'s cell', { timeout: 30000 }, () => {
    const bound = edgeBound(components);
    for (const jitter of [0.5, 1]) {
      let worst = 0;
      let reach = 0;
      let rings = 0;
      for (let n = 0; n < count; n++) {
        const { edge } = exactEdge(point(n), jitter, radius);
        const found = edgeSearch(point(n), jitter, catalogue[variant].block);
        worst = Math.max(worst, Math.abs(found.edge - edge));
        reach = Math.max(reach, cpu[plain](point(n), jitter)[0] + 2 * found.edge);
        if (found.ring) rings++;
      }
      const summary =
        `${variant} jitter ${jitter}: ${count} points, brute force over ${2 * radius + 1}^${components} cells, max |float32 - float64| ` +
        `${worst.toExponential(2)} (bound ${bound.toExponential(2)}); max F1 + 2 edge ${reach.toFixed(3)} ` +
        `(the outer ring is needed above ${(2.5 - (3 / 7) * jitter).toFixed(3)}: ${rings} points)`;
      expect(worst, summary).toBeLessThanOrEqual(bound);
    }
  });

  test('searching the cells 3 away as well changes nothing', () => {
    // The second pass covers the 5x5 (5x5x5) cells around P and adds the ring 3 away only
    // where F1 + 2 edge says a point there could be nearer; forcing the ring checks that code.
    for (let n = 0; n < count; n += 4) {
      expect(edgeSearch(point(n), 1, catalogue[variant].block, 'always').edge).toBe(cpu[variant](point(n), 1));
    }
  });

  test('lies between (F2 - F1) / 2 and (F1 + F2) / 2', () => {
    for (let n = 0; n < count; n++) {
      const edge = cpu[variant](point(n), 1);
      const [f1, f2] = cpu.bruteForce(plain, point(n), 1);
      // For every other point b: (|b - P|^2 - F1^2) / (2 |b - a|) >= (|b - P| - F1) / 2, as
      // |b - a| <= |b - P| + F1; and for the second-nearest b, |b - a| >= F2 - F1.
      expect(edge).toBeGreaterThanOrEqual((f2 - f1) / 2 - edgeBound(components));
      expect(edge).toBeLessThanOrEqual((f1 + f2) / 2 + edgeBound(components));
    }
  });

  // Points: 4,096 (2D) and 1,024 (3D) a case, not the default 65,536: the edge is a second
  // search over 5 × 5 (5 × 5 × 5) cells after the 3 × 3 one, on the GPU and on the CPU, so a
  // 3D point costs about 150 cells' work; at the default count these 8 tests would take
  // about 50 s on llvmpipe (0.15 s a test now, scaled by 16 in 2D and 64 in 3D). Its F1 is cellular2D's/3D's, compared at the default count
  // in gpu-vs-cpu.test.js.
  test.each([0, -289, 1e4, 1e5])('on the GPU matches the CPU around %d', { timeout: 30000 }, (centre) => {
    const gl = webgl2();
    for (const jitter of [0.5, 1]) {
      const near = pointsAround(components * 151 + Math.abs(centre) + jitter * 10, components, centre, components === 2 ? 4096 : 1024);
      expectAgreement(compare(gl, variant, near, { jitter }), `${variant} around ${centre}, jitter ${jitter}`, TOLERANCE);
    }
    expect(gl.getError()).toBe(gl.NO_ERROR);
  });
});

// At jitter 1 the cell of the point of cube (5, 13, 3) has a small face (area 0.002) shared
// with the point of cube (6, 10, 4), 3 cubes away: a search of the 5x5x5 cubes around the
// nearest point's cube, as in Quilez's 2D method, misses it. This P lies 0.001 inside that
// face (found by clipping the bisecting plane with every point around it, in float64).
test('cellular3DEdge finds a face whose points are 3 cubes apart', () => {
  const P = [6.169173717498779, 12.004663467407227, 4.1468939781188965];
  const { edge } = exactEdge(P, 1, 4);
  const points = featureDeltas(P, 1, 4);
  const dot = (u, v) => u.reduce((sum, x, axis) => sum + x * v[axis], 0);
  const a = points.reduce((best, q) => (dot(q.delta, q.delta) < dot(best.delta, best.delta) ? q : best));
  const aroundA = points.filter((q) => q !== a && q.cell.every((v, axis) => Math.abs(v - a.cell[axis]) <= 2));
  const missing = Math.min(...aroundA.map((q) => bisectorDistance(a.delta, q.delta)));
  expect(missing - edge, `P ${P}: edge ${edge.toFixed(6)}; over the 5x5x5 cubes around the nearest point's cube: ${missing.toFixed(6)}`).toBeGreaterThan(edgeBound(3));
  expect(Math.abs(cpu.cellular3DEdge(P, 1) - edge)).toBeLessThanOrEqual(edgeBound(3));
  expectAgreement(compare(webgl2(), 'cellular3DEdge', new Float32Array(P), { jitter: 1 }), `cellular3DEdge at P ${P}`, TOLERANCE);
});

/**
 * Draws `variant` with its fragment source patched over a 32x32 view and returns the largest
 * |GPU - CPU| against `reference` (P, jitter, pixel x, pixel y) at the pixel centres.
 */
function patchedDifference(variant, components, patch, reference) {
  const gl = webgl2();
  const sources = renderProgramSources(variant, 'value');
  const program = createProgramFromSources(gl, { ...sources, fragment: patch(sources.fragment) });
  const SIDE = 32;
  const view = { scale: 1 / 8, offset: [5, -3], z: 0.75, jitter: 1 };
  const target = createFloatTarget(gl, SIDE, SIDE);
  const vertexArray = gl.createVertexArray();
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.viewport(0, 0, SIDE, SIDE);
  gl.useProgram(program);
  gl.uniform1f(gl.getUniformLocation(program, 'u_scale'), view.scale);
  gl.uniform2f(gl.getUniformLocation(program, 'u_offset'), ...view.offset);
  gl.uniform1f(gl.getUniformLocation(program, 'u_jitter'), view.jitter);
  gl.uniform1f(gl.getUniformLocation(program, 'u_z'), view.z);
  gl.bindVertexArray(vertexArray);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  gl.bindVertexArray(null);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  const pixels = target.read();
  target.dispose();
  gl.deleteVertexArray(vertexArray);
  gl.deleteProgram(program);
  expect(gl.getError()).toBe(gl.NO_ERROR);
  let max = 0;
  for (let y = 0; y < SIDE; y++) {
    for (let x = 0; x < SIDE; x++) {
      // A power-of-two scale keeps the pixel centres exact: the GPU sees these P.
      const P = [(x + 0.5) * view.scale + view.offset[0], (y + 0.5) * view.scale + view.offset[1], view.z].slice(0, components);
      max = Math.max(max, Math.abs(pixels[(y * SIDE + x) * 4] - reference(P, view.jitter, x, y)));
    }
  }
  return max;
}

// The outer ring is searched only where the bound asks for it, which no test point reaches;
// here the GLSL is drawn with its condition forced true, against the CPU with the ring forced.
test.each([
  ['cellular2DEdge', 2],
  ['cellular3DEdge', 3],
])('%s with the outer ring always searched matches the CPU on the GPU', (variant, components) => {
  // The outer ring's test, wherever the search states it.
  const condition = 'F1 + 2.0 * edge > 2.5 - (3.0 / 7.0) * jitter';
  const patch = (fragment) => {
    expect(fragment).toContain(condition);
    return fragment.replace(condition, 'true');
  };
  const max = patchedDifference(variant, components, patch, (P, jitter) => edgeSearch(P, jitter, catalogue[variant].block, 'always').edge);
  expect(max, `${variant}, outer ring forced: 1024 pixels, max |Δ| ${max.toExponential(2)}`).toBeLessThanOrEqual(TOLERANCE);
});

// GLSL ES 1.00 allows only constant trip counts: there the rings' loop runs every pass and its
// body tests n < count. Drawn with those definitions, at natural conditions.
test.each([
  ['cellular2DEdge', 2],
  ['cellular3DEdge', 3],
])('%s with GLSL ES 1.00\'s constant trip counts matches the CPU on the GPU', (variant, components) => {
  const definitions = [
    ['#define CELLULAR_RING(count, taken) ((taken) ? (count) : 0)', '#define CELLULAR_RING(count, taken) (count)'],
    ['#define CELLULAR_TRIPS(most, count) (count)', '#define CELLULAR_TRIPS(most, count) (most)'],
  ];
  const patch = (fragment) =>
    definitions.reduce((patched, [from, to]) => {
      expect(patched).toContain(from);
      return patched.replace(from, to);
    }, fragment);
  const max = patchedDifference(variant, components, patch, (P, jitter) => cpu[variant](P, jitter));
  expect(max, `${variant}, ES 1.00 trip counts: 1024 pixels, max |Δ| ${max.toExponential(2)}`).toBeLessThanOrEqual(TOLERANCE);
});

// The ring 2 cells (shell 2 cubes) away lowers the edge at about 1 point in 10^4, too few for
// the random points above to try its side-by-side (face-by-face) loop. Its lines, as the
// search states them, and with every side's test passed and the rest dropped, so that what
// the GPU returns is the least bisector distance over the cells that loop visits.
const RING_2 = {
  cellular2DEdge: ['int count = cellular2DRing2Sides(Pf - 0.5, F1 + 2.0 * edge, jitter, order);', 'bool ring3 = F1 + 2.0 * edge > 2.5 - (3.0 / 7.0) * jitter;'],
  cellular3DEdge: ['int count = cellular3DShell2Faces(Pc, F1 + 2.0 * edge, jitter, faceAxis, faceSign);', 'bool shell3 = F1 + 2.0 * edge > 2.5 - (3.0 / 7.0) * jitter;'],
};

test.each([
  ['cellular2DEdge', 2],
  ['cellular3DEdge', 3],
])('%s: the ring 2 away, every side taken, visits each of its cells', (variant, components) => {
  const [countLine, outerLine] = RING_2[variant];
  const patch = (fragment) => {
    expect(fragment).toContain(countLine);
    expect(fragment).toContain(outerLine);
    const taken = countLine.replace('F1 + 2.0 * edge', '100.0') + ' edge = 100.0;';
    return fragment.replace(countLine, taken).replace(outerLine, outerLine.replace(/=.*;/, '= false;'));
  };
  // The CPU: the least float32 bisector distance over the ring's cells, a's own excepted.
  const ring = [];
  const offsets = (c) => (c.length === components ? [c] : [-2, -1, 0, 1, 2].flatMap((v) => offsets([...c, v])));
  for (const c of offsets([])) if (Math.max(...c.map(Math.abs)) === 2) ring.push(c);
  const ringEdge = (P, jitter) => {
    const { nearest, pi, pf } = nearestCells(P, jitter, catalogue[variant].block);
    const a = cellDelta(pi, pf, nearest, jitter);
    let edge = 100;
    for (const c of ring) if (c.some((v, axis) => v !== nearest[axis])) edge = Math.min(edge, bisector32(a, cellDelta(pi, pf, c, jitter)));
    return Math.max(edge, 0);
  };
  const max = patchedDifference(variant, components, patch, ringEdge);
  expect(max, `${variant}, the ring 2 away alone: 1024 pixels, max |Δ| ${max.toExponential(2)}`).toBeLessThanOrEqual(TOLERANCE);
});

// And at natural conditions, points where that ring lowers the edge by more than 1e-3 (found
// in float64 near cell corners, where it can): a side skipped that was needed shows here.
test.each([
  ['cellular2DEdge', 2, 32],
  ['cellular3DEdge', 3, 8],
])('%s matches the CPU where the ring 2 away shapes the edge', { timeout: 60000 }, (variant, components, wanted) => {
  const candidates = randomPoints(components * 61, 400000, components, 0, 140);
  const found = [];
  for (let n = 0; found.length < wanted * components && n < 400000; n++) {
    // Each coordinate moved to within 0.12 of its cell's nearer corner.
    const P = Array.from(candidates.subarray(n * components, (n + 1) * components), (v) => {
      const cell = Math.floor(v);
      const u = (v - cell) * 0.24;
      return Math.fround(u < 0.12 ? cell + u : cell + 1.12 - u);
    });
    if (exactEdge(P, 1, 2).edge < exactEdge(P, 1, 1).edge - 1e-3) found.push(...P);
  }
  expect(found.length, `${variant}: points found`).toBe(wanted * components);
  expectAgreement(compare(webgl2(), variant, new Float32Array(found), { jitter: 1 }), `${variant} where the ring 2 away counts`, TOLERANCE);
});

// Which cells that loop visits, all sides taken: each pixel asks for one cell T of the 5x5
// (5x5x5) block, from its position, and the fold is patched to the least squared distance
// from a visited cell to T: 0 exactly where T was visited, at every P's order of the sides.
const FOLD_LINE = {
  cellular2DEdge: ['if (n < count) cellular2DEdgeFold(edge, a, Pi, Pf, c, jitter);', 'vec2(mod(floor(gl_FragCoord.xy), 5.0)) - 2.0'],
  cellular3DEdge: [
    'cellular3DEdgeFold(edge, a, Pi, Pc, c, jitter);',
    'vec3(mod(floor(gl_FragCoord.xy), 5.0), mod(floor(gl_FragCoord.x / 5.0) + floor(gl_FragCoord.y / 5.0), 5.0)) - 2.0',
  ],
};

test.each([
  ['cellular2DEdge', 2],
  ['cellular3DEdge', 3],
])('%s: the ring 2 away, every side taken, visits each of its cells and none of the block', (variant, components) => {
  const [countLine, outerLine] = RING_2[variant];
  const [foldLine, target] = FOLD_LINE[variant];
  const patch = (fragment) => {
    for (const line of [countLine, outerLine, foldLine]) expect(fragment).toContain(line);
    const taken = countLine.replace('F1 + 2.0 * edge', '100.0') + ' edge = 100.0;';
    const visit = foldLine.replace(/cellular\dDEdgeFold\([^;]*\);/, `{ ${components === 2 ? 'vec2' : 'vec3'} T = ${target}; edge = min(edge, dot(c - T, c - T)); }`);
    return fragment.replace(countLine, taken).replace(outerLine, outerLine.replace(/=.*;/, '= false;')).replace(foldLine, visit);
  };
  const ring = [];
  const offsets = (c) => (c.length === components ? [c] : [-2, -1, 0, 1, 2].flatMap((v) => offsets([...c, v])));
  for (const c of offsets([])) if (Math.max(...c.map(Math.abs)) === 2) ring.push(c);
  const nearestVisited = (P, jitter, x, y) => {
    const T = [x % 5, y % 5, (Math.floor(x / 5) + Math.floor(y / 5)) % 5].slice(0, components).map((v) => v - 2);
    return Math.min(...ring.map((c) => c.reduce((sum, v, axis) => sum + (v - T[axis]) ** 2, 0)));
  };
  const max = patchedDifference(variant, components, patch, nearestVisited);
  expect(max, `${variant}, the cells the ring 2 loop visits: 1024 pixels, max |Δ| ${max}`).toBe(0);
});
