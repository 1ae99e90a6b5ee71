#!/usr/bin/env node
// The README's pictures of the configurable functions, the 2D slice and the fractal sums,
// drawn through headless-gl into float targets and written as PNGs in bench/images/.
// Each panel is scaled from its own lowest value (black) to its highest (white).
// Usage: node scripts/with-display.js node scripts/render-features.js
import { mkdirSync, writeFileSync } from 'node:fs';
import createGL from 'gl';
import { PNG } from 'pngjs';
import { createCellularRenderer, createFloatTarget } from '../src/index.js';

const PANEL = 256;
const GAP = 4;
const SCALE = 1 / 32; // 8 cells across a panel
const outDir = new URL('../bench/images/', import.meta.url).pathname;

const gl = createGL(1, 1, { createWebGL2Context: true });
if (!gl) throw new Error('no WebGL2 context: run through scripts/with-display.js, which starts Xvfb when needed');
const target = createFloatTarget(gl, PANEL, PANEL);

/** One panel's grey levels (top row first), from a renderer's options and draw parameters. */
function panel(options, params = {}) {
  const renderer = createCellularRenderer(gl, options);
  renderer.render({ scale: SCALE, offset: [0, 0], ...params, target });
  renderer.dispose();
  const pixels = target.read();
  const values = new Float32Array(PANEL * PANEL);
  for (let y = 0; y < PANEL; y++) for (let x = 0; x < PANEL; x++) values[y * PANEL + x] = pixels[((PANEL - 1 - y) * PANEL + x) * 4];
  let [low, high] = [Infinity, -Infinity];
  for (const v of values) [low, high] = [Math.min(low, v), Math.max(high, v)];
  return values.map((v) => Math.round(((v - low) / (high - low || 1)) * 255));
}

/** Marks every `step` pixels with a thin line, to show where tiles meet. */
function withGrid(grey, stepX, stepY) {
  for (let y = 0; y < PANEL; y++) {
    for (let x = 0; x < PANEL; x++) if (x % stepX === 0 || y % stepY === 0) grey[y * PANEL + x] = 255 - Math.round(grey[y * PANEL + x] / 2);
  }
  return grey;
}

function write(name, rows) {
  const columns = Math.max(...rows.map((row) => row.length));
  const width = columns * PANEL + (columns - 1) * GAP;
  const height = rows.length * PANEL + (rows.length - 1) * GAP;
  const png = new PNG({ width, height });
  png.data.fill(255);
  rows.forEach((row, r) =>
    row.forEach((grey, c) => {
      for (let y = 0; y < PANEL; y++) {
        for (let x = 0; x < PANEL; x++) {
          const at = ((r * (PANEL + GAP) + y) * width + c * (PANEL + GAP) + x) * 4;
          const g = grey[y * PANEL + x];
          png.data.set([g, g, g, 255], at);
        }
      }
    }),
  );
  mkdirSync(outDir, { recursive: true });
  writeFileSync(outDir + name, PNG.sync.write(png, { colorType: 0 })); // grey: a quarter of the bytes
  console.log(`wrote bench/images/${name} (${width}×${height})`);
}

const metrics = ['euclidean', 'manhattan', 'chebyshev'];
write(
  'metrics.png',
  ['F1', 'F2-F1'].map((output) => metrics.map((metric) => panel({ variant: 'cellular2D', output, configurable: true, metric }))),
);

// A 5 × 5 tile drawn over 1.6 periods with the seams marked, then one tile of each of three seeds.
const tile = { variant: 'cellular2D', output: 'F2-F1', configurable: true };
const period = [5, 5];
write('tiling-seeds.png', [
  [
    withGrid(panel(tile, { period, seed: 0 }), period[0] / SCALE, period[1] / SCALE),
    ...[0, 1, 2].map((seed) => panel(tile, { period, seed, scale: period[0] / PANEL })),
  ],
]);

write('slice.png', [
  [
    panel({ variant: 'cellular2D', output: 'F1' }),
    panel({ variant: 'cellularSlice2D', output: 'F1' }),
    panel({ variant: 'cellular3D', output: 'F1' }, { z: 0.37 }),
  ],
]);

const fractal = { octaves: 5, lacunarity: 2, gain: 0.5, scale: 1 / 64 };
write('fractal.png', [
  [
    panel({ variant: 'cellular2D', output: 'F1', fractal: 'fbm' }, fractal),
    panel({ variant: 'cellular2D', output: 'F2-F1', fractal: 'ridged' }, fractal),
    panel({ variant: 'cellular3D', output: 'F1', fractal: 'ridged' }, { ...fractal, z: 0.37 }),
  ],
]);

target.dispose();
