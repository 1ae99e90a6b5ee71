// The targets, judged from one run's results. A difference smaller than the spread
// between repeats of the same program counts as no difference.
import { compare, summarise } from './stats.js';

const row = (section, id) => {
  const found = section.rows.find((r) => r.id === id);
  if (!found) throw new Error(`the results have no row "${id}"`);
  return { ...found, ...summarise(found.samples) };
};

function verdict(name, a, b, goal) {
  const { ratio, noise, differs } = compare(a, b);
  // A goal of at most "as fast as" is also met when the two cannot be told apart.
  const met = ratio >= goal || (goal <= 1 && !differs);
  return { name, ratio, noise, goal, differs, met, a: a.id, b: b.id };
}

/** [{ name, ratio, noise, goal, differs, met, a, b }] for every target the results can judge. */
export function judgeTargets({ gpu, cpu }) {
  const targets = [];
  // The targets read one-sample rows; the K-evaluation mode has its own table of ratios.
  if (gpu && gpu.mode !== 'evaluations') {
    for (const variant of ['cellular2D', 'cellular2x2', 'cellular3D', 'cellular2x2x2']) {
      targets.push(verdict(`${variant}: runtime jitter within 3% of a literal`, row(gpu, `${variant} F2-F1`), row(gpu, `${variant} literal`), 0.97));
    }
    targets.push(verdict('cellular2D at least as fast as lygia worley2(vec2)', row(gpu, 'cellular2D F2-F1'), row(gpu, 'lygia worley2 2D'), 1));
    targets.push(verdict('cellular3D at least as fast as lygia worley2(vec3)', row(gpu, 'cellular3D F2-F1'), row(gpu, 'lygia worley2 3D'), 1));
  }
  if (cpu) {
    targets.push(verdict('fastCellular2D at least 2× fastnoise-lite 2D', row(cpu, 'cellular2D fast'), row(cpu, 'fastnoise-lite 2D'), 2));
    targets.push(verdict('fastCellular3D at least 2× fastnoise-lite 3D', row(cpu, 'cellular3D fast'), row(cpu, 'fastnoise-lite 3D'), 2));
  }
  return targets;
}
