#!/usr/bin/env node
// npm run render: the four functions side by side, F1 on top and F2 − F1 below, drawn
// through headless-gl and written as a PNG (the README's first picture).
// Usage: node scripts/render.js [out.png]   (default bench/images/cellular.png)
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import createGL from 'gl';
import { PNG } from 'pngjs';
import { createCellularRenderer, createFloatTarget } from '../src/index.js';

const PANEL = 256;
const GAP = 4;
const ROWS = ['F1', 'F2-F1'];
const out = resolve(process.argv[2] ?? new URL('../bench/images/cellular.png', import.meta.url).pathname);

const gl = createGL(1, 1, { createWebGL2Context: true });
if (!gl) throw new Error('no WebGL2 context: run through `npm run render`, which starts Xvfb when needed');

const names = ['cellular2D', 'cellular2x2', 'cellular3D', 'cellular2x2x2'];
const width = names.length * PANEL + (names.length - 1) * GAP;
const height = ROWS.length * PANEL + (ROWS.length - 1) * GAP;
const png = new PNG({ width, height });
png.data.fill(255);

const target = createFloatTarget(gl, PANEL, PANEL);
ROWS.forEach((output, row) => {
  names.forEach((variant, column) => {
    const renderer = createCellularRenderer(gl, { variant, output });
    renderer.render({ scale: 1 / 32, offset: [0, 0], z: 0.5, target });
    renderer.dispose();
    const pixels = target.read();
    for (let y = 0; y < PANEL; y++) {
      for (let x = 0; x < PANEL; x++) {
        const grey = Math.round(Math.min(1, Math.max(0, pixels[((PANEL - 1 - y) * PANEL + x) * 4])) * 255);
        const at = ((row * (PANEL + GAP) + y) * width + column * (PANEL + GAP) + x) * 4;
        png.data.set([grey, grey, grey, 255], at);
      }
    }
  });
});
target.dispose();

mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, PNG.sync.write(png));
console.log(`wrote ${out} (${width}×${height}): ${names.join(', ')}; rows ${ROWS.join(', ')}; renderer ${gl.getParameter(gl.RENDERER)}`);
