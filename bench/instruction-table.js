// The instruction-count tables of the bench page, from bench/results/instructions-*.json
// (npm run bench:instructions).
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';

const FUNCTIONS = ['cellular2D', 'cellular2x2', 'cellular3D', 'cellular2x2x2'];

/** A row's count as the table shows it: a count with loops kept is of the code, not of the work. */
function shown(row) {
  if (!row) return '—';
  return row.innerLoops > 0 ? `${row.operations} (code; ${row.innerLoops} loop${row.innerLoops > 1 ? 's' : ''} kept)` : String(row.operations);
}

const breakdown = ({ ops }) =>
  Object.entries(ops)
    .sort((a, b) => b[1] - a[1])
    .map(([op, n]) => `${op} ${n}`)
    .join(', ');

/** Markdown of one instructions results file. */
export function instructionTables(results) {
  const find = (id) => results.rows.find((r) => r.id === id);
  const lines = [
    `Operations per evaluation (\`npm run bench:instructions\`, ${results.date.slice(0, 10)}, ${results.renderer.renderer}): ` +
      'the scalar ALU operations of the NIR that Mesa hands to llvmpipe (`MESA_GLSL=dump`; ANGLE\'s translation and Mesa\'s optimisation done, ' +
      'before LLVM), for one call of each function, the point and the output subtracted. Each is one SIMD instruction over 8 pixels on llvmpipe, ' +
      'before LLVM folds some (most `fneg` into a subtraction) and expands others: a float `fmin` or `fmax` becomes the x86 min or max, a NaN test and a select (Mesa\'s gallivm, so that a NaN yields the other operand), ' +
      'which is why the sorts take the integer min and max of the distances\' bits (`imin`, `imax`; glsl/cellular-nearer.glsl). A count marked "code" is of a shader that kept a loop, so the work is larger. ' +
      'This Mesa build prints no LLVM IR or assembly (`GALLIVM_DEBUG` is in debug builds only).',
    '',
    '| function | ours, runtime jitter | ours, jitter as a literal | reference code | reference code, runtime jitter | glsl-worley | lygia | ours, by operation |',
    '| --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |',
  ];
  for (const v of FUNCTIONS) {
    const ours = find(v);
    if (!ours) continue;
    const peer = (key) => shown(ours.peers?.[key] ? find(ours.peers[key]) : null);
    lines.push(`| ${v} | ${shown(ours)} | ${shown(find(`${v} literal`))} | ${peer('reference')} | ${peer('reference, runtime jitter')} | ${peer('glsl-worley')} | ${peer('lygia')} | ${breakdown(ours)} |`);
  }
  const features = results.rows.filter((r) => r.peers?.plain);
  if (features.length) {
    lines.push('', '| function (every output summed) | operations | × its plain function\'s |', '| --- | ---: | ---: |');
    for (const row of features) {
      const plain = find(row.peers.plain);
      lines.push(`| ${row.id} | ${shown(row)} | ${row.innerLoops > 0 ? '—' : `${(row.operations / plain.operations).toFixed(2)}×`} |`);
    }
  }
  return lines.join('\n');
}

/** The tables of every instructions results file in `folder`, or null when there is none. */
export function instructionSection(folder) {
  const files = readdirSync(folder).filter((f) => /^instructions-.*\.json$/.test(f)).sort();
  if (!files.length) return null;
  return files.map((f) => instructionTables(JSON.parse(readFileSync(join(folder, f), 'utf8')))).join('\n\n');
}
