// The GLSL snippets as a user pastes them: self-contained, combinable, WebGL1 and WebGL2.
import { describe, expect, test } from 'vitest';
import * as snippets from '../src/generated/glsl.js';
import { createProgramFromSources } from '../src/webgl/program.js';
import { vertexSource, outputSource } from '../src/webgl/sources.js';
import { catalogue, takesCells } from '../src/catalogue.js';
import { outputs, results } from '../src/results.js';
import { snippetModule, snippetSources } from '../scripts/build-glsl.js';
import { webgl1, webgl2 } from './gl.js';

const names = Object.keys(snippets);

test('the generated module holds each snippet as dist/glsl/ ships it, and each file\'s text once', () => {
  expect({ ...snippets }).toEqual(snippetSources());
  // cellular-hash.glsl's permute is in 11 snippets; the module holds its line once.
  const module = snippetModule();
  const permute = 'float cellularPermute(float x)';
  expect(names.filter((name) => snippets[name].includes(permute)).length).toBeGreaterThan(5);
  expect(module.split(permute).length - 1).toBe(1);
});

describe.each(names)('%s', (name) => {
  const source = snippets[name];

  test('holds only ASCII characters (WebGL 1 refuses others, even in comments)', () => {
    // eslint-disable-next-line no-control-regex -- the ASCII range starts at a control character
    expect(source).toMatch(/^[\x00-\x7f]*$/);
  });

  test('holds no #version, precision or #include line', () => {
    expect(source).not.toMatch(/^\s*(#version|precision\s|#include)/m);
  });

  test('defines only CELLULAR_-prefixed macros and cellular-prefixed functions', () => {
    for (const [, macro] of source.matchAll(/^\s*#define\s+(\w+)/gm)) expect(macro).toMatch(/^CELLULAR_/);
    for (const [, fn] of source.matchAll(/^\s*(?:float|vec[234]|void|int|ivec[234]|uint|uvec[234]|mat[234])\s+(\w+)\s*\(/gm)) {
      expect(fn).toMatch(/^cellular/);
    }
    // Struct types, and functions that return one of them.
    for (const [, type] of source.matchAll(/^\s*struct\s+(\w+)/gm)) expect(type).toMatch(/^cellular/);
    for (const [, fn] of source.matchAll(/^\s*cellular\w+\s+(\w+)\s*\(/gm)) expect(fn).toMatch(/^cellular/);
  });

  // The integer-hash family needs uint arithmetic: GLSL ES 3.00, WebGL2 only.
  test.skipIf(Object.hasOwn(catalogue, name) && takesCells(name))('compiles as GLSL ES 1.00 in a WebGL1 context', () => {
    const gl = webgl1();
    const fragment = `precision highp float;\n${source}\nvoid main() { gl_FragColor = vec4(0.0); }\n`;
    const shader = gl.createShader(gl.FRAGMENT_SHADER);
    gl.shaderSource(shader, fragment);
    gl.compileShader(shader);
    const log = gl.getShaderInfoLog(shader);
    const ok = gl.getShaderParameter(shader, gl.COMPILE_STATUS);
    gl.deleteShader(shader);
    expect(ok, log).toBe(true);
  });
});

test('every snippet pasted twice into one WebGL2 shader compiles and links', () => {
  const gl = webgl2();
  // Each result reaches a float through the first output mapping its type has.
  const calls = Object.entries(catalogue).map(([name, { dimension, returns, role, parameter }]) => {
    const P = { 2: 'p', 3: 'vec3(p, 0.5)', 4: 'vec4(p, 0.5, 0.25)' }[dimension];
    // The short configurable overloads: (P, period), and smooth F1's (P, period, smoothness).
    const args = role === 'configurable' ? `${P}, vec${dimension}(7.0)${parameter ? ', 0.5' : ''}` : parameter ? `${P}, 0.5` : P;
    return `  sum += ${outputs[results[returns].outputs[0]].glslName}(${name}(${args}));`;
  });
  const fragment = [
    '#version 300 es',
    'precision highp float;',
    ...names.map((name) => snippets[name]),
    ...names.map((name) => snippets[name]),
    outputSource(Object.keys(results)),
    'out vec4 color;',
    'void main() {',
    '  vec2 p = gl_FragCoord.xy * 0.1;',
    '  float sum = 0.0;',
    ...calls,
    '  color = vec4(sum);',
    '}',
  ].join('\n');
  const program = createProgramFromSources(gl, { vertex: vertexSource, fragment, name: 'all snippets' });
  gl.deleteProgram(program);
  expect(gl.getError()).toBe(gl.NO_ERROR);
});
