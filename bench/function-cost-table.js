// The bench page's table of what the newer functions cost beside the function whose points
// they search, from bench/results/function-cost-*.json (node bench/function-cost.js).
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';

/** Markdown of one function-cost results file. */
export function functionCostTable(results) {
  const lines = [
    `${results.date}, ${results.renderer}: ${results.size}² RGBA8, ${results.evaluations} evaluations a pixel (every returned float summed), ` +
      `${results.rounds} interleaved rounds; the function's throughput over its baseline's, median ± the interquartile range. Below 1 is slower.`,
    '',
    '| function ÷ baseline | throughput ratio |',
    '| --- | ---: |',
  ];
  for (const { label, ratio, spread } of results.rows) lines.push(`| ${label} | ${ratio.toFixed(2)} ± ${spread.toFixed(2)} |`);
  return lines.join('\n');
}

/** The tables of every function-cost results file in `folder`, or null when there is none. */
export function functionCostSection(folder) {
  const files = readdirSync(folder).filter((f) => /^function-cost-.*\.json$/.test(f)).sort();
  if (!files.length) return null;
  return files.map((f) => functionCostTable(JSON.parse(readFileSync(join(folder, f), 'utf8')))).join('\n\n');
}
