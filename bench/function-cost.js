#!/usr/bin/env node
// What the functions of issue 13 cost on the GPU next to the function whose points they
// search: smooth F1, the n-sphere radius and F3 against cellular2D / cellular3D, and the
// configurable functions under Minkowski against them under Euclidean. Each fragment sums
// EVALUATIONS calls (bench/evaluations.js) into RGBA8; the two are timed in interleaved
// rounds; the report is the function's throughput ÷ its baseline's, median ± spread.
// Usage: node scripts/with-display.js node bench/function-cost.js [--rounds N --size N]
import { writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as snippets from '../src/generated/glsl.js';
import { vertexSource } from '../src/webgl/sources.js';
import { createProgramFromSources } from '../src/index.js';
import { rendererInfo } from './gpu.js';
import { median, spread } from './stats.js';
import { callOf, callSource, fragmentOf } from './evaluations.js';
import { integerOption } from './integer-option.js';
import { EVALUATIONS, drawTimer } from './exactness-cost.js';

const MINKOWSKI = ['#define CELLULAR_METRIC CELLULAR_MINKOWSKI', '#define CELLULAR_MINKOWSKI_EXPONENT 3.0'];
/** [label, function, defines, baseline function, baseline defines] */
export const CASES = [
  ['cellular2DSmooth ÷ cellular2D', 'cellular2DSmooth', [], 'cellular2D', []],
  ['cellular3DSmooth ÷ cellular3D', 'cellular3DSmooth', [], 'cellular3D', []],
  ['cellular2DSphereRadius ÷ cellular2D', 'cellular2DSphereRadius', [], 'cellular2D', []],
  ['cellular3DSphereRadius ÷ cellular3D', 'cellular3DSphereRadius', [], 'cellular3D', []],
  ['cellular2DF3 ÷ cellular2D', 'cellular2DF3', [], 'cellular2D', []],
  ['cellular3DF3 ÷ cellular3D', 'cellular3DF3', [], 'cellular3D', []],
  ['cellularPeriodic2D Minkowski p=3 ÷ Euclidean', 'cellularPeriodic2D', MINKOWSKI, 'cellularPeriodic2D', []],
  ['cellularPeriodic3D Minkowski p=3 ÷ Euclidean', 'cellularPeriodic3D', MINKOWSKI, 'cellularPeriodic3D', []],
  ['cellular4D ÷ cellular3D', 'cellular4D', [], 'cellular3D', []],
  ['cellularPeriodic2DCell ÷ cellularPeriodic2D', 'cellularPeriodic2DCell', [], 'cellularPeriodic2D', []],
  ['cellularPeriodic3DCell ÷ cellularPeriodic3D', 'cellularPeriodic3DCell', [], 'cellularPeriodic3D', []],
  ['cellularPeriodic2DEdge ÷ cellularPeriodic2D', 'cellularPeriodic2DEdge', [], 'cellularPeriodic2D', []],
  ['cellularPeriodic2DGrad ÷ cellularPeriodic2D', 'cellularPeriodic2DGrad', [], 'cellularPeriodic2D', []],
  ['cellularPeriodic2DSmooth ÷ cellular2DSmooth', 'cellularPeriodic2DSmooth', [], 'cellular2DSmooth', []],
  ['cellularPeriodic3DSmooth ÷ cellular3DSmooth', 'cellularPeriodic3DSmooth', [], 'cellular3DSmooth', []],
  ['cellularPeriodic2DF3 ÷ cellular2DF3', 'cellularPeriodic2DF3', [], 'cellular2DF3', []],
  ['cellularPeriodic3DF3 ÷ cellular3DF3', 'cellularPeriodic3DF3', [], 'cellular3DF3', []],
  ['cellularPeriodic2DSphereRadius ÷ cellular2DSphereRadius', 'cellularPeriodic2DSphereRadius', [], 'cellular2DSphereRadius', []],
  ['cellularPeriodic3DSphereRadius ÷ cellular3DSphereRadius', 'cellularPeriodic3DSphereRadius', [], 'cellular3DSphereRadius', []],
  ['cellularPeriodicSlice2D ÷ cellularSlice2D', 'cellularPeriodicSlice2D', [], 'cellularSlice2D', []],
  ['cellularSlice2D ÷ cellular2D', 'cellularSlice2D', [], 'cellular2D', []],
  ['cellularPeriodic4D ÷ cellular4D', 'cellularPeriodic4D', [], 'cellular4D', []],
  ['cellularPeriodic4D Manhattan ÷ Euclidean', 'cellularPeriodic4D', ['#define CELLULAR_METRIC CELLULAR_MANHATTAN'], 'cellularPeriodic4D', []],
];

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const rounds = integerOption('--rounds', 7);
  const size = integerOption('--size', 512);
  const { gl, target, time, calibrate } = drawTimer(size);
  const programOf = (name, defines) =>
    createProgramFromSources(gl, { vertex: vertexSource, fragment: fragmentOf({ source: snippets[name] + callSource(name), call: callOf(name), evaluations: EVALUATIONS, defines }), name });
  const calibrated = (program) => calibrate({ program, jitter: 1 });
  const pairs = CASES.map(([label, name, defines, base, baseDefines]) => ({ label, shipped: calibrated(programOf(name, defines)), baseline: calibrated(programOf(base, baseDefines)), ratios: [] }));
  for (let round = 0; round < rounds; round++) {
    for (const pair of pairs) {
      const first = round % 2 ? pair.baseline : pair.shipped;
      const second = round % 2 ? pair.shipped : pair.baseline;
      const a = time(first);
      const b = time(second);
      const [shipped, baseline] = round % 2 ? [b, a] : [a, b];
      pair.ratios.push(baseline / shipped);
    }
    console.error(`round ${round + 1}/${rounds}`);
  }
  const info = rendererInfo(gl).renderer;
  console.log(`${info}; ${size}×${size} RGBA8, ${EVALUATIONS} evaluations per pixel, ${rounds} interleaved rounds; throughput ÷ the baseline's`);
  const rows = pairs.map(({ label, ratios }) => ({ label, ratio: median(ratios), spread: spread(ratios) * median(ratios) }));
  for (const { label, ratio, spread: plusMinus } of rows) console.log(`${label.padEnd(48)} ${ratio.toFixed(3)} ±${plusMinus.toFixed(3)}`);
  target.dispose();
  const kind = /llvmpipe/i.test(info) ? 'llvmpipe' : /swiftshader/i.test(info) ? 'swiftshader' : (info.match(/(?:NVIDIA )?(NVIDIA [^(,)]*)/)?.[1].trim().replace(/\W+/g, '-') ?? 'gpu');
  const path = join(dirname(fileURLToPath(import.meta.url)), 'results', `function-cost-${kind}.json`);
  writeFileSync(path, JSON.stringify({ date: new Date().toISOString().slice(0, 10), renderer: info, size, evaluations: EVALUATIONS, rounds, rows }, null, 2) + '\n');
  console.log(`wrote ${path}`);
}
