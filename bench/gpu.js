// The GPU harness: M samples/s of full-screen draws of each bench program into one large
// RGBA32F target, timed on the host around a batch of draws that a 1-pixel readPixels
// closes, so the clock stops only when the GPU has finished every draw. In K-evaluation
// mode each fragment sums K calls into an RGBA8 target instead, and the rate is M
// evaluations/s: a function whose one sample per pixel is as fast as the pixel write (the
// constant shader) is measured there by its own cost.
import { createFloatTarget, createProgramFromSources } from '../src/index.js';
import { vertexSource } from '../src/webgl/sources.js';
import { benchPrograms, evaluationPrograms } from './gpu-programs.js';
import { summarise } from './stats.js';
import { CLOCKS, clockNamed } from './clocks.js';
import { REFERENCE_FOLDER, referenceFound } from './peers.js';

/** Noise units per pixel: cells 32 pixels wide, like a texture seen up close. */
const SCALE = 1 / 32;
const OFFSET = [0.37, 0.71];
const Z = 0.5;

/**
 * What the context runs on. headless-gl's JavaScript layer answers RENDERER with "ANGLE";
 * the native getParameter at the bottom of its prototype chain gives ANGLE's real string
 * (backend and device), as browsers do through WEBGL_debug_renderer_info.
 */
export function rendererInfo(gl) {
  let native = gl;
  for (let p = Object.getPrototypeOf(gl); p; p = Object.getPrototypeOf(p)) {
    if (Object.hasOwn(p, 'getParameter')) native = p;
  }
  const get = (name) => native.getParameter.call(gl, name);
  return { vendor: get(gl.VENDOR), renderer: get(gl.RENDERER), version: get(gl.VERSION) };
}

function prepare(gl, entry, target, vertexArray) {
  const { program, jitter } = entry;
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.viewport(0, 0, target.width, target.height);
  gl.useProgram(program);
  gl.uniform1f(gl.getUniformLocation(program, 'u_scale'), SCALE);
  gl.uniform2f(gl.getUniformLocation(program, 'u_offset'), OFFSET[0], OFFSET[1]);
  gl.uniform1f(gl.getUniformLocation(program, 'u_jitter'), jitter);
  gl.uniform1f(gl.getUniformLocation(program, 'u_z'), Z);
  gl.bindVertexArray(vertexArray);
}

/**
 * An RGBA8 target: a quarter of RGBA32F's bytes per pixel, to tell a GPU whose pixel output
 * limits the bench (the constant shader gets faster) from one whose shading does.
 */
export function createByteTarget(gl, size) {
  const texture = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, size, size);
  const framebuffer = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  return {
    width: size,
    height: size,
    framebuffer,
    pixel: new Uint8Array(4),
    type: gl.UNSIGNED_BYTE,
    dispose() {
      gl.deleteFramebuffer(framebuffer);
      gl.deleteTexture(texture);
    },
  };
}

function createTarget(gl, size, format) {
  if (format === 'rgba8') return createByteTarget(gl, size);
  if (format !== 'rgba32f') throw new Error(`the target format must be rgba32f or rgba8, got ${format}`);
  return { ...createFloatTarget(gl, size, size), pixel: new Float32Array(4), type: gl.FLOAT };
}

/** Seconds for `draws` full-screen draws, from an idle GPU to the last pixel written. */
function timeDraws(gl, draws, { pixel, type }, clock = CLOCKS.wall) {
  gl.readPixels(0, 0, 1, 1, gl.RGBA, type, pixel);
  const start = clock();
  for (let n = 0; n < draws; n++) gl.drawArrays(gl.TRIANGLES, 0, 3);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, type, pixel);
  const seconds = clock() - start;
  if (!Number.isFinite(pixel[0])) throw new Error(`the bench drew a non-finite value (${pixel[0]})`);
  return seconds;
}

/** The least K of the K-evaluation mode: fewer, and the pixel write still weighs on the cheap functions. */
export const LEAST_EVALUATIONS = 16;

/**
 * Times every bench program. Each is warmed up, then given as many draws per timing as
 * fill `seconds`; the repeats are interleaved (every program once, then again), starting
 * one program later each round, so drift in the machine's speed lands on all of them.
 * With `evaluations` (K, at least LEAST_EVALUATIONS), the K-evaluation programs into an
 * RGBA8 target, rated in M evaluations/s (the constant shader, which evaluates nothing, in
 * M pixels/s); without, the one-sample programs, in M samples/s.
 * @param {WebGL2RenderingContext} gl
 * `clock` names the clock of bench/clocks.js that times the draws (cpu: software renderers only).
 * @param {{ size: number, repeats: number, seconds: number, format?: 'rgba32f' | 'rgba8', evaluations?: number, clock?: 'wall' | 'cpu', log?: (line: string) => void }} options
 */
export function benchGPU(gl, { size, repeats, seconds, format = 'rgba32f', evaluations, clock = 'wall', log = () => {} }) {
  const readClock = clockNamed(clock);
  const perPixel = evaluations !== undefined;
  if (perPixel && !(Number.isInteger(evaluations) && evaluations >= LEAST_EVALUATIONS)) {
    throw new Error(`the evaluations per pixel must be an integer of at least ${LEAST_EVALUATIONS}, got ${evaluations}`);
  }
  // The sum is one byte: a float target would only add to the write K mode keeps small.
  if (perPixel) format = 'rgba8';
  const target = createTarget(gl, size, format);
  const vertexArray = gl.createVertexArray();
  const programs = perPixel ? evaluationPrograms(evaluations) : benchPrograms();
  const entries = programs.map((entry) => ({
    ...entry,
    program: createProgramFromSources(gl, { vertex: vertexSource, fragment: entry.fragment, name: entry.id }),
    samples: [],
  }));
  try {
    for (const entry of entries) {
      prepare(gl, entry, target, vertexArray);
      timeDraws(gl, 2, target); // compiles and warms up
      entry.draws = Math.min(2000, Math.max(3, Math.ceil(seconds / timeDraws(gl, 1, target, readClock))));
    }
    for (let round = 0; round < repeats; round++) {
      for (let n = 0; n < entries.length; n++) {
        const entry = entries[(n + round) % entries.length];
        prepare(gl, entry, target, vertexArray);
        const perDraw = entry.id === 'constant' || !perPixel ? size * size : size * size * evaluations;
        entry.samples.push((perDraw * entry.draws) / timeDraws(gl, entry.draws, target, readClock) / 1e6);
      }
      log(`GPU round ${round + 1}/${repeats} done`);
    }
    const error = gl.getError();
    if (error !== gl.NO_ERROR) throw new Error(`the GPU bench ended with GL error 0x${error.toString(16)}`);
  } finally {
    gl.bindVertexArray(null);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.deleteVertexArray(vertexArray);
    for (const { program } of entries) gl.deleteProgram(program);
    target.dispose();
  }
  const rows = entries.map(({ id, label, reference, peers, draws, samples }) => ({ id, label, reference, peers, draws, samples, ...summarise(samples) }));
  const run = { mode: perPixel ? 'evaluations' : 'one-sample', size, format, repeats, clock, scale: SCALE, renderer: rendererInfo(gl), rows };
  // readsOnce: the K form reads the pixel and the uniforms before its loop (bench/evaluations.js); runs without it read them in the loop.
  return perPixel ? { ...run, evaluations, readsOnce: true, referenceCode: { folder: REFERENCE_FOLDER, found: referenceFound() } } : run;
}
