// Every snippet, in every form it ships in, through Khronos' reference compiler
// (glslangValidator, Debian's glslang-tools), which is stricter than Mesa: alone and all of
// them together, as GLSL ES 3.00 (WebGL2) and, but for the integer-hash family the README
// marks WebGL2 only, as GLSL ES 1.00 (WebGL1).
import { spawnSync } from 'node:child_process';
import { describe, expect, test } from 'vitest';
import * as full from '../src/generated/glsl.js';
import * as min from '../src/generated/glsl-min.js';
import { catalogue, takesCells } from '../src/catalogue.js';
import { shadertoySource } from '../src/index.js';

const VALIDATOR = 'glslangValidator';
const installed = spawnSync(VALIDATOR, ['--version'], { encoding: 'utf8' });

/** The validator's verdict on one fragment shader: its exit status and what it printed. */
function validate(source) {
  const { status, stdout, stderr } = spawnSync(VALIDATOR, ['--stdin', '-S', 'frag'], { input: source, encoding: 'utf8' });
  return { status, log: `${stdout}${stderr}` };
}

const shader = {
  '3.00': (body) => `#version 300 es\nprecision highp float;\nprecision highp int;\n${body}\nout vec4 color;\nvoid main() { color = vec4(0.0); }\n`,
  '1.00': (body) => `#version 100\nprecision highp float;\n${body}\nvoid main() { gl_FragColor = vec4(0.0); }\n`,
};

/** The WebGL1-capable snippets: all but the integer-hash family (uint arithmetic is ES 3.00). */
const webgl1 = (name) => !(Object.hasOwn(catalogue, name) && takesCells(name));

test('glslangValidator is installed', () => {
  expect(installed.error, `the tests need Khronos' ${VALIDATOR}; on Debian: apt-get install glslang-tools`).toBeUndefined();
  expect(installed.stdout).toMatch(/Glslang Version/);
});

describe.skipIf(installed.error).each([
  ['full', full],
  ['comment-free', min],
])('the %s snippets', (form, snippets) => {
  const names = Object.keys(snippets);

  test.each(names)('%s compiles alone as GLSL ES 3.00', (name) => {
    const { status, log } = validate(shader['3.00'](snippets[name]));
    expect(status, log).toBe(0);
  });

  test.each(names.filter(webgl1))('%s compiles alone as GLSL ES 1.00', (name) => {
    const { status, log } = validate(shader['1.00'](snippets[name]));
    expect(status, log).toBe(0);
  });

  test('all of them, each twice, compile together as GLSL ES 3.00', () => {
    const body = [...names, ...names].map((name) => snippets[name]).join('\n');
    const { status, log } = validate(shader['3.00'](body));
    expect(status, log).toBe(0);
  });

  test('all the WebGL1 ones, each twice, compile together as GLSL ES 1.00', () => {
    const body = [...names, ...names].filter(webgl1).map((name) => snippets[name]).join('\n');
    const { status, log } = validate(shader['1.00'](body));
    expect(status, log).toBe(0);
  });
});

test.skipIf(installed.error)('the validator refuses a broken snippet, so a pass means something', () => {
  const broken = full.cellular2D.replace('vec2 Pf = fract(P);', 'vec2 Pf = fract(P)');
  expect(broken).not.toBe(full.cellular2D);
  expect(validate(shader['3.00'](broken)).status).not.toBe(0);
  // ES 1.00 has no uint: the integer-hash family must fail there, as the README says.
  expect(validate(shader['1.00'](full.cellular2DInt)).status).not.toBe(0);
});

test.skipIf(installed.error)('a Shadertoy form compiles inside the uniforms and main that Shadertoy adds', () => {
  const view = { variant: 'cellular3D', output: 'F1', ramp: 'viridis', scale: 1 / 32, offset: [0, 0], jitter: 1, z: 0, contrast: 1, invert: false, speed: 0.25 };
  const body = `uniform vec3 iResolution;\nuniform float iTime;\n${shadertoySource(view)}`;
  const source = `#version 300 es\nprecision highp float;\nprecision highp int;\n${body}\nout vec4 color;\nvoid main() { mainImage(color, gl_FragCoord.xy); }\n`;
  const { status, log } = validate(source);
  expect(status, log).toBe(0);
});

// The configurable snippets branch on CELLULAR_METRIC (the 3D ones add a shell under Manhattan and Minkowski): each branch compiles in both versions.
describe.each(['CELLULAR_MANHATTAN', 'CELLULAR_CHEBYSHEV', 'CELLULAR_MINKOWSKI'])('under %s', (metric) => {
  const configurable = Object.keys(catalogue).filter((name) => catalogue[name].role === 'configurable' && !catalogue[name].euclideanOnly);
  test.each(configurable.flatMap((name) => ['3.00', '1.00'].map((version) => [name, version])))('%s compiles as GLSL ES %s', (name, version) => {
    const { status, log } = validate(shader[version](`#define CELLULAR_METRIC ${metric}\n${full[name]}`));
    expect(status, log).toBe(0);
  });
});
