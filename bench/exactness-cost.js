#!/usr/bin/env node
// npm run bench:exactness: what exact F1 costs on the GPU. Each function that adds a ring
// where F1 could lie outside its block is drawn twice: as shipped, and with every ring (its
// test and its loop) cut out of the source, which is the function as it was before. Each
// fragment evaluates the function EVALUATIONS times at points far apart and sums them into
// an RGBA8 target, so the noise, not the pixel write, sets the time (a constant shader's
// rate is printed beside them). The two forms are timed in interleaved rounds; the report
// is shipped ÷ ringless, median and interquartile spread, and whether it meets 0.97.
// Usage: npm run bench:exactness [-- --rounds N --size N]
import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { integerOption } from './integer-option.js';
import createGL from 'gl';
import * as snippets from '../src/generated/glsl.js';
import { catalogue } from '../src/catalogue.js';
import { vertexSource } from '../src/webgl/sources.js';
import { createProgramFromSources } from '../src/index.js';
import { createByteTarget, rendererInfo } from './gpu.js';
import { median, spread } from './stats.js';
import { callOf, callSource, fragmentOf } from './evaluations.js';

export const EVALUATIONS = 16;
/** The least shipped ÷ ringless ratio the issue allows on the common path. */
export const TARGET = 0.97;

/** The source with every ring cut: each loop that CELLULAR_RING bounds, with its body (the bound's test is left, unused). */
export function withoutRings(source) {
  let out = source;
  for (let at = out.search(/\n *for \([^\n]*CELLULAR_RING\(/); at >= 0; at = out.search(/\n *for \([^\n]*CELLULAR_RING\(/)) {
    let depth = 0;
    let end = out.indexOf('{', at);
    for (; end < out.length; end++) {
      if (out[end] === '{') depth++;
      else if (out[end] === '}' && --depth === 0) break;
    }
    out = out.slice(0, at) + out.slice(end + 1);
  }
  return out;
}

/** The cases: every function with rings at its default jitter, the 2x2 Exact ones also at 1, the configurable ones under each ring-taking metric they take. */
export function cases() {
  const list = [];
  for (const [name, { block, defaultJitter, role, euclideanOnly }] of Object.entries(catalogue)) {
    if (block.rings === 0) continue;
    // A Euclidean-only function refuses another metric at compile time (#error).
    const metrics = role !== 'configurable' ? [null] : euclideanOnly ? ['euclidean'] : ['euclidean', 'manhattan'];
    for (const metric of metrics) {
      for (const jitter of block.provenFrom > 0 ? [defaultJitter, 1] : [defaultJitter]) list.push({ name, metric, jitter });
    }
  }
  return list;
}

/**
 * A WebGL2 context drawing into a size² RGBA8 target, and the timing of a program's draws
 * on it: time({ program, jitter, draws }) is seconds per draw, `draws` draws between two
 * 1-pixel reads; calibrate(entry) warms a program up and picks draws for about 0.25 s.
 * @param {number} size
 */
export function drawTimer(size) {
  const gl = createGL(1, 1, { createWebGL2Context: true });
  if (!gl) throw new Error('no WebGL2 context: run through scripts/with-display.js');
  const target = createByteTarget(gl, size);
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.viewport(0, 0, size, size);
  gl.bindVertexArray(gl.createVertexArray());
  const pixel = new Uint8Array(4);
  /** Seconds per draw of `program`, `draws` draws between two 1-pixel reads. */
  const time = ({ program, jitter, draws }) => {
    gl.useProgram(program);
    gl.uniform1f(gl.getUniformLocation(program, 'u_jitter'), jitter);
    gl.uniform1f(gl.getUniformLocation(program, 'u_z'), 0.5);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    const start = performance.now();
    for (let n = 0; n < draws; n++) gl.drawArrays(gl.TRIANGLES, 0, 3);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    return (performance.now() - start) / 1000 / draws;
  };
  const calibrate = (entry) => {
    time({ ...entry, draws: 1 }); // compiles and warms up
    return { ...entry, draws: Math.min(200, Math.max(2, Math.ceil(0.25 / time({ ...entry, draws: 1 })))) };
  };

  return { gl, target, time, calibrate };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const rounds = integerOption('--rounds', 9);
  const size = integerOption('--size', 1024);
  const { gl, target, time, calibrate } = drawTimer(size);

  const programOf = (fragment, label) => createProgramFromSources(gl, { vertex: vertexSource, fragment, name: label });
  /** The function summed EVALUATIONS times per pixel, under `metric` where it takes one. */
  const summed = (name, source, metric) =>
    fragmentOf({ source: source + callSource(name), call: callOf(name), evaluations: EVALUATIONS, defines: metric ? [`#define CELLULAR_METRIC CELLULAR_${metric.toUpperCase()}`] : [] });
  const constant = calibrate({ program: programOf(fragmentOf({ evaluations: EVALUATIONS }), 'constant'), jitter: 1 });
  const pairs = cases().map(({ name, metric, jitter }) => {
    const source = snippets[name];
    const ringless = withoutRings(source);
    if (ringless === source) throw new Error(`${name}: no ring found to cut`);
    return {
      label: `${name}${metric ? ` ${metric}` : ''}, jitter ${+jitter.toFixed(4)}`,
      shipped: calibrate({ program: programOf(summed(name, source, metric), name), jitter }),
      ringless: calibrate({ program: programOf(summed(name, ringless, metric), `${name} without rings`), jitter }),
      ratios: [],
      rates: [],
    };
  });
  const constantRates = [];
  for (let round = 0; round < rounds; round++) {
    constantRates.push((size * size) / time(constant) / 1e6);
    for (const pair of pairs) {
      // Alternate which form goes first, so drift within a round lands on both.
      let shipped;
      let ringless;
      if (round % 2) {
        ringless = time(pair.ringless);
        shipped = time(pair.shipped);
      } else {
        shipped = time(pair.shipped);
        ringless = time(pair.ringless);
      }
      pair.ratios.push(ringless / shipped); // throughput ratio: shipped's rate over ringless's
      pair.rates.push((size * size * EVALUATIONS) / shipped / 1e6);
    }
    console.error(`round ${round + 1}/${rounds}`);
  }
  const info = rendererInfo(gl).renderer;
  console.log(`${info}; ${size}×${size} RGBA8, ${EVALUATIONS} evaluations per pixel, ${rounds} interleaved rounds`);
  console.log(`constant shader: ${median(constantRates).toFixed(0)} M pixels/s`);
  console.log('shipped ÷ without rings (throughput; 1 = free), median and interquartile spread:');
  const rows = pairs.map(({ label, ratios, rates }) => ({ label, ratio: median(ratios), spread: spread(ratios) * median(ratios), evaluations: median(rates) }));
  for (const { label, ratio, spread: plusMinus } of rows) {
    console.log(`${label.padEnd(48)} ${ratio.toFixed(3)}  ±${plusMinus.toFixed(3)}  ${ratio >= TARGET ? 'meets' : 'misses'} ${TARGET}`);
  }
  target.dispose();
  // One results file per kind of renderer: the README's table shows each.
  const kind = /llvmpipe/i.test(info) ? 'llvmpipe' : /swiftshader/i.test(info) ? 'swiftshader' : info.match(/NVIDIA [^(,)]*/)?.[0].trim().replace(/\W+/g, '-') ?? 'gpu';
  const path = join(dirname(fileURLToPath(import.meta.url)), 'results', `exactness-cost-${kind}.json`);
  const meta = { date: new Date().toISOString().slice(0, 10), renderer: info, size, evaluations: EVALUATIONS, rounds, target: TARGET, constant: median(constantRates) };
  writeFileSync(path, JSON.stringify({ ...meta, rows }, null, 2) + '\n');
  console.log(`wrote ${path}`);
}
