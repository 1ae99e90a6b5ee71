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

// name, variant, output, gain (the float value times gain is the grey level)
const pictures = [
  ['cell-value', 'cellular2DCell', 'cell value', 1],
  ['edge-2d', 'cellular2DEdge', 'value', 2],
  ['f2-minus-f1', 'cellular2D', 'F2-F1', 1],
  ['shaded-2d', 'cellular2DGrad', 'shaded', 1],
  ['cell-value-3d', 'cellular3DCell', 'cell value', 1],
  ['edge-3d', 'cellular3DEdge', 'value', 2],
  ['shaded-3d', 'cellular3DGrad', 'shaded', 1],
];

const gl = createGL(SIDE, SIDE, { createWebGL2Context: true });
if (!gl) throw new Error('no WebGL2 context: run through scripts/with-display.js');
const target = createFloatTarget(gl, SIDE, SIDE);
mkdirSync(out, { recursive: true });

for (const [name, variant, output, gain] of pictures) {
  const renderer = createCellularRenderer(gl, { variant, output });
  renderer.render({ target, scale: 1 / 32, offset: [12, 40], z: 0.5 });
  renderer.dispose();
  const pixels = target.read();
  const png = new PNG({ width: SIDE, height: SIDE });
  for (let y = 0; y < SIDE; y++) {
    for (let x = 0; x < SIDE; x++) {
      // The target's rows run bottom to top; PNG rows top to bottom.
      const grey = Math.round(255 * Math.min(1, Math.max(0, pixels[((SIDE - 1 - y) * SIDE + x) * 4] * gain)));
      png.data.set([grey, grey, grey, 255], (y * SIDE + x) * 4);
    }
  }
  writeFileSync(join(out, `${name}.png`), PNG.sync.write(png));
  console.log(`bench/images/${name}.png: ${variant}, output ${output}`);
}
target.dispose();
