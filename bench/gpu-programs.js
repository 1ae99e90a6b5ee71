// The fragment shaders the GPU bench times. Every one is the helpers' render.frag around a
// different CELLULAR_VALUE, so they differ in the noise function alone: the plain rows are
// exactly what createCellularRenderer draws, and the others change one thing each.
import { renderProgramSources, catalogue, outputs } from '../src/index.js';
import * as snippets from '../src/generated/glsl.js';
import { programTemplates } from '../src/generated/program.js';
import { HEADER, outputSource } from '../src/webgl/sources.js';
import { lygiaWorley } from './lygia.js';
import { fragmentOf } from './evaluations.js';
import { glslWorleyPeer, referenceFound, referencePeer, referencePeerWithRuntimeJitter } from './peers.js';

/** The four functions of the source document's table, each timed through every distance output. */
const FUNCTIONS = ['cellular2D', 'cellular2x2', 'cellular3D', 'cellular2x2x2'];
const DISTANCES = ['F1', 'F2', 'F2-F1', 'F1*F2'];

/** The output every comparison row uses: it needs both F1 and F2, so neither is dead code. */
export const COMPARED_OUTPUT = 'F2-F1';

/** render.frag around `source`, showing `value` (a GLSL expression of P and jitter). */
export function benchFragment({ source, is3D, value, defines = [] }) {
  return [
    HEADER + source,
    outputSource(['vec2']),
    ...defines,
    ...(is3D ? ['#define CELLULAR_3D'] : []),
    `#define CELLULAR_VALUE(P, jitter) ${value}`,
    programTemplates['render.frag'],
  ].join('\n');
}

const shown = (call) => `${outputs[COMPARED_OUTPUT].glslName}(${call})`;

const width = ({ block }) => block.to - block.from + 1;

/**
 * The source document's function a catalogue function varies: the one of the same dimension
 * and block size, or else of the same dimension and feature points (the brute forces); for a
 * dimension the source has none of (4D), the one of the same block size in the highest below.
 */
function comparedWith(name) {
  const info = catalogue[name];
  const same = FUNCTIONS.filter((f) => catalogue[f].dimension === info.dimension);
  const below = FUNCTIONS.filter((f) => catalogue[f].dimension < info.dimension && width(catalogue[f]) === width(info));
  return same.find((f) => width(catalogue[f]) === width(info)) ?? same.find((f) => catalogue[f].points === info.points) ?? below.at(-1);
}

/**
 * Every program of the bench: { id, label, is3D, jitter, reference, fragment }, where
 * `reference` is the id of the row it is compared with (null: none).
 */
export function benchPrograms() {
  const programs = [];
  const plainId = (variant) => `${variant} ${COMPARED_OUTPUT}`;
  for (const variant of FUNCTIONS) {
    const { dimension, defaultJitter } = catalogue[variant];
    const is3D = dimension === 3;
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
      fragment: benchFragment({ source: snippets[variant], is3D, value: shown(`${variant}(P, ${defaultJitter.toFixed(1)})`) }),
    });
  }
  // The catalogue's other F1/F2 functions, each next to the function it varies.
  for (const [variant, { dimension, defaultJitter, returns, role, block }] of Object.entries(catalogue)) {
    if (FUNCTIONS.includes(variant) || returns !== 'vec2' || role === 'configurable') continue;
    const searched = role === 'brute force' ? ` (${Array(dimension).fill(width({ block })).join('×')} brute force)` : '';
    programs.push({
      id: plainId(variant),
      label: `${variant}${searched}, ${COMPARED_OUTPUT}`,
      is3D: dimension === 3,
      jitter: defaultJitter,
      reference: plainId(comparedWith(variant)),
      fragment: renderProgramSources(variant, COMPARED_OUTPUT).fragment,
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

/** F1 + F2 of a vec2-returning call: both count, so neither is dead code. */
const summedCall = (call) => `dot(${call}, vec2(1.0))`;

/** The members of each feature function's result, every one summed so none is dead code. */
const RESULT_MEMBERS = { Cell: ['F', 'nearest', 'second', 'value'], Grad: ['F', 'gradF1', 'gradF2'] };

/**
 * GLSL that sums every output of feature function `name` (cellular2DCell and the like) into
 * one float, `benchSum(P)`: the ids, values and gradients count, not F alone.
 */
function featureSum(name) {
  const { dimension, returns } = catalogue[name];
  const point = dimension === 3 ? 'vec3(P, u_z)' : 'P';
  const kind = name.slice(-4);
  const value = returns === 'float' ? 'r' : RESULT_MEMBERS[kind].map((m) => `dot(r.${m}, vec${m === 'F' || m === 'value' ? 2 : dimension}(1.0))`).join(' + ');
  return `float benchSum(vec2 P) {\n  ${returns} r = ${name}(${point}, u_jitter);\n  return ${value};\n}\n`;
}

/** The feature functions timed beside their plain function in K mode (state each: issue 14's target is 0.6×). */
export const FEATURE_FUNCTIONS = ['cellular2DCell', 'cellular2DEdge', 'cellular2DGrad', 'cellular3DCell', 'cellular3DEdge', 'cellular3DGrad'];

/**
 * Every program of the K-evaluation bench, each summing `evaluations` calls per pixel: the
 * source document's four functions with runtime jitter and with their default jitter as a
 * literal, their counterparts in each peer (the reference code, as published and with its
 * jitter made a uniform, only where its folder exists), the Cell, Edge and Grad functions, and the constant shader. An entry of ours has
 * `peers`: { reference, 'reference, runtime jitter', lygia, glsl-worley, literal, plain } ids of the rows it is compared with.
 */
export function evaluationPrograms(evaluations) {
  const programs = [];
  const withReference = referenceFound();
  const none = { reference: null, 'reference, runtime jitter': null, lygia: null, 'glsl-worley': null, literal: null, plain: null };
  for (const variant of FUNCTIONS) {
    const { dimension, defaultJitter } = catalogue[variant];
    const is3D = dimension === 3;
    const point = is3D ? 'vec3(P, u_z)' : 'P';
    const peers = { ...none, 'glsl-worley': `glsl-worley ${variant}`, literal: `${variant} literal` };
    programs.push({
      id: variant,
      label: `${variant}, runtime jitter ${defaultJitter}`,
      is3D,
      jitter: defaultJitter,
      peers,
      fragment: fragmentOf({ source: snippets[variant], call: summedCall(`${variant}(${point}, u_jitter)`), evaluations }),
    });
    programs.push({
      id: peers.literal,
      label: `${variant}, jitter ${defaultJitter} as a literal`,
      is3D,
      jitter: defaultJitter,
      fragment: fragmentOf({ source: snippets[variant], call: summedCall(`${variant}(${point}, ${defaultJitter.toFixed(1)})`), evaluations }),
    });
    if (withReference) {
      const { source, name } = referencePeer(variant);
      peers.reference = `reference ${variant}`;
      programs.push({
        id: peers.reference,
        label: `reference ${name}(vec${dimension}) for ${variant}, jitter ${defaultJitter} as its #define`,
        is3D,
        jitter: defaultJitter,
        fragment: fragmentOf({ source, call: summedCall(`${name}(${point})`), evaluations }),
      });
      peers['reference, runtime jitter'] = `reference ${variant}, runtime jitter`;
      programs.push({
        id: peers['reference, runtime jitter'],
        label: `reference ${name}(vec${dimension}) for ${variant}, its #define made the runtime jitter ${defaultJitter}`,
        is3D,
        jitter: defaultJitter,
        fragment: fragmentOf({ source: referencePeerWithRuntimeJitter(variant).source, call: summedCall(`${name}(${point})`), evaluations }),
      });
    }
    programs.push({
      id: peers['glsl-worley'],
      label: `glsl-worley worley(vec${dimension}) for ${variant}, runtime jitter ${defaultJitter}`,
      is3D,
      jitter: defaultJitter,
      fragment: fragmentOf({ source: glslWorleyPeer(variant), call: summedCall(`worley(${point}, u_jitter, false)`), evaluations }),
    });
    // lygia has one 3×3 and one 3×3×3 search, the counterparts of cellular2D and cellular3D.
    if (variant === 'cellular2D' || variant === 'cellular3D') {
      peers.lygia = `lygia worley2 ${is3D ? '3D' : '2D'}`;
      programs.push({
        id: peers.lygia,
        label: `lygia worley2(vec${dimension}), jitter 1`,
        is3D,
        jitter: 1,
        fragment: fragmentOf({ source: lygiaWorley(), call: summedCall(`worley2(${point})`), evaluations }),
      });
    }
  }
  for (const name of FEATURE_FUNCTIONS) {
    const { dimension, defaultJitter } = catalogue[name];
    programs.push({
      id: name,
      label: `${name}, every output summed, runtime jitter ${defaultJitter}`,
      is3D: dimension === 3,
      jitter: defaultJitter,
      peers: { ...none, plain: `cellular${dimension}D` },
      fragment: fragmentOf({ source: snippets[name] + featureSum(name), call: 'benchSum(P)', evaluations }),
    });
  }
  programs.push({ id: 'constant', label: 'constant (the harness floor; M pixels/s)', is3D: false, jitter: 1, fragment: fragmentOf({ evaluations }) });
  return programs;
}
