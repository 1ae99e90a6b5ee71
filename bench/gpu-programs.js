// The fragment shaders the GPU bench times. Every one is the helpers' render.frag around a
// different CELLULAR_VALUE, so they differ in the noise function alone: the plain rows are
// exactly what createCellularRenderer draws, and the others change one thing each.
import { renderProgramSources, variants, outputs } from '../src/index.js';
import { cellular2DBruteForce, cellular3DBruteForce, programTemplates } from '../src/generated/glsl.js';
import { HEADER } from '../src/webgl/sources.js';
import { lygiaWorley } from './lygia.js';

/** The four functions of the source document's table, each timed through every distance output. */
const FUNCTIONS = ['cellular2D', 'cellular2x2', 'cellular3D', 'cellular2x2x2'];
const DISTANCES = ['F1', 'F2', 'F2-F1', 'F1*F2'];

/** The output every comparison row uses: it needs both F1 and F2, so neither is dead code. */
export const COMPARED_OUTPUT = 'F2-F1';

/** render.frag around `source`, showing `value` (a GLSL expression of P and jitter). */
export function benchFragment({ source, is3D, value, defines = [] }) {
  return [
    HEADER + source,
    programTemplates['outputs.glsl'],
    ...defines,
    ...(is3D ? ['#define CELLULAR_3D'] : []),
    `#define CELLULAR_VALUE(P, jitter) ${value}`,
    programTemplates['render.frag'],
  ].join('\n');
}

const shown = (call) => `${outputs[COMPARED_OUTPUT]}(${call})`;

/**
 * Every program of the bench: { id, label, is3D, jitter, reference, fragment }, where
 * `reference` is the id of the row it is compared with (null: none).
 */
export function benchPrograms() {
  const programs = [];
  const plainId = (variant) => `${variant} ${COMPARED_OUTPUT}`;
  for (const variant of FUNCTIONS) {
    const { is3D, defaultJitter } = variants[variant];
    for (const output of DISTANCES) {
      programs.push({
        id: `${variant} ${output}`,
        label: `${variant}, ${output}`,
        is3D,
        jitter: defaultJitter,
        reference: output === COMPARED_OUTPUT ? null : plainId(variant),
        fragment: renderProgramSources(variant, output).fragment,
      });
    }
    programs.push({
      id: `${variant} literal`,
      label: `${variant}, ${COMPARED_OUTPUT}, jitter ${defaultJitter} as a literal`,
      is3D,
      jitter: defaultJitter,
      reference: plainId(variant),
      fragment: benchFragment({ source: variants[variant].source, is3D, value: shown(`${variant}(P, ${defaultJitter.toFixed(1)})`) }),
    });
  }
  // The catalogue's other F1/F2 functions, each next to the function it varies.
  for (const [variant, { is3D, defaultJitter, returns }] of Object.entries(variants)) {
    if (FUNCTIONS.includes(variant) || returns !== 'vec2') continue;
    programs.push({
      id: plainId(variant),
      label: `${variant}, ${COMPARED_OUTPUT}`,
      is3D,
      jitter: defaultJitter,
      reference: plainId(variant.replace(/Exact|Int/g, '')),
      fragment: renderProgramSources(variant, COMPARED_OUTPUT).fragment,
    });
  }
  for (const [name, source, is3D, reference] of [
    ['cellular2DBruteForce', cellular2DBruteForce, false, 'cellular2D'],
    ['cellular3DBruteForce', cellular3DBruteForce, true, 'cellular3D'],
  ]) {
    programs.push({
      id: name,
      label: `${name} (5×${is3D ? '5×5' : '5'} brute force), ${COMPARED_OUTPUT}`,
      is3D,
      jitter: 1,
      reference: plainId(reference),
      fragment: benchFragment({ source, is3D, value: shown(`${name}(P, jitter)`) }),
    });
  }
  for (const [is3D, reference] of [[false, 'cellular2D'], [true, 'cellular3D']]) {
    programs.push({
      id: `lygia worley2 ${is3D ? '3D' : '2D'}`,
      label: `lygia worley2(vec${is3D ? 3 : 2}), ${COMPARED_OUTPUT}`,
      is3D,
      jitter: 1,
      reference: plainId(reference),
      fragment: benchFragment({ source: lygiaWorley(), is3D, value: shown('worley2(P)') }),
    });
  }
  programs.push({
    id: 'constant',
    label: 'constant (the harness floor)',
    is3D: false,
    jitter: 1,
    reference: null,
    fragment: benchFragment({ source: '', is3D: false, value: '0.5' }),
  });
  return programs;
}
