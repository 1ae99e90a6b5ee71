#!/usr/bin/env node
// Renders the README's pictures of cell values, edge distance and gradients through
// headless-gl into bench/images/. Run: node scripts/with-display.js node scripts/render-cell-pictures.js
import createGL from 'gl';
import { PNG } from 'pngjs';
import { writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createCellularRenderer, createFloatTarget } from '../src/index.js';

const SIDE = 256;
const out = join(dirname(fileURLToPath(import.meta.url)), '..', 'bench', 'images');

const SCALE = 1 / 32; // noise units per pixel
const WIDTH = 0.04; // half-width of the drawn borders, in noise units
const smoothstep = (a, b, x) => {
  const t = Math.min(1, Math.max(0, (x - a) / (b - a)));
  return t * t * (3 - 2 * t);
};
// Dark borders where a distance to the border is under WIDTH, anti-aliased over a pixel.
const border = (distance) => smoothstep(WIDTH - SCALE / 2, WIDTH + SCALE / 2, distance);

// name, variant, output, and the grey level in [0, 1] of an output value
const pictures = [
  ['cell-value', 'cellular2DCell', 'cell value', (v) => v],
  ['edge-2d', 'cellular2DEdge', 'value', (v) => 2 * v],
  ['f2-minus-f1', 'cellular2D', 'F2-F1', (v) => v],
  ['edge-lines', 'cellular2DEdge', 'value', border],
  // (F2 - F1) / 2 is the estimate of the edge distance that F2 - F1 gives.
  ['f2-minus-f1-lines', 'cellular2D', 'F2-F1', (v) => border(v / 2)],
  ['shaded-2d', 'cellular2DGrad', 'shaded', (v) => v],
  ['cell-value-3d', 'cellular3DCell', 'cell value', (v) => v],
  ['edge-3d', 'cellular3DEdge', 'value', (v) => 2 * v],
  ['shaded-3d', 'cellular3DGrad', 'shaded', (v) => v],
];

const gl = createGL(SIDE, SIDE, { createWebGL2Context: true });
if (!gl) throw new Error('no WebGL2 context: run through scripts/with-display.js');
const target = createFloatTarget(gl, SIDE, SIDE);
mkdirSync(out, { recursive: true });

for (const [name, variant, output, grey] of pictures) {
  const renderer = createCellularRenderer(gl, { variant, output });
  renderer.render({ target, scale: SCALE, offset: [12, 40], z: 0.5 });
  renderer.dispose();
  const pixels = target.read();
  const png = new PNG({ width: SIDE, height: SIDE });
  for (let y = 0; y < SIDE; y++) {
    for (let x = 0; x < SIDE; x++) {
      // The target's rows run bottom to top; PNG rows top to bottom.
      const level = Math.round(255 * Math.min(1, Math.max(0, grey(pixels[((SIDE - 1 - y) * SIDE + x) * 4]))));
      png.data.set([level, level, level, 255], (y * SIDE + x) * 4);
    }
  }
  writeFileSync(join(out, `${name}.png`), PNG.sync.write(png));
  console.log(`bench/images/${name}.png: ${variant}, output ${output}`);
}
target.dispose();
