// No drift between the two languages, on the side a test can see without a GPU: every
// catalogue function and fractal sum has a WGSL twin that defines a function of its name
// (with a FromCell entry point where the GLSL takes an int cell, and 2D and 3D forms of
// each fractal sum), wgsl/ holds nothing the catalogue does not name, and the module keeps
// each helper once. That the twins agree with the CPU reference (and so with the GLSL,
// which is checked against the same CPU) is asserted in Chromium: wgsl-vs-cpu.test.js and
// wgsl-features.test.js.
import { readFileSync, readdirSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { catalogue, fractals, snippetNames, takesCells, takesIntSeed } from '../src/catalogue.js';
import { results } from '../src/results.js';
import { CellularError } from '../src/checks.js';
import { combineWgsl, fractalWgsl, wgsl } from '../src/generated/wgsl.js';
import { missingWgsl } from '../scripts/build-wgsl.js';

const WGSL_DIR = new URL('../wgsl/', import.meta.url);
const defines = (source, fn) => new RegExp(`^fn ${fn}\\(`, 'm').test(source);

test('every catalogue function and fractal sum has a WGSL twin', () => {
  expect(missingWgsl()).toEqual([]);
  expect(Object.keys(wgsl).sort()).toEqual([...snippetNames].sort());
});

describe.each(Object.keys(catalogue))('%s', (name) => {
  const info = catalogue[name];
  test('defines its functions, with the result struct of its GLSL', () => {
    const source = wgsl[name];
    expect(defines(source, name), `fn ${name}(`).toBe(true);
    if (takesCells(name)) expect(defines(source, `${name}FromCell`), `fn ${name}FromCell(`).toBe(true);
    const { dimension, returns, role, parameter } = info;
    // A per-call parameter (smoothness) sits between P and jitter, as in the GLSL.
    const plain = [`P: vec${dimension}f`, ...(parameter ? [`${parameter}: f32`] : []), 'jitter: f32'].join(', ');
    // A configurable one takes period and seed after P, its own parameter, jitter, then the metric.
    const own = parameter ? `${parameter}: f32, ` : '';
    const parameters = role === 'configurable' ? `P: vec${dimension}f, period: vec${dimension}f, seed: f32, ${own}jitter: f32, metric: u32, minkowski: f32` : plain;
    const type = { vec2: 'vec2f', vec3: 'vec3f', float: 'f32' }[returns] ?? returns;
    expect(source).toContain(`fn ${name}(${parameters}) -> ${type} {`);
    if (returns.endsWith('Result')) {
      const struct = new RegExp(`struct ${returns} \\{([^}]*)\\}`).exec(source)?.[1] ?? '';
      const fields = [...struct.matchAll(/(\w+):/g)].map((m) => m[1]);
      // The struct's fields are the result layout's (src/results.js), in order.
      const layout = [...new Set(results[returns].floats.map((f) => (f === 'F1' || f === 'F2' ? 'F' : f.split('.')[0])))];
      expect(fields).toEqual(layout);
    }
  });
});

// WGSL has no overloads: the GLSL's (..., jitter, int seed) forms are NAMESeeded and NAMESeededFromCell.
test.each(Object.keys(catalogue).filter(takesIntSeed))('%s has Seeded forms taking an i32 seed', (name) => {
  const d = catalogue[name].dimension;
  expect(wgsl[name]).toContain(`fn ${name}Seeded(P: vec${d}f, jitter: f32, seed: i32) -> vec2f {`);
  expect(wgsl[name]).toContain(`fn ${name}SeededFromCell(cell: vec${d}i, f: vec${d}f, jitter: f32, seed: i32) -> vec2f {`);
});

test.each(Object.values(fractals).map((f) => f.name))('%s has 2D and 3D forms and takes a basis of its own', (name) => {
  for (const d of [2, 3]) expect(defines(wgsl[name], `${name}${d}D`)).toBe(true);
  const own = fractalWgsl(name, 'fn cellularFractalBasis2D(P: vec2f, jitter: f32) -> f32 { return 0.0; }');
  expect(own).not.toContain('fn cellular2D(');
  expect(own).toContain('fn cellularFractalBasis2D(P: vec2f, jitter: f32) -> f32 { return 0.0; }');
  expect(() => fractalWgsl('cellularNope', '')).toThrow(CellularError);
});

test('combineWgsl holds each function once, however many snippets share it', () => {
  const all = combineWgsl(...snippetNames);
  const names = [...all.matchAll(/^(?:fn|struct|const) (\w+)/gm)].map((m) => m[1]);
  expect(names.filter((n, i) => names.indexOf(n) !== i)).toEqual([]);
  for (const name of snippetNames) expect(all).toContain(wgsl[name].split('\n').find((line) => line.startsWith('fn ')));
  expect(combineWgsl('cellular2D', 'cellular2D')).toBe(wgsl.cellular2D);
  expect(() => combineWgsl('cellular9D')).toThrow(/no WGSL for "cellular9D"; use one of cellular2D/);
});

test("WGSL's truncating % never stands in for GLSL's floor-based mod, and every name is prefixed", () => {
  for (const file of readdirSync(WGSL_DIR, { recursive: true }).filter((f) => f.endsWith('.wgsl'))) {
    const code = readFileSync(new URL(file, WGSL_DIR), 'utf8').replace(/\/\/.*$/gm, '');
    expect(code, file).not.toMatch(/%/);
    if (file.startsWith('program')) continue;
    for (const [, kind, name] of code.matchAll(/^(fn|struct|const) (\w+)/gm)) expect(name, `${file}: ${kind} ${name}`).toMatch(/^(cellular|CELLULAR_)/);
  }
});
