// What the playground tells a user: every output and setting has its explanation, every
// function's comes from the catalogue, no two shortcuts share a key, and the playground's
// GLSL stages go where main can see them, or stop with a reason.
import { expect, test } from 'vitest';
import { catalogue, outputs, pointCount, renderProgramSources } from '../src/index.js';
import { shortcuts } from '../playground/shortcuts.js';
import { defaults, drawable, NOISE_KEYS } from '../playground/settings.js';
import { insertBeforeMain, warpWithUniform } from '../playground/stages.js';
import { functionMeaning, outputMeanings, settingMeanings } from '../playground/tooltips.js';

test('every output and every setting has its explanation', () => {
  expect(Object.keys(outputMeanings).sort()).toEqual(Object.keys(outputs).sort());
  for (const key of [...Object.keys(defaults).filter((key) => key !== 'b'), ...NOISE_KEYS]) expect(settingMeanings[key], key).toMatch(/\w/);
});

test("a function's tooltip is written from its catalogue entry", () => {
  for (const name of drawable) {
    const { dimension, defaultJitter } = catalogue[name];
    expect(functionMeaning(name)).toContain(`${name}: ${dimension}D P`);
    expect(functionMeaning(name)).toContain(`(${pointCount(name)} feature points)`);
    expect(functionMeaning(name)).toContain(`default jitter ${Number(defaultJitter.toFixed(4))}`);
  }
});

test('no two shortcuts share a key', () => {
  const keys = shortcuts.flatMap((shortcut) => shortcut.keys);
  expect(new Set(keys).size).toBe(keys.length);
});

test('a stage goes just before the main template, or the playground says it cannot', () => {
  const { fragment } = renderProgramSources('cellular2D', 'F1');
  const staged = insertBeforeMain(fragment, 'render.frag', warpWithUniform());
  expect(staged.indexOf('#define CELLULAR_VALUE(P, jitter) cellularWarped(P, jitter)')).toBeGreaterThan(staged.indexOf('#define CELLULAR_VALUE(P, jitter) cellularOutputF1'));
  expect(staged.indexOf('void main()')).toBeGreaterThan(staged.indexOf('cellularWarped(P, jitter)'));
  expect(() => insertBeforeMain(fragment + '\n// a line after main', 'render.frag', '')).toThrow(/does not end with render.frag/);
});
