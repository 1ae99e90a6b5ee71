// A TypeScript user's file. It compiles only when the package's declarations are right:
// each @ts-expect-error line must be an error, so types that decay to `any` fail here.
import {
  cellular2D,
  createCellularRenderer,
  createCellularSampler,
  createFloatTarget,
  CellularError,
  outputs,
  catalogue,
  shadertoySource,
  type CellularOutput,
  type CellularRenderer,
  type CellularSampler,
  type CellularFunction,
  type FloatTarget,
} from 'webgl-cellular';
import { createCellularRenderer as createLeanRenderer, snippetsNeeded } from 'webgl-cellular/webgl';
import { cellular2D as cellular2DMin } from 'webgl-cellular/glsl-min';
import { cellular3D as cellular3DOnCpu, cellular2DInt as cellular2DIntOnCpu, cellularPeriodic2D as cellularPeriodic2DOnCpu, bruteForce } from 'webgl-cellular/cpu';

const snippet: string = cellular2D;
const smallest: string = cellular2DMin;
const image: string = shadertoySource({ variant: 'cellular3D', output: 'F1', ramp: 'grey', scale: 1 / 64, offset: [0, 0], jitter: 1, z: 0, contrast: 1, invert: false, width: 512, speed: 0.25 });
const fragment = `#version 300 es\nprecision highp float;\n${snippet}\nout vec4 color;\nvoid main() { color = vec4(cellular2D(gl_FragCoord.xy / 64.0).x); }`;

const names: CellularFunction[] = Object.keys(catalogue) as CellularFunction[];
const defaultJitter: number = catalogue.cellular2x2.defaultJitter;
const mapping: CellularOutput = 'F2-F1';
const glslName: string = outputs[mapping].glslName;

function draw(gl: WebGL2RenderingContext): Float32Array {
  const renderer: CellularRenderer = createCellularRenderer(gl, { variant: 'cellular3D', output: 'F1' });
  const target: FloatTarget = createFloatTarget(gl, 16, 16);
  renderer.render({ scale: 1 / 32, offset: [0, 0], jitter: 0.9, z: 1.5, target });
  const pixels: Float32Array = target.read();
  target.dispose();
  renderer.dispose();
  return pixels;
}

// The lean helpers take the snippets they draw.
function drawLean(gl: WebGL2RenderingContext): CellularRenderer {
  const needed: string[] = snippetsNeeded('cellular2D', { fractal: 'fbm' });
  return createLeanRenderer(gl, { variant: 'cellular2D', snippets: { cellular2D }, output: needed.length > 1 ? 'F1' : 'F2' });
}

function sample(gl: WebGL2RenderingContext): Float32Array {
  const sampler: CellularSampler = createCellularSampler(gl, { variant: 'cellular2x2' });
  return sampler.sample(new Float32Array([0.5, 0.5, 3, 4]), { jitter: 0.8 });
}

function misuse(gl: WebGL2RenderingContext) {
  // @ts-expect-error: not a variant
  createCellularRenderer(gl, { variant: 'cellular5D' });
  // @ts-expect-error: offset is a pair
  createCellularRenderer(gl).render({ offset: 3 });
  // @ts-expect-error: the CPU 3D function takes P as [x, y, z]
  cellular3DOnCpu([1, 2]);
  // @ts-expect-error: an integer cell and its fraction have one entry per axis
  cellular2DIntOnCpu({ cell: [1, 2], fraction: [0.5] });
  // @ts-expect-error: not a catalogue function
  bruteForce('cellular5D', [0.5, 0.5]);
  // @ts-expect-error: snippets are GLSL strings by name
  createLeanRenderer(gl, { variant: 'cellular2D', snippets: [cellular2D] });
  // @ts-expect-error: a period has one integer per axis, two to four
  createCellularRenderer(gl, { variant: 'cellular2D', configurable: true }).render({ period: [4, 4, 4, 4, 4] });
  // @ts-expect-error: the Shadertoy form takes a view, not a name
  shadertoySource('cellular2D');
  // @ts-expect-error: points are a Float32Array
  createCellularSampler(gl).sample([0.5, 0.5]);
}

const [f1, f2]: [number, number] = bruteForce('cellular2x2', [0.5, 0.5], 1);
const [g1]: [number, number] = cellular2DIntOnCpu({ cell: [7, -3], fraction: [0.25, 0.5] });
const error: Error = new CellularError('message');

export { fragment, smallest, image, names, defaultJitter, glslName, draw, sample, misuse, f1, f2, g1, error };

// The CPU's period is a tuple as well.
cellularPeriodic2DOnCpu([0.5, 0.5], 1, { period: [4, 4] });
// @ts-expect-error: one integer per axis, two to four
cellularPeriodic2DOnCpu([0.5, 0.5], 1, { period: [4, 4, 4, 4, 4] });

// WGSL strings and the WebGPU sampler.
import { wgsl, combineWgsl, fractalWgsl, cellular2D as cellular2DWgsl } from 'webgl-cellular/wgsl';
import { createCellularSampler as createWebGPUSampler } from 'webgl-cellular/webgpu';

const wgslModule: string = combineWgsl('cellular2D', 'cellular3DCell') + wgsl.cellular2x2 + cellular2DWgsl + fractalWgsl('cellularFbm', '');
async function sampleOnWebGPU(device: GPUDevice): Promise<Float32Array> {
  const sampler = await createWebGPUSampler(device, { variant: 'cellular2D', configurable: true, metric: 'manhattan' });
  // @ts-expect-error: points are a Float32Array
  await sampler.sample([0.5, 0.5]);
  return sampler.sample(new Float32Array([0.5, 0.5]), { jitter: 1, period: [4, 4], seed: 3 });
}
export { wgslModule, sampleOnWebGPU };
