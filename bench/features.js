#!/usr/bin/env node
// npm run bench:features: a simple timing of the configurable functions, the 2D slice and a
// fractal sum against cellular2D and cellular3D, through headless-gl (npm run bench does not
// draw the configurable and fractal programs: they need uniforms its harness does not set):
// full-screen draws into a float target, the median of interleaved rounds, reported as
// ratios to cellular2D (a software renderer's absolute figures say nothing about a GPU).
// Usage: npm run bench:features [-- rounds]
import createGL from 'gl';
import { createCellularRenderer, createFloatTarget } from '../src/index.js';
import { rendererInfo } from './gpu.js';

const SIDE = 1024;
const DRAWS = 4;
const rounds = Number(process.argv[2] ?? 7);

const gl = createGL(1, 1, { createWebGL2Context: true });
if (!gl) throw new Error('no WebGL2 context: run through scripts/with-display.js');
const target = createFloatTarget(gl, SIDE, SIDE);
const pixel = new Float32Array(4);

const cases = {
  cellular2D: [{ variant: 'cellular2D' }, {}],
  cellularSlice2D: [{ variant: 'cellularSlice2D' }, {}],
  cellular3D: [{ variant: 'cellular3D' }, {}],
  'cellularPeriodic2D (period 7, seed 3)': [{ variant: 'cellular2D', configurable: true }, { period: [7, 7], seed: 3 }],
  'cellularPeriodic2D manhattan': [{ variant: 'cellular2D', configurable: true, metric: 'manhattan' }, { period: [7, 7] }],
  'cellularFbm of cellular2D, 4 octaves': [{ variant: 'cellular2D', fractal: 'fbm' }, { octaves: 4 }],
};
const renderers = Object.fromEntries(Object.entries(cases).map(([name, [options, params]]) => [name, { renderer: createCellularRenderer(gl, options), params }]));

function time({ renderer, params }) {
  const start = performance.now();
  for (let n = 0; n < DRAWS; n++) renderer.render({ scale: 1 / 16, ...params, target });
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, pixel); // waits for the draws to finish
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  return (performance.now() - start) / DRAWS;
}

Object.values(renderers).forEach(time); // warm up: compile, first draw
const samples = Object.fromEntries(Object.keys(renderers).map((name) => [name, []]));
for (let r = 0; r < rounds; r++) for (const [name, entry] of Object.entries(renderers)) samples[name].push(time(entry));
const median = (v) => v.slice().sort((a, b) => a - b)[Math.floor(v.length / 2)];
const base = median(samples.cellular2D);
console.log(`${rendererInfo(gl).renderer}; ${SIDE}×${SIDE} pixels, ${DRAWS} draws × ${rounds} rounds, median`);
for (const [name, v] of Object.entries(samples)) {
  console.log(`${name.padEnd(40)} ${median(v).toFixed(1).padStart(7)} ms/draw   ${(median(v) / base).toFixed(2)} × cellular2D's time`);
}
Object.values(renderers).forEach(({ renderer }) => renderer.dispose());
target.dispose();
