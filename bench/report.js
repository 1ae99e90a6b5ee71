// Markdown tables of one run's results: what `npm run bench` prints and the README shows.
import { judgeTargets } from './targets.js';
import { compare, median, spread, summarise } from './stats.js';

const fixed = (value, digits) => value.toFixed(digits);
/** A row over its reference: the median of the repeats' paired ratios (each repeat times both, side by side), ± their spread. */
const ratioOf = (section, row) => {
  const reference = row.reference && section.rows.find((r) => r.id === row.reference);
  if (!reference) return '—';
  if (reference.samples.length !== row.samples.length) return `${fixed(row.median / reference.median, 2)}×`;
  const ratios = row.samples.map((rate, repeat) => rate / reference.samples[repeat]);
  return `${fixed(median(ratios), 2)}× ±${fixed(spread(ratios) * 100, 1)}%`;
};

/** A row's repeats in M pixels/s, the constant shader's unit: in K-evaluation mode a pixel is K evaluations. */
const pixelRates = (section, row) =>
  section.mode === 'evaluations' && row.id !== 'constant' ? row.samples.map((rate) => rate / section.evaluations) : row.samples;

/** How near the constant shader's median a row must be to count as drawn at its speed. */
const FLOOR_MARGIN = 0.05;

/**
 * What a GPU row's label adds about the constant shader (the harness floor): "at the floor"
 * where the row is as fast as it, within FLOOR_MARGIN and the noise, so it measures the
 * harness (pixel output), not its noise; "too noisy to tell from the floor" where the row's
 * median is well below the floor's but the repeats spread too far to call them different.
 * @returns {string | null}
 */
export function floorNote(section, row) {
  const floor = section.rows.find((r) => r.id === 'constant');
  if (!floor || row.id === floor.id) return null;
  const { ratio, differs } = compare(summarise(pixelRates(section, row)), summarise(floor.samples));
  if (differs) return null;
  return ratio >= 1 - FLOOR_MARGIN ? 'at the floor' : 'too noisy to tell from the floor';
}

function table(section, headers) {
  const lines = [`| ${headers.join(' | ')} |`, `| ${headers.map((_, n) => (n ? '---:' : '---')).join(' | ')} |`];
  for (const row of section.rows.map((r) => ({ ...r, ...summarise(r.samples) }))) {
    const note = floorNote(section, row);
    const label = note ? `${row.label} (${note})` : row.label;
    lines.push(`| ${label} | ${fixed(row.median, row.median < 100 ? 2 : 0)} | ${fixed(row.spread * 100, 1)}% | ${ratioOf(section, row)} |`);
  }
  return lines.join('\n');
}

/** The K-evaluation table: each of our functions against each peer's counterpart, and every row's pixel rate beside the constant's. */
function evaluationTable(section) {
  const peerNames = ['reference', 'reference, runtime jitter', 'lygia', 'glsl-worley', 'literal', 'plain'];
  const headers = ['GPU program', 'M evaluations/s', 'M pixels/s', 'spread', ...peerNames.map((peer) => `× ${peer}`)];
  const lines = [`| ${headers.join(' | ')} |`, `| ${headers.map((_, n) => (n ? '---:' : '---')).join(' | ')} |`];
  const rate = (value) => fixed(value, value < 100 ? 2 : 0);
  for (const row of section.rows) {
    const note = floorNote(section, row);
    const label = note ? `${row.label} (${note})` : row.label;
    const evaluated = row.id === 'constant' ? '—' : rate(row.median);
    const ratios = peerNames.map((peer) => {
      const peerRow = row.peers?.[peer] && section.rows.find((r) => r.id === row.peers[peer]);
      if (!peerRow) return '—';
      // Both were timed once a round, side by side: the round's ratio cancels drift between rounds.
      const ratios = row.samples.map((rate, round) => rate / peerRow.samples[round]);
      return `${fixed(median(ratios), 2)}× ±${fixed(spread(ratios) * 100, 1)}%`;
    });
    lines.push(`| ${label} | ${evaluated} | ${rate(median(pixelRates(section, row)))} | ${fixed(row.spread * 100, 1)}% | ${ratios.join(' | ')} |`);
  }
  return lines.join('\n');
}

/** The run's heading line: date, machine and renderer. */
export function describeRun(results) {
  const { date, machine, gpu } = results;
  const parts = [`${date.slice(0, 10)}`, `${machine.name} (${machine.cpu}, ${machine.cores} cores${machine.note ? `; ${machine.note}` : ''})`];
  if (gpu) parts.push(`renderer: ${gpu.renderer.renderer}`);
  return parts.join(' · ');
}

/** The whole report of one run as markdown. */
export function markdownReport(results) {
  const { gpu, cpu } = results;
  const out = [`**${describeRun(results)}**`, ''];
  if (gpu?.mode === 'evaluations') {
    const { folder, found } = gpu.referenceCode;
    out.push(
      `GPU, K-evaluation mode: each fragment sums ${gpu.evaluations} evaluations (F1 + F2, at points far apart) into a ${gpu.size}×${gpu.size} RGBA8 target, cells ${1 / gpu.scale} px wide, ${gpu.readsOnce ? 'the pixel and the uniforms read once, before the loop (in it, llvmpipe loads them again on every evaluation)' : 'the pixel and the uniforms read in the loop, on every evaluation (a run from before the harness read them once, ahead of its loop)'}; ` +
        `median of ${gpu.repeats} interleaved repeats${gpu.clock === 'cpu' ? ', timed by the CPU time of the process (the software renderer shades on its threads), not the wall clock' : ''}; spread is the interquartile range over the median; M pixels/s is M evaluations/s over ${gpu.evaluations}, beside the constant shader's, which evaluates nothing; ` +
        `× is the median over the rounds of our function's rate over the peer's counterpart's in the same round, ± the interquartile range of those ratios over their median; the same jitter on both sides (lygia's is 1, and it has 3×3 and 3×3×3 searches only); × reference, runtime jitter is over the reference code with its jitter #define made the same uniform ours reads, which tells what taking jitter at run time costs from what the code costs; × literal is our function with runtime jitter over the same function with its default jitter written as a literal; × plain is a Cell, Edge or Grad function (every output summed) over cellular2D or cellular3D. ` +
        `The reference code (stegu/webgl-noise, jitter as its #define) was ${found ? `read from \`${folder}\`` : `not found at \`${folder}\`, so it has no rows`}; ` +
        'glsl-worley and lygia from node_modules.',
      '',
      evaluationTable(gpu),
      '',
    );
  } else if (gpu) {
    out.push(
      `GPU: ${gpu.size}×${gpu.size} ${(gpu.format ?? 'rgba32f').toUpperCase()} target, cells ${1 / gpu.scale} px wide; median of ${gpu.repeats} interleaved repeats; ` +
        `spread is the interquartile range over the median; "at the floor": as fast as the constant shader (within ${FLOOR_MARGIN * 100}% and the spread), so bound by the harness, not the noise; "too noisy to tell from the floor": slower than the constant shader by its median, but the repeats spread too far to call it measurably slower; × is the ratio to the same function's F2-F1 row (for the brute force and lygia: to the 3×3 function of the same dimension).`,
      '',
      table(gpu, ['GPU program', 'M samples/s', 'spread', '× plain']),
      '',
    );
  }
  if (cpu) {
    out.push(
      `CPU: Node ${results.node}, one thread, a ${Math.sqrt(cpu.points)}² raster of points; median of ${cpu.repeats} interleaved repeats${cpu.clock === 'cpu' ? ', timed by the process\'s CPU time' : ''}; × is fast over reference, and for the rows at other spacings and call shapes, fastCellular over fastnoise-lite there.`,
      '',
      table(cpu, ['CPU function', 'M samples/s', 'spread', '× reference']),
      '',
    );
  }
  const targets = judgeTargets(results);
  if (targets.length) {
    out.push('| target | ratio | noise | result | cause, where missed |', '| --- | ---: | ---: | --- | --- |');
    for (const t of targets) {
      const result = t.result ?? (t.goal <= 1 && !t.differs ? 'met: no measurable difference' : t.met ? 'met' : 'missed');
      out.push(`| ${t.name} | ${fixed(t.ratio, 2)}× | ±${fixed(t.noise * 100, 1)}% | ${result} | ${t.met ? '' : (t.cause ?? '')} |`);
    }
    out.push('');
  }
  return out.join('\n');
}
