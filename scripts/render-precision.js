#!/usr/bin/env node
// npm run render:precision: the precision limits as pictures, drawn through headless-gl
// with the sampler, so every pixel gets exactly the float32 input named below.
//   Top row, around cell (4·10^6, 4·10^6), where float32 steps are 1/4 of a cell:
//     cellular2D(P) | cellular2DInt(P) | cellular2DInt(cell, fraction)
//   Bottom row, the 289-cell period:
//     cellular2D near (0, 0) | cellular2D 20·289 cells to the right | cellular2DInt there
// Usage: node scripts/render-precision.js [out.png]   (default bench/images/precision.png)
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import createGL from 'gl';
import { PNG } from 'pngjs';
import { createCellularSampler } from '../src/index.js';

const PANEL = 256;
const GAP = 4;
const PIXELS_PER_CELL = 32;
const FAR = 4e6;
const PERIODS = 20 * 289;
const out = resolve(process.argv[2] ?? new URL('../bench/images/precision.png', import.meta.url).pathname);

const gl = createGL(1, 1, { createWebGL2Context: true });
if (!gl) throw new Error('no WebGL2 context: run through `npm run render:precision`, which starts Xvfb when needed');

/** F1 of `variant` over a panel whose lower-left pixel is at cell (x0, y0). */
function panel(variant, x0, y0, { cells = false } = {}) {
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
  return (x, y) => F[2 * (y * PANEL + x)];
}

const rows = [
  [panel('cellular2D', FAR, FAR), panel('cellular2DInt', FAR, FAR), panel('cellular2DInt', FAR, FAR, { cells: true })],
  [panel('cellular2D', 0, 0), panel('cellular2D', PERIODS, 0), panel('cellular2DInt', PERIODS, 0, { cells: true })],
];

const width = 3 * PANEL + 2 * GAP;
const height = rows.length * PANEL + (rows.length - 1) * GAP;
const png = new PNG({ width, height });
png.data.fill(255);
rows.forEach((row, r) => {
  row.forEach((value, c) => {
    for (let y = 0; y < PANEL; y++) {
      for (let x = 0; x < PANEL; x++) {
        const grey = Math.round(Math.min(1, Math.max(0, value(x, PANEL - 1 - y))) * 255);
        png.data.set([grey, grey, grey, 255], ((r * (PANEL + GAP) + y) * width + c * (PANEL + GAP) + x) * 4);
      }
    }
  });
});

mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, PNG.sync.write(png));
console.log(`wrote ${out} (${width}×${height}); renderer ${gl.getParameter(gl.RENDERER)}`);
