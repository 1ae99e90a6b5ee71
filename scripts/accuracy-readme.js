#!/usr/bin/env node
// Writes the README's "Accuracy and precision" section from bench/results/accuracy.json
// (npm run accuracy) and bench/results/precision.json (npm run precision), between its
// two marker lines, so no figure in it is typed by hand.
import { readFileSync, writeFileSync } from 'node:fs';

const root = new URL('..', import.meta.url);
const read = (path) => JSON.parse(readFileSync(new URL(path, root), 'utf8'));
const accuracy = read('bench/results/accuracy.json');
const precision = read('bench/results/precision.json');
const START = '<!-- accuracy-and-precision:start (written by scripts/accuracy-readme.js) -->';
const END = '<!-- accuracy-and-precision:end -->';

const percent = (wrong, n) => (wrong === 0 ? '0' : `${((100 * wrong) / n).toPrecision(2)}%`);
const exponent = (x) => (x === 0 ? '0' : x.toExponential(1));
const power = (x) => `2^${Math.log2(x)}`;

function accuracyTable() {
  const byVariant = new Map();
  for (const result of accuracy.results) byVariant.set(result.variant, [...(byVariant.get(result.variant) ?? []), result]);
  const header = `| function | ${accuracy.jitters.map((j) => `jitter ${j}`).join(' | ')} |`;
  const lines = [header, `|---|${accuracy.jitters.map(() => '---|').join('')}`];
  for (const [variant, results] of byVariant) {
    if (results[0].note) {
      lines.push(`| \`${variant}\` | ${results[0].note} |${accuracy.jitters.slice(1).map(() => ' |').join('')}`);
      continue;
    }
    const cells = results.map(
      (r) => `${percent(r.f1Wrong, r.points)} (${exponent(r.f1MaxError)}) · ${percent(r.f2Wrong, r.points)} (${exponent(r.f2MaxError)})`,
    );
    lines.push(`| \`${variant}\` | ${cells.join(' | ')} |`);
  }
  return lines.join('\n');
}

function precisionTable() {
  const lines = ['| function | float P: ≤ 256 steps across a cell from | repeats every | (cell, fraction) at cell 2^30 |', '|---|---|---|---|'];
  for (const [variant, m] of Object.entries(precision.functions)) {
    const periods = [...new Set(m.period)];
    const repeat = periods.length === 1 && periods[0] !== null ? `${periods[0]} cells` : periods.every((p) => p === null) ? 'no period ≤ 2048' : m.period.join(', ');
    const cell = m.cellStepsAt2To30 === undefined ? '—' : `${m.cellStepsAt2To30} of ${precision.samples} samples distinct`;
    lines.push(`| \`${variant}\` | \\|P\\| = ${power(m.degradedAt)} | ${repeat} | ${cell} |`);
  }
  return lines.join('\n');
}

const { positive, negative } = precision.mod289;
const section = `${START}
**What this adds.** \`cellular2x2Exact\` and \`cellular2x2x2Exact\`: 2×2 and 2×2×2 searches with
exact F1 up to a stated jitter, same signatures as \`cellular2x2\`. The integer-hash family,
WebGL2 only: \`cellular2DInt\`, \`cellular2x2Int\`, \`cellular3DInt\`, \`cellular2x2x2Int\`,
\`cellular2x2ExactInt\`, \`cellular2x2x2ExactInt\`, each as \`f(ivec2 cell, vec2 fraction[, jitter])\`
(\`ivec3\`/\`vec3\` in 3D) and as \`f(vec2 P[, jitter])\`. On the CPU: \`cellular2DInt(x, y, jitter)\`
and \`cellular2DIntCell(cellX, cellY, fx, fy, jitter)\`, and so on; on the GPU,
\`createCellularSampler(gl, { variant: 'cellular2DInt', cells: true }).sample(fractions, { cells })\`
takes the cells as an \`Int32Array\`.

Every figure below comes from \`npm run accuracy\` and \`npm run precision\` (JSON in
\`bench/results/\`); \`node scripts/accuracy-readme.js\` writes this section from them.

**Errors against the exact brute force.** On ${accuracy.points.toLocaleString('en')} uniform random points in
[${accuracy.range[0]}, ${accuracy.range[1]})ⁿ per function and jitter, each fast function is compared with a
5×5 (5×5×5) brute-force search over the same feature points. Each cell: the share of
points whose F1 is off by more than ${accuracy.threshold.toExponential(0)} (largest error in brackets) · the same for F2.

${accuracyTable()}

**Exact F1 from a 2×2 search.** \`cellular2x2Exact\` keeps \`cellular2D\`'s feature points
(within r = jitter·3/7 of each cell's centre) and searches the 2×2 cells whose centres
surround P, picked by the quadrant of its cell that P is in. A cell outside that block is
beaten by the block cell beside it: at least 1 − 2r farther in squared distance across the
block's edge, at most 2r nearer along the other axis. So F1 is exact whenever
r ≤ 1/4, that is jitter ≤ 7/12, and the bound is tight. In 3D the same argument gives
rx + ry + rz ≤ 1/2: \`cellular2x2x2Exact\` (\`cellular3D\`'s points) is exact for jitter ≤ 42/107.
The test (\`test/exact-f1.test.js\`) finds no wrong F1 in 10⁶ random points at the bound,
and wrong ones at jitter 1. The reference \`cellular2x2x2\` turns out to be exact to the same
bound: its points sit symmetrically about each cube's corner, and the 8 corners it searches
always surround P. The reference \`cellular2x2\` has no such bound: its points lean toward
one corner of their cell.

**Precision limits.** For |P| in [2^k, 2^(k+1)), float32 keeps 23 − k bits of \`fract(P)\`, and the
permutation hash repeats every 289 cells. The integer-hash family (\`…Int\`, WebGL2 only)
hashes the int cell with pcg3d (Jarzynski and Olano, JCGT 2020), and takes the cell and the
fraction separately, so a point keeps full precision inside its cell at any cell index up to
±2³¹. Measured on the functions' outputs, F1 or the edge distance (\`test/precision.test.js\`):

${precisionTable()}

\`mod289\` returns the exact remainder for ${negative.notReduced + 1} … ${positive.notReduced - 1};
further out it can return −1 or 289, which hash the same, and the hash first goes wrong at
${positive.hashWrong} and ${negative.hashWrong}, beyond 2^23 where \`fract(P)\` is already 0.
So, the 289-cell period aside, the float input limits the classic functions, not their
mod 289 arithmetic.

![Precision limits](bench/images/precision.png)

*Top, around cell (4·10⁶, 4·10⁶), where float32 steps are a quarter cell: \`cellular2D(P)\`,
\`cellular2DInt(P)\` (the same blocks: the float input is the limit), and
\`cellular2DInt(cell, fraction)\`, clean. Bottom: \`cellular2D\` at (0, 0) and 20·289 cells to
the right, the same picture, and \`cellular2DInt\` there, a new one. Made by
\`npm run render:precision\`.*
${END}`;

const readmeUrl = new URL('README.md', root);
const readme = readFileSync(readmeUrl, 'utf8');
const start = readme.indexOf(START);
const end = readme.indexOf(END);
const updated =
  start >= 0 && end > start
    ? readme.slice(0, start) + section + readme.slice(end + END.length)
    : `${readme.trimEnd()}\n\n## Accuracy and precision\n\n${section}\n`;
writeFileSync(readmeUrl, updated);
console.log(`wrote the "Accuracy and precision" section of README.md`);
