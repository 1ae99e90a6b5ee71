#!/usr/bin/env node
// npm run render: every picture of the README (but the playground's screenshot, which
// `npm run screenshot:playground` takes in Chromium), drawn through headless-gl and written
// into bench/images/. A picture is a grid of panels; the table below says what each shows.
// Usage: node scripts/with-display.js node scripts/render-pictures.js [file ...]   (default: all)
import { mkdirSync, writeFileSync } from 'node:fs';
import createGL from 'gl';
import { PNG } from 'pngjs';
import { createCellularRenderer, createCellularSampler, createFloatTarget } from '../src/index.js';
import { rendererInfo } from '../bench/gpu.js';

const PANEL = 256;
const GAP = 4;
const SCALE = 1 / 32; // noise units per pixel: 8 cells across a panel
const folder = new URL('../bench/images/', import.meta.url);

const gl = createGL(1, 1, { createWebGL2Context: true });
if (!gl) throw new Error('no WebGL2 context: run through `npm run render`, which starts Xvfb when needed');
const target = createFloatTarget(gl, PANEL, PANEL);

// A panel's values: the first float of each pixel, top row first.

/** What createCellularRenderer draws with `options` and the draw parameters `params`. */
function drawn(options, params = {}) {
  const renderer = createCellularRenderer(gl, options);
  renderer.render({ scale: SCALE, offset: [0, 0], ...params, target });
  renderer.dispose();
  const pixels = target.read();
  const values = new Float32Array(PANEL * PANEL);
  // The target's rows run bottom to top.
  for (let y = 0; y < PANEL; y++) for (let x = 0; x < PANEL; x++) values[y * PANEL + x] = pixels[((PANEL - 1 - y) * PANEL + x) * 4];
  return values;
}

const PIXELS_PER_CELL = 32;
/**
 * F1 of `variant` from the sampler, so every pixel gets exactly the float32 input meant, over
 * the cells from (x0, y0) up: each point as one float32, or with `cells` as cell and fraction.
 */
function sampled(variant, x0, y0, { cells = false } = {}) {
  const sampler = createCellularSampler(gl, { variant, cells });
  const points = new Float32Array(PANEL * PANEL * 2);
  const indices = new Int32Array(PANEL * PANEL * 2);
  for (let y = 0; y < PANEL; y++) {
    for (let x = 0; x < PANEL; x++) {
      const n = 2 * (y * PANEL + x);
      const fx = ((x % PIXELS_PER_CELL) + 0.5) / PIXELS_PER_CELL;
      const fy = ((y % PIXELS_PER_CELL) + 0.5) / PIXELS_PER_CELL;
      indices[n] = x0 + Math.floor(x / PIXELS_PER_CELL);
      indices[n + 1] = y0 + Math.floor(y / PIXELS_PER_CELL);
      // The same point either way: as cell and fraction, or rounded to one float32.
      points[n] = cells ? fx : indices[n] + fx;
      points[n + 1] = cells ? fy : indices[n + 1] + fy;
    }
  }
  const F = sampler.sample(points, cells ? { cells: indices } : {});
  sampler.dispose();
  const values = new Float32Array(PANEL * PANEL);
  // The points' rows, like the target's, run bottom to top.
  for (let y = 0; y < PANEL; y++) for (let x = 0; x < PANEL; x++) values[y * PANEL + x] = F[2 * ((PANEL - 1 - y) * PANEL + x)];
  return values;
}

// Grey levels of a panel's values, 0 to 255.

/** `level(value)` clamped to [0, 1]. */
const clamped = (values, level = (v) => v) => Uint8Array.from(values, (v) => Math.round(255 * Math.min(1, Math.max(0, level(v)))));

/** From the panel's lowest value (black) to its highest (white). */
function stretched(values) {
  let [low, high] = [Infinity, -Infinity];
  for (const v of values) [low, high] = [Math.min(low, v), Math.max(high, v)];
  return Uint8Array.from(values, (v) => Math.round(((v - low) / (high - low || 1)) * 255));
}

/** Marks every `stepX`-th column and `stepY`-th row with a light line, to show where tiles meet. */
function withGrid(grey, stepX, stepY) {
  for (let y = 0; y < PANEL; y++) {
    for (let x = 0; x < PANEL; x++) if (x % stepX === 0 || y % stepY === 0) grey[y * PANEL + x] = 255 - Math.round(grey[y * PANEL + x] / 2);
  }
  return grey;
}

const LINE_WIDTH = 0.04; // half-width of the drawn borders, in noise units
const smoothstep = (a, b, x) => {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
};
/** Dark borders where a distance to the border is under LINE_WIDTH, anti-aliased over a pixel. */
const border = (distance) => smoothstep(LINE_WIDTH - SCALE / 2, LINE_WIDTH + SCALE / 2, distance);

/** The cell pictures' single panel: `variant`'s `output` seen at (12, 40), z = 0.5. */
const closeUp = (variant, output, level) => [[clamped(drawn({ variant, output }, { offset: [12, 40], z: 0.5 }), level)]];

const METRICS = ['euclidean', 'manhattan', 'chebyshev'];
const MINKOWSKI = [1.5, 3, 8];
const SMOOTHNESS = [0, 0.25, 0.5, 1];
const TILE = { variant: 'cellular2D', output: 'F2-F1', configurable: true };
const PERIOD = [5, 5];
const CELL_PERIOD = [4, 4];
const INT_SEEDS = [0, 1, -1, 2 ** 31 - 1];
const W_PERIOD = 3; // cellularPeriodic4D's w period in periodic-4d.png
const FRACTAL = { octaves: 5, lacunarity: 2, gain: 0.5, scale: 1 / 64 };
const FAR = 4e6; // float32 steps are a quarter cell there
const PERIODS = 20 * 289; // whole periods of the permutation hash
const TURNS = [0, 0.25, 0.5, 0.75, 1];
const LOOP_RADIUS = 1; // cells: the loop runs through 2π cells of (z, w)

/** Each picture's file and its rows of panels (grey levels). */
const pictures = {
  // The four functions of the source document: F1 above, F2 − F1 below.
  'cellular.png': () =>
    ['F1', 'F2-F1'].map((output) => ['cellular2D', 'cellular2x2', 'cellular3D', 'cellular2x2x2'].map((variant) => clamped(drawn({ variant, output }, { z: 0.5 })))),
  'cell-value.png': () => closeUp('cellular2DCell', 'cell value'),
  'edge-2d.png': () => closeUp('cellular2DEdge', 'value', (v) => 2 * v),
  'f2-minus-f1.png': () => closeUp('cellular2D', 'F2-F1'),
  'edge-lines.png': () => closeUp('cellular2DEdge', 'value', border),
  // (F2 - F1) / 2 is the estimate of the edge distance that F2 - F1 gives.
  'f2-minus-f1-lines.png': () => closeUp('cellular2D', 'F2-F1', (v) => border(v / 2)),
  'shaded-2d.png': () => closeUp('cellular2DGrad', 'shaded'),
  'cell-value-3d.png': () => closeUp('cellular3DCell', 'cell value'),
  'edge-3d.png': () => closeUp('cellular3DEdge', 'value', (v) => 2 * v),
  'shaded-3d.png': () => closeUp('cellular3DGrad', 'shaded'),
  'metrics.png': () => ['F1', 'F2-F1'].map((output) => METRICS.map((metric) => stretched(drawn({ variant: 'cellular2D', output, configurable: true, metric })))),
  // A tile drawn over 1.6 periods with the seams marked, then one tile of each of three seeds.
  'minkowski.png': () =>
    ['F1', 'F2-F1'].map((output) => MINKOWSKI.map((minkowski) => stretched(drawn({ variant: 'cellular2D', output, configurable: true, metric: 'minkowski', minkowski })))),
  'smooth.png': () => [SMOOTHNESS.map((smoothness) => clamped(drawn({ variant: 'cellular2DSmooth', output: 'value' }, { smoothness })))],
  'sphere-radius.png': () => [
    [stretched(drawn({ variant: 'cellular2D', output: 'F1' })), stretched(drawn({ variant: 'cellular2DSphereRadius', output: 'value' })), stretched(drawn({ variant: 'cellular3DSphereRadius', output: 'value' }, { z: 0.5 }))],
  ],
  'tiling-seeds.png': () => [
    [
      withGrid(stretched(drawn(TILE, { period: PERIOD, seed: 0 })), PERIOD[0] / SCALE, PERIOD[1] / SCALE),
      ...[0, 1, 2].map((seed) => stretched(drawn(TILE, { period: PERIOD, seed, scale: PERIOD[0] / PANEL }))),
    ],
  ],
  'slice.png': () => [
    [
      stretched(drawn({ variant: 'cellular2D', output: 'F1' })),
      stretched(drawn({ variant: 'cellularSlice2D', output: 'F1' })),
      stretched(drawn({ variant: 'cellular3D', output: 'F1' }, { z: 0.37 })),
    ],
  ],
  'fractal.png': () => [
    [
      stretched(drawn({ variant: 'cellular2D', output: 'F1', fractal: 'fbm' }, FRACTAL)),
      stretched(drawn({ variant: 'cellular2D', output: 'F2-F1', fractal: 'ridged' }, FRACTAL)),
      stretched(drawn({ variant: 'cellular3D', output: 'F1', fractal: 'ridged' }, { ...FRACTAL, z: 0.37 })),
    ],
  ],
  // The configurable Cell, Edge and Grad forms, one 4 × 4 tile seed 3 each, drawn over two tiles with the seams marked:
  // cell value under Manhattan and under Chebyshev, the edge distance's borders, F1 lit through its gradient.
  'configurable-cell.png': () => {
    const tiled = (variant, output, extra = {}) => drawn({ variant, output, configurable: true, ...extra }, { period: CELL_PERIOD, seed: 3, scale: (2 * CELL_PERIOD[0]) / PANEL });
    const seams = (grey) => withGrid(grey, PANEL / 2, PANEL / 2);
    return [
      [
        seams(clamped(tiled('cellular2DCell', 'cell value', { metric: 'manhattan' }))),
        seams(clamped(tiled('cellular2DCell', 'cell value', { metric: 'chebyshev' }))),
        seams(clamped(tiled('cellular2DEdge', 'value'), (v) => smoothstep(0.03, 0.06, v))),
        seams(clamped(tiled('cellular2DGrad', 'shaded'))),
      ],
    ];
  },
  // The configurable smooth F1 (Manhattan, smoothness 0.5), F3 (Chebyshev), n-sphere radius and slice, each a 4 × 4 tile
  // seed 3 drawn over two tiles with the seams marked.
  'configurable-rest.png': () => {
    const tiled = (variant, output, extra = {}, params = {}) => drawn({ variant, output, configurable: true, ...extra }, { period: CELL_PERIOD, seed: 3, scale: (2 * CELL_PERIOD[0]) / PANEL, ...params });
    const seams = (grey) => withGrid(grey, PANEL / 2, PANEL / 2);
    return [
      [
        seams(stretched(tiled('cellular2DSmooth', 'value', { metric: 'manhattan' }, { smoothness: 0.5 }))),
        seams(stretched(tiled('cellular2DF3', 'F3', { metric: 'chebyshev' }))),
        seams(stretched(tiled('cellular2DSphereRadius', 'value'))),
        seams(stretched(tiled('cellularSlice2D', 'F1'))),
      ],
    ];
  },
  // The integer hash's int32 seeds: 0 (the unseeded pattern), 1, -1 and 2^31 - 1, the same cells.
  'int-seeds.png': () => [INT_SEEDS.map((seed) => stretched(drawn({ variant: 'cellular2DInt', output: 'F1' }, { seed })))],
  // 4D. Top: a loop, (z, w) on a circle of radius LOOP_RADIUS at 0, 1/4, 1/2, 3/4 and 1 turn:
  // the last panel is the first. Bottom: 3D noise changing in time, w = 0 to 1 at z = 0.5.
  'animation-4d.png': () => [
    TURNS.map((turn) => clamped(drawn({ variant: 'cellular4D', output: 'F1' }, { z: LOOP_RADIUS * Math.cos(2 * Math.PI * turn), w: LOOP_RADIUS * Math.sin(2 * Math.PI * turn) }))),
    TURNS.map((w) => clamped(drawn({ variant: 'cellular4D', output: 'F2-F1' }, { z: 0.5, w }))),
  ],
  // cellularPeriodic4D with a w period of W_PERIOD: a loop in w alone. F1 under Manhattan (top) and
  // F2 - F1 under Minkowski p = 1.5 (bottom), tiled 4 x 4 in x and y, at w = 0 to W_PERIOD in quarter
  // periods: the last panel is the first.
  'periodic-4d.png': () =>
    [
      ['F1', { metric: 'manhattan' }, (v) => v / 2],
      ['F2-F1', { metric: 'minkowski', minkowski: 1.5 }, (v) => v],
    ].map(([output, metric, level]) =>
      TURNS.map((turn) => clamped(drawn({ variant: 'cellular4D', output, configurable: true, ...metric }, { period: [4, 4, 289, W_PERIOD], seed: 5, z: 0.5, w: W_PERIOD * turn }), level)),
    ),
  // Top: float P far out, the integer hash from the same float P, and from cell and fraction.
  // Bottom: cellular2D at 0 and whole periods away, and the integer hash there.
  'precision.png': () =>
    [
      [sampled('cellular2D', FAR, FAR), sampled('cellular2DInt', FAR, FAR), sampled('cellular2DInt', FAR, FAR, { cells: true })],
      [sampled('cellular2D', 0, 0), sampled('cellular2D', PERIODS, 0), sampled('cellular2DInt', PERIODS, 0, { cells: true })],
    ].map((row) => row.map((values) => clamped(values))),
};

/** Writes rows of grey panels as one greyscale PNG, the panels GAP white pixels apart. */
function writePicture(file, rows) {
  const columns = Math.max(...rows.map((row) => row.length));
  const width = columns * PANEL + (columns - 1) * GAP;
  const height = rows.length * PANEL + (rows.length - 1) * GAP;
  const png = new PNG({ width, height });
  png.data.fill(255);
  rows.forEach((row, r) =>
    row.forEach((grey, c) => {
      for (let y = 0; y < PANEL; y++) {
        for (let x = 0; x < PANEL; x++) {
          const g = grey[y * PANEL + x];
          png.data.set([g, g, g, 255], ((r * (PANEL + GAP) + y) * width + c * (PANEL + GAP) + x) * 4);
        }
      }
    }),
  );
  writeFileSync(new URL(file, folder), PNG.sync.write(png, { colorType: 0 })); // grey: a quarter of RGBA's bytes
  console.log(`wrote bench/images/${file} (${width}×${height})`);
}

const asked = process.argv.slice(2).map((name) => (name.endsWith('.png') ? name : `${name}.png`));
const unknown = asked.filter((file) => !(file in pictures));
if (unknown.length) {
  console.error(`no picture ${unknown.join(', ')}; the pictures: ${Object.keys(pictures).join(', ')}`);
  process.exit(1);
}
mkdirSync(folder, { recursive: true });
console.log(`renderer: ${rendererInfo(gl).renderer}`);
for (const file of asked.length ? asked : Object.keys(pictures)) writePicture(file, pictures[file]());
target.dispose();
