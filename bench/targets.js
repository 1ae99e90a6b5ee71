// The targets, judged from one run's results. A difference smaller than the spread
// between repeats of the same program counts as no difference.
import { compare, median, spread, summarise } from './stats.js';
import { FEATURE_FUNCTIONS } from './gpu-programs.js';
import { catalogue } from '../src/catalogue.js';

const FUNCTIONS = ['cellular2D', 'cellular2x2', 'cellular3D', 'cellular2x2x2'];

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

/**
 * The same verdict from rows timed side by side in every round (the K-evaluation mode): the
 * median of the rounds' ratios, and their interquartile range over it as the noise, so
 * drift between rounds cancels.
 */
function pairedVerdict(name, a, b, goal) {
  const ratios = a.samples.map((rate, round) => rate / b.samples[round]);
  const ratio = median(ratios);
  const noise = spread(ratios);
  const differs = Math.abs(ratio - 1) > noise;
  const met = ratio >= goal;
  // Short of the goal by less than the spread: the run cannot tell, and says so.
  const result = met ? 'met' : ratio * (1 + noise) >= goal ? 'missed, by less than the spread' : 'missed';
  return { name, ratio, noise, goal, differs, met, result, a: a.id, b: b.id };
}

// Why a target is missed, where a run shows it: what was found by reading the compiled code
// (npm run bench:instructions) and by timing variants (issue 14's notes).
const CAUSES = {
  literalOne: 'a literal jitter 1 folds the jitter multiplications away (Instruction counts); code that takes jitter at run time keeps them, and dropping them would change the float32 values (bench/hoisting-ulps.js)',
  literal: 'the same operations as with the literal (Instruction counts): on llvmpipe a factor read from a uniform costs more than a constant one',
  rings: 'the search beyond the block that makes it exact, and the scan for the nearest cells (Edge: the bisectors): llvmpipe runs every branch and loop body under a mask, so what a GPU skips is paid on every evaluation (npm run bench:exactness)',
  // On a GPU the causes found on llvmpipe are not known to hold.
  gpu: 'not analysed on this GPU (the causes found are llvmpipe\'s)',
  cpu: 'the F1 and F2 updates are branches on the data that mispredict, and V8 compiles double min and max to branches too; an exact branch-free select cost more',
};

/** Ours over the reference code given the same runtime jitter ({ ratio, noise }), where the run timed it. */
function overRuntimeReference(gpu, variant) {
  const id = `reference ${variant}, runtime jitter`;
  if (!gpu.rows.some((r) => r.id === id)) return null;
  const { ratio, noise } = pairedVerdict('', row(gpu, variant), row(gpu, id), 1);
  return { ratio, noise };
}

/** Why `ours` trails the reference code: whether it trails the reference's own code under the same runtime jitter, or our own literal. */
function referenceCause(runtime, literal) {
  if (!runtime) return null;
  const against = `ours over the reference code with the same runtime jitter: ${runtime.ratio.toFixed(2)}× ±${(runtime.noise * 100).toFixed(1)}%`;
  if (runtime.ratio * (1 + runtime.noise) < 1) return `slower than the reference's code itself (${against})`;
  if (literal && literal.ratio * (1 + literal.noise) < 0.99) return `the reference's jitter is a literal: ${against}`;
  // Neither the reference's code nor the literal accounts for it: what is left is the run's noise.
  const literalPart = literal ? ` nor than a literal jitter (${literal.ratio.toFixed(2)}× ±${(literal.noise * 100).toFixed(1)}%)` : '';
  return `not slower than the reference's code (${against})${literalPart}: the two run level, within the run's spread`;
}

/** A cause found on llvmpipe, as it applies to the renderer of `gpu`'s run. */
function causesOn(gpu) {
  const software = /llvmpipe|swiftshader|softpipe/i.test(gpu.renderer.renderer);
  return (cause) => (software ? cause : CAUSES.gpu);
}

/** The K-evaluation mode's targets: those of its rows that are there (the reference code's only where it was found). */
function evaluationTargets(gpu) {
  const onThis = causesOn(gpu);
  const has = (id) => gpu.rows.some((r) => r.id === id);
  const judge = (name, a, b, goal, cause = null) => (has(a) && has(b) ? [{ ...pairedVerdict(name, row(gpu, a), row(gpu, b), goal), cause }] : []);
  return [
    ...FUNCTIONS.flatMap((v) => {
      const runtime = overRuntimeReference(gpu, v);
      const literal = has(`${v} literal`) ? pairedVerdict('', row(gpu, v), row(gpu, `${v} literal`), 1) : null;
      return judge(`${v} (runtime jitter) at least 1.00× the reference code`, v, `reference ${v}`, 1, referenceCause(runtime, literal)).map((t) => ({ ...t, runtime }));
    }),
    ...FUNCTIONS.flatMap((v) => judge(`${v}: runtime jitter at least 0.99× a literal`, v, `${v} literal`, 0.99, onThis(catalogue[v].defaultJitter === 1 ? CAUSES.literalOne : CAUSES.literal))),
    ...judge('cellular3D at least 1.05× lygia worley2(vec3)', 'cellular3D', 'lygia worley2 3D', 1.05),
    ...FEATURE_FUNCTIONS.flatMap((f) => {
      const plain = `cellular${catalogue[f].dimension}D`;
      return judge(`${f} at least 0.6× ${plain}`, f, plain, 0.6, onThis(CAUSES.rings));
    }),
  ];
}

/**
 * fastCellular2D and 3D against fastnoise-lite: at the main raster, and, where the run has
 * them, at every spacing and call shape, judged by the least of those ratios.
 */
function cpuTargets(cpu) {
  return [2, 3].map((d) => {
    const name = `fastCellular${d}D at least 2× fastnoise-lite ${d}D`;
    const pairs = [[`cellular${d}D fast`, `fastnoise-lite ${d}D`], ...cpu.rows.filter((r) => r.id.startsWith(`fastCellular${d}D, `)).map((r) => [r.id, r.reference])];
    if (pairs.length === 1) return verdict(name, row(cpu, pairs[0][0]), row(cpu, pairs[0][1]), 2);
    const verdicts = pairs.map(([a, b]) => pairedVerdict(name, row(cpu, a), row(cpu, b), 2));
    const least = verdicts.reduce((worst, v) => (v.ratio < worst.ratio ? v : worst));
    const where = least.a.includes(', ') ? least.a.slice(least.a.indexOf(', ') + 2) : 'texel, direct';
    return { ...least, name: `${name}, at every spacing and call shape (least: ${where})`, cause: CAUSES.cpu };
  });
}

/** [{ name, ratio, noise, goal, differs, met, result?, cause?, runtime?, a, b }] for every target the results can judge (runtime: ours over the reference code with the same runtime jitter). */
export function judgeTargets({ gpu, cpu }) {
  const targets = [];
  if (gpu?.mode === 'evaluations') targets.push(...evaluationTargets(gpu));
  else if (gpu) {
    const onThis = causesOn(gpu);
    for (const variant of FUNCTIONS) {
      const cause = onThis(catalogue[variant].defaultJitter === 1 ? CAUSES.literalOne : CAUSES.literal);
      targets.push({ ...verdict(`${variant}: runtime jitter within 3% of a literal`, row(gpu, `${variant} F2-F1`), row(gpu, `${variant} literal`), 0.97), cause });
    }
    targets.push({ ...verdict('cellular2D at least as fast as lygia worley2(vec2)', row(gpu, 'cellular2D F2-F1'), row(gpu, 'lygia worley2 2D'), 1), cause: onThis(null) });
    targets.push({ ...verdict('cellular3D at least as fast as lygia worley2(vec3)', row(gpu, 'cellular3D F2-F1'), row(gpu, 'lygia worley2 3D'), 1), cause: onThis(null) });
  }
  if (cpu) targets.push(...cpuTargets(cpu));
  return targets;
}
