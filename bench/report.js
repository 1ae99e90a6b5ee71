// Markdown tables of one run's results: what `npm run bench` prints and the README shows.
import { judgeTargets } from './targets.js';
import { compare, summarise } from './stats.js';

const fixed = (value, digits) => value.toFixed(digits);
const ratioOf = (section, row) => {
  const reference = row.reference && section.rows.find((r) => r.id === row.reference);
  return reference ? `${fixed(row.median / reference.median, 2)}×` : '—';
};

// A GPU row no slower than the constant shader measures the harness (pixel output), not its noise.
function atFloor(section, row) {
  const floor = section.rows.find((r) => r.id === 'constant');
  return floor && row.id !== floor.id && !compare(summarise(row.samples), summarise(floor.samples)).differs;
}

function table(section, headers) {
  const lines = [`| ${headers.join(' | ')} |`, `| ${headers.map((_, n) => (n ? '---:' : '---')).join(' | ')} |`];
  for (const row of section.rows.map((r) => ({ ...r, ...summarise(r.samples) }))) {
    const label = atFloor(section, row) ? `${row.label} (at the floor)` : row.label;
    lines.push(`| ${label} | ${fixed(row.median, row.median < 100 ? 2 : 0)} | ${fixed(row.spread * 100, 1)}% | ${ratioOf(section, row)} |`);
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
  if (gpu) {
    out.push(
      `GPU: ${gpu.size}×${gpu.size} ${(gpu.format ?? 'rgba32f').toUpperCase()} target, cells ${1 / gpu.scale} px wide; median of ${gpu.repeats} interleaved repeats; ` +
        'spread is the interquartile range over the median; "at the floor": no slower than the constant shader, so bound by the harness, not the noise; × is the ratio to the same function\'s F2-F1 row (for the brute force and lygia: to the 3×3 function of the same dimension).',
      '',
      table(gpu, ['GPU program', 'M samples/s', 'spread', '× plain']),
      '',
    );
  }
  if (cpu) {
    out.push(
      `CPU: Node ${results.node}, one thread, a ${Math.sqrt(cpu.points)}² raster of points; median of ${cpu.repeats} interleaved repeats; × is fast over reference.`,
      '',
      table(cpu, ['CPU function', 'M samples/s', 'spread', '× reference']),
      '',
    );
  }
  const targets = judgeTargets(results);
  if (targets.length) {
    out.push('| target | ratio | noise | result |', '| --- | ---: | ---: | --- |');
    for (const t of targets) {
      const result = t.goal <= 1 && !t.differs ? 'met: no measurable difference' : t.met ? 'met' : 'missed';
      out.push(`| ${t.name} | ${fixed(t.ratio, 2)}× | ±${fixed(t.noise * 100, 1)}% | ${result} |`);
    }
    out.push('');
  }
  return out.join('\n');
}
