// Fragment shaders that evaluate a function many times per pixel and sum the results into
// one byte, so the noise, not the pixel write, sets the time: the K-evaluation form of the
// GPU bench (npm run bench -- --evaluations K) and of npm run bench:exactness.
import { catalogue } from '../src/catalogue.js';
import { HEADER } from '../src/webgl/sources.js';
import { glslFloat, results } from '../src/results.js';

/** The GLSL call of catalogue function `name` at P (a vec2 named P), as one float: F1 + F2 (+ F3), or every float of a struct result (with `callSource(name)`), as a user reads them all (F1 alone would let the compiler drop F2's work). */
export function callOf(name) {
  const { dimension, returns, role, parameter } = catalogue[name];
  const point = { 2: 'P', 3: 'vec3(P, u_z)', 4: 'vec4(P, u_z, 0.5 * u_z)' }[dimension];
  // Smooth F1 at smoothness 0.5: the cost does not depend on it.
  const extra = (role === 'configurable' ? `vec${dimension}(289.0), 0.0, ` : '') + (parameter ? '0.5, ' : '');
  const call = `${name}(${point}, ${extra}u_jitter)`;
  if (returns === 'vec3') return `dot(${call}, vec3(1.0))`;
  return returns === 'vec2' ? `dot(${call}, vec2(1.0))` : returns === 'float' ? call : `cellularBenchSum(${call})`;
}

/**
 * GLSL that `callOf(name)` needs beside the function's own source: for a struct result, the
 * sum of every float in it (ids, points and gradients count, not F alone); else nothing.
 */
export function callSource(name) {
  const { returns } = catalogue[name];
  if (returns === 'float' || returns === 'vec2' || returns === 'vec3') return '';
  return `float cellularBenchSum(${returns} r) {\n  return ${results[returns].floats.map((f) => glslFloat(returns, f)).join(' + ')};\n}\n`;
}

// The uniforms' per-pixel copies that the K form's calls read (fragmentOf says why).
const PIXEL_COPIES = { u_jitter: 'pixelJitter', u_z: 'pixelZ' };
const readPixelCopies = (text) => text.replace(/\bu_(jitter|z)\b/g, (name) => PIXEL_COPIES[name]);

/**
 * A fragment shader that sums `evaluations` values of `call` (a float expression of the vec2
 * P, u_jitter and u_z) per pixel, each at a point far from the others; with no call, the
 * constant shader, which evaluates nothing and measures the harness.
 */
export function fragmentOf({ source = '', call = null, evaluations, defines = [] }) {
  const head = defines.map((line) => `${line}\n`).join('');
  // The uniforms come first, so a source may define helpers that read them.
  const uniforms = 'uniform float u_jitter;\nuniform float u_z;\n';
  const frame = (declarations, text, body) =>
    `${HEADER}${head}${declarations}${text}\nout vec4 color;\nvoid main() {\n  float sum = 0.0;\n${body}  color = vec4(fract(sum), 0.0, 0.0, 1.0);\n}\n`;
  if (!call) return frame(uniforms, source, '  sum = gl_FragCoord.x * 1e-3;\n');
  // One evaluation is one call with no loop around it: the code npm run bench:instructions counts.
  if (evaluations === 1) return frame(uniforms, source, `  vec2 P = gl_FragCoord.xy * (1.0 / 32.0);\n  sum += ${call};\n`);
  // Inside a loop, llvmpipe loads a uniform again on every pass, and so gl_FragCoord, which
  // ANGLE computes from a uniform of its own; a one-call shader does that once. So the pixel
  // is read before the loop, and the loop reads copies of the uniforms made once per pixel,
  // behind a test (x < 0.0, never true) that the compiler cannot fold back into the uniform.
  const copies = Object.entries(PIXEL_COPIES).map(([uniform, copy]) => `  ${copy} = gl_FragCoord.x < 0.0 ? 0.0 : ${uniform};\n`).join('');
  const loop = `  vec2 pixel = gl_FragCoord.xy * (1.0 / 32.0);\n  for (int k = 0; k < ${evaluations}; k++) {\n    vec2 P = pixel + vec2(float(k) * 37.31, float(k) * 23.17);\n    sum += ${readPixelCopies(call)};\n  }\n`;
  return frame(`${uniforms}float ${Object.values(PIXEL_COPIES).join(', ')};\n`, readPixelCopies(source), copies + loop);
}
