// The bench harness runs and reports what it measured (tiny sizes: structure, not speed;
// speed is for npm run bench). And the README's tables are the results files' own.
import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { renderProgramSources } from '../src/index.js';
import { benchPrograms, evaluationPrograms } from '../bench/gpu-programs.js';
import { LEAST_EVALUATIONS, benchGPU } from '../bench/gpu.js';
import { referenceFound } from '../bench/peers.js';
import { benchCPU } from '../bench/cpu.js';
import { floorNote, markdownReport } from '../bench/report.js';
import { judgeTargets } from '../bench/targets.js';
import { compare, median, spread } from '../bench/stats.js';
import { benchmarkSection, benchPage, benchPagePath, latestResults, readmePath, regenerated } from '../bench/readme.js';
import { webgl2 } from './gl.js';

describe('bench statistics', () => {
  test('median and spread', () => {
    expect(median([3, 1, 2])).toBe(2);
    expect(median([4, 1, 3, 2])).toBe(2.5);
    expect(spread([90, 95, 100, 105, 110])).toBeCloseTo(0.1);
  });

  test('a difference inside the spread of repeats is no difference', () => {
    expect(compare({ median: 102, spread: 0.05 }, { median: 100, spread: 0.01 }).differs).toBe(false);
    expect(compare({ median: 110, spread: 0.05 }, { median: 100, spread: 0.01 }).differs).toBe(true);
  });
});

test('a row is "at the floor" only when it is as fast as the constant shader; a slow row hidden by noise says so', () => {
  const section = (samples) => ({ rows: [{ id: 'constant', samples: [1000, 1000, 1000, 1000] }, { id: 'row', samples }] });
  const note = (samples) => floorNote(section(samples), section(samples).rows[1]);
  expect(note([1000, 1000, 999, 1001])).toBe('at the floor');
  expect(note([500, 500, 500, 500])).toBeNull();
  // A median at a fifth of the floor's, repeats from 50 to 1000: not measurably different, but not at it either.
  expect(note([50, 150, 250, 1000])).toBe('too noisy to tell from the floor');
  const floor = section([1, 1]).rows[0];
  expect(floorNote(section([1, 1]), floor)).toBeNull();
});

describe('bench programs', () => {
  const programs = benchPrograms();

  test('the plain rows are exactly what createCellularRenderer draws', () => {
    for (const variant of ['cellular2D', 'cellular2x2', 'cellular3D', 'cellular2x2x2']) {
      for (const output of ['F1', 'F2', 'F2-F1', 'F1*F2']) {
        expect(programs.find((p) => p.id === `${variant} ${output}`).fragment).toBe(renderProgramSources(variant, output).fragment);
      }
    }
  });

  test('ids are unique and every reference names a row', () => {
    const ids = new Set(programs.map((p) => p.id));
    expect(ids.size).toBe(programs.length);
    for (const { reference } of programs) if (reference) expect(ids.has(reference)).toBe(true);
  });
});

describe('bench harness, tiny run', () => {
  const gpu = benchGPU(webgl2(), { size: 8, repeats: 2, seconds: 1e-4 });
  const cpu = benchCPU({ repeats: 2, seconds: 1e-4, side: 8 });
  const results = { date: new Date().toISOString(), machine: { name: 'test', cpu: 'test', cores: 1, note: '' }, node: process.versions.node, gpu, cpu };

  test('every GPU program was timed each round, with a renderer string', () => {
    expect(gpu.rows.length).toBe(benchPrograms().length);
    expect(gpu.renderer.renderer).toMatch(/\S/);
    for (const row of gpu.rows) {
      expect(row.samples).toHaveLength(2);
      expect(row.draws).toBeGreaterThanOrEqual(3);
      expect(row.median).toBeGreaterThan(0);
      expect(Number.isFinite(row.median)).toBe(true);
    }
    expect(webgl2().getError()).toBe(webgl2().NO_ERROR);
  });

  test('every CPU case was timed each round, fastnoise-lite included', () => {
    expect(cpu.rows.map((r) => r.id)).toEqual(expect.arrayContaining(['cellular2D fast', 'cellular3D reference', 'fastnoise-lite 2D', 'fastnoise-lite 3D']));
    for (const row of cpu.rows) {
      expect(row.samples).toHaveLength(2);
      expect(row.median).toBeGreaterThan(0);
    }
  });

  test('the report has a row for every measurement and a verdict for every target', () => {
    const report = markdownReport(results);
    for (const row of [...gpu.rows, ...cpu.rows]) expect(report).toContain(`| ${row.label}`);
    const targets = judgeTargets(results);
    expect(targets).toHaveLength(8);
    for (const t of targets) expect(report).toContain(`| ${t.name} |`);
  });
});

describe('bench harness, K-evaluation mode, tiny run', { timeout: 120_000 }, () => {
  const gpu = benchGPU(webgl2(), { size: 8, repeats: 2, seconds: 1e-4, evaluations: LEAST_EVALUATIONS });

  test('every program sums K calls, and every peer row it names exists', () => {
    const programs = evaluationPrograms(LEAST_EVALUATIONS);
    const ids = new Set(programs.map((p) => p.id));
    expect(ids.size).toBe(programs.length);
    for (const { id, fragment, peers } of programs) {
      if (id !== 'constant') expect(fragment).toContain(`k < ${LEAST_EVALUATIONS}`);
      // Cell and Grad rows sum every member of their result, so none is dead code.
      if (/Cell$/.test(id)) expect(fragment).toMatch(/r\.nearest.*r\.second.*r\.value/);
      if (/Grad$/.test(id)) expect(fragment).toMatch(/r\.gradF1.*r\.gradF2/);
      for (const peer of Object.values(peers ?? {})) if (peer) expect(ids.has(peer)).toBe(true);
    }
    // The reference code runs exactly when its folder is there.
    expect(programs.some((p) => p.id.startsWith('reference '))).toBe(referenceFound());
    // Beside each as published, the same reference code with its jitter #define made the uniform.
    const runtime = programs.filter((p) => p.id.endsWith(', runtime jitter'));
    expect(runtime).toHaveLength(referenceFound() ? 4 : 0);
    // Its jitter is the uniform, read through the once-a-pixel copy as ours is.
    for (const { fragment } of runtime) expect(fragment).toMatch(/^#define jitter pixelJitter$/m);
    expect(programs.filter((p) => p.id.startsWith('glsl-worley '))).toHaveLength(4);
  });

  test('the loop reads no uniform and not gl_FragCoord: each is read once a pixel, before it', () => {
    for (const { id, fragment } of evaluationPrograms(LEAST_EVALUATIONS)) {
      if (id === 'constant') continue;
      const [before, loop] = fragment.split(/\n  for \(int k = 0;/);
      expect(loop, id).toBeDefined();
      expect(loop).not.toMatch(/\bu_jitter\b|\bu_z\b|gl_FragCoord/);
      // Nor do the functions it calls (the sources above main).
      expect(before.slice(0, before.indexOf('void main()'))).not.toMatch(/\bu_jitter\b(?!;)|\bu_z\b(?!;)/);
      expect(before).toMatch(/pixelJitter = gl_FragCoord\.x < 0\.0 \? 0\.0 : u_jitter;/);
    }
  });

  test('the results record the mode, K and whether the reference code was found, and every row was timed', () => {
    expect(gpu).toMatchObject({ mode: 'evaluations', evaluations: LEAST_EVALUATIONS, format: 'rgba8', referenceCode: { found: referenceFound() } });
    expect(gpu.rows.map((r) => r.id)).toEqual(evaluationPrograms(LEAST_EVALUATIONS).map((p) => p.id));
    for (const row of gpu.rows) {
      expect(row.samples).toHaveLength(2);
      expect(Number.isFinite(row.median) && row.median > 0).toBe(true);
    }
    expect(webgl2().getError()).toBe(webgl2().NO_ERROR);
  });

  test('the report shows a row for every program, with ratios to each peer, and a verdict for every K-mode target', () => {
    const results = { date: new Date().toISOString(), machine: { name: 'test', cpu: 'test', cores: 1, note: '' }, node: process.versions.node, gpu };
    const report = markdownReport(results);
    expect(report).toContain('| GPU program | M evaluations/s | M pixels/s | spread | × reference | × reference, runtime jitter | × lygia | × glsl-worley | × literal | × plain |');
    for (const row of gpu.rows) expect(report).toContain(`| ${row.label}`);
    const targets = judgeTargets(results);
    // Jitter against a literal (4), cellular3D against lygia (1), Cell, Edge and Grad against their plain function (6), and the reference code's 4 where it was found.
    expect(targets).toHaveLength(11 + (referenceFound() ? 4 : 0));
    for (const t of targets) {
      expect(report).toContain(`| ${t.name} |`);
      expect(t.result).toMatch(/^(met|missed|missed, by less than the spread)$/);
      expect(t.met).toBe(t.ratio >= t.goal);
      // Every missed target says why, and a target of the reference code says so from this run's own rows.
      if (!t.met) expect(t.cause).toMatch(/\w/);
      if (!t.met && referenceFound() && / the reference code$/.test(t.name)) expect(t.cause).toMatch(/same runtime jitter: \d/);
    }
    expect(targets.some((t) => t.name.startsWith('one-sample'))).toBe(false);
  });

  test('the cpu clock times the same programs, and an unknown clock is refused', () => {
    const timed = benchGPU(webgl2(), { size: 8, repeats: 1, seconds: 1e-4, evaluations: LEAST_EVALUATIONS, clock: 'cpu' });
    expect(timed.clock).toBe('cpu');
    for (const row of timed.rows) expect(Number.isFinite(row.median) && row.median > 0).toBe(true);
    expect(() => benchGPU(webgl2(), { size: 8, repeats: 1, seconds: 1e-4, evaluations: LEAST_EVALUATIONS, clock: 'sundial' })).toThrow(/clock/);
  });

  test('fewer evaluations than the least K are refused', () => {
    expect(() => benchGPU(webgl2(), { size: 8, repeats: 1, seconds: 1e-4, evaluations: LEAST_EVALUATIONS - 1 })).toThrow(/at least/);
  });
});

test('in K-evaluation mode a row is at the floor when its pixel rate (evaluations over K) matches the constant shader', () => {
  const section = (samples) => ({ mode: 'evaluations', evaluations: 16, rows: [{ id: 'constant', samples: [100, 100, 100, 100] }, { id: 'row', samples }] });
  const note = (samples) => floorNote(section(samples), section(samples).rows[1]);
  expect(note([1600, 1600, 1600, 1600])).toBe('at the floor');
  expect(note([800, 800, 800, 800])).toBeNull();
});

test.runIf(latestResults().length > 0)('bench/README.md shows the latest results, and both pages are as npm run readme writes them', () => {
  expect(existsSync(benchPagePath)).toBe(true);
  const page = readFileSync(benchPagePath, 'utf8');
  expect(page).toBe(benchPage());
  // The benchmark tables read the same on their page as they were written (only links move).
  expect(page).toContain(benchmarkSection().split('\n').slice(2, 8).join('\n'));
  const readme = readFileSync(readmePath, 'utf8');
  expect(regenerated(readme), 'README.md: run npm run readme').toBe(readme);
  expect(readme).toContain('[bench/README.md](bench/README.md)');
});
