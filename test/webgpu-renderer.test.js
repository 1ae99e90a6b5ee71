// The WebGPU renderer and compute bake (webgl-cellular/webgpu) in Chromium's WebGPU on
// SwiftShader: every picture read back as floats and compared with the CPU reference at
// the same pixel centres, max |Δ| printed per case; the bake against the render, texel for
// texel; the canvas in 8 bits; bad input refused before any GPU call. No adapter fails.
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { catalogue, outputsOf } from '../src/index.js';
import { outputValue } from '../src/results.js';
import { rampColor, tone } from '../src/color.js';
import { chromium } from 'playwright-core';
import { wgsl } from '../src/generated/wgsl.js';
import { ARGS, CHROMIUM } from './playground-page.js';
import { serveStatic } from './static-server.js';
import { openWebGPUPage, WEBGPU_ARGS } from './webgpu-page.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const SIZE = 64;
// A power-of-two scale keeps every pixel centre exact in float32, fused multiply-add or not.
const VIEW = { scale: 1 / 16, offset: [3, -2], z: 0.25, w: -1.625 };
const TOLERANCE = 1e-5;

let session;
beforeAll(async () => {
  session = await openWebGPUPage();
}, 120_000);
afterAll(async () => session?.close());

/** The CPU's value of `variant` through `output` at pixel (i, j), counted from the lower left. */
function expected(variant, output, i, j, { scale, offset, z, w }, jitter) {
  const x = Math.fround(Math.fround((i + 0.5) * scale) + offset[0]);
  const y = Math.fround(Math.fround((j + 0.5) * scale) + offset[1]);
  return outputValue(output, cpu[variant]([x, y, z, w].slice(0, catalogue[variant].dimension), jitter));
}

/**
 * Renders (or bakes) one picture in the page to a SIZE² float target and reads it back,
 * bottom row first: RGBA floats.
 */
async function drawInPage(how, options, params) {
  const base64 = await session.page.evaluate(
    async ({ how, options, params, size }) => {
      const gpu = window.cellularWebGPU;
      const { device } = window.cellularTest;
      const target = gpu.createFloatTarget(device, size, size);
      const helper = how === 'bake' ? await gpu.createCellularBake(device, options) : await gpu.createCellularRenderer(device, options);
      helper[how]({ ...params, target });
      const pixels = await target.read();
      helper.dispose();
      target.dispose();
      const view = new Uint8Array(pixels.buffer);
      let text = '';
      for (let n = 0; n < view.length; n += 0x8000) text += String.fromCharCode(...view.subarray(n, n + 0x8000));
      return btoa(text);
    },
    { how, options, params, size: SIZE },
  );
  const bytes = Buffer.from(base64, 'base64');
  return new Float32Array(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
}

/** The largest |GPU − CPU| of channel 0 over the picture, and the pixel count. */
function worstAgainstCpu(pixels, variant, output, jitter) {
  let max = 0;
  for (let j = 0; j < SIZE; j++) {
    for (let i = 0; i < SIZE; i++) max = Math.max(max, Math.abs(pixels[4 * (j * SIZE + i)] - expected(variant, output, i, j, VIEW, jitter)));
  }
  return max;
}

// Every function that has a WGSL twin, through each of its outputs.
const cases = Object.keys(wgsl)
  .filter((name) => name in catalogue && catalogue[name].role === 'noise')
  .flatMap((variant) => outputsOf(variant).map((output) => [variant, output]));

test('there are functions to draw', () => {
  expect(cases.length).toBeGreaterThanOrEqual(40);
});

describe.each(cases)('%s %s', (variant, output) => {
  test('the render pipeline and the compute bake draw what the CPU computes', async () => {
    const jitter = 0.7;
    const options = { variant, output };
    const rendered = await drawInPage('render', options, { ...VIEW, jitter });
    const baked = await drawInPage('bake', options, { ...VIEW, jitter });
    const worst = worstAgainstCpu(rendered, variant, output, jitter);
    let bakeVsRender = 0;
    for (let n = 0; n < rendered.length; n++) bakeVsRender = Math.max(bakeVsRender, Math.abs(baked[n] - rendered[n]));
    console.log(`WebGPU ${variant} ${output}: ${SIZE * SIZE} pixels, render max |Δ| against the CPU ${worst.toExponential(2)}, bake against render ${bakeVsRender}`);
    expect(worst).toBeLessThanOrEqual(TOLERANCE);
    expect(bakeVsRender).toBe(0);
    // The alpha channel is 1 and the grey's channels are equal: the whole picture is the value.
    for (let n = 0; n < rendered.length; n += 4) {
      if (rendered[n + 3] !== 1 || rendered[n + 1] !== rendered[n] || rendered[n + 2] !== rendered[n]) throw new Error(`texel ${n / 4} is not grey`);
    }
  });
});

// The configurable counterparts (period, seed, metric) and the fractal sums, against the CPU.
const FEATURES = [
  ['cellular2D', 'F1', { configurable: true, metric: 'manhattan' }, { period: [5, 3], seed: 4 }],
  ['cellular3D', 'F2-F1', { configurable: true, metric: 'chebyshev' }, { period: [4, 6, 2], seed: 11 }],
  ['cellular2D', 'F2-F1', { fractal: 'ridged' }, { octaves: 3, lacunarity: 2.5, gain: 0.6 }],
  ['cellular3DEdge', 'value', { fractal: 'fbm' }, { octaves: 5, lacunarity: 2, gain: 0.5 }],
  ['cellular2D', 'F1', { configurable: true, metric: 'euclidean', fractal: 'fbm' }, { period: [8, 8], seed: 2, octaves: 2 }],
  ['cellular2D', 'F1', { configurable: true, metric: 'minkowski', minkowski: 1.5 }, { period: [6, 4], seed: 3 }],
  ['cellular3D', 'F2-F1', { configurable: true, metric: 'minkowski', minkowski: 8 }, { period: [5, 3, 7], seed: 9 }],
  // The configurable cell, edge and gradient forms (edge and gradient: Euclidean only).
  ['cellular2DCell', 'cell value', { configurable: true, metric: 'manhattan' }, { period: [5, 3], seed: 4 }],
  ['cellular3DGrad', 'shaded', { configurable: true, metric: 'euclidean' }, { period: [4, 6, 2], seed: 11 }],
  ['cellular2DEdge', 'value', { configurable: true, metric: 'euclidean' }, { period: [6, 4], seed: 3 }],
  // The configurable smooth F1 and F3 (every metric) and n-sphere radius (Euclidean).
  ['cellular2DSmooth', 'value', { configurable: true, metric: 'manhattan' }, { period: [5, 3], seed: 4, smoothness: 0.5 }],
  ['cellular3DF3', 'F3', { configurable: true, metric: 'minkowski', minkowski: 1.2 }, { period: [4, 6, 2], seed: 11 }],
  ['cellular3DSphereRadius', 'value', { configurable: true, metric: 'euclidean' }, { period: [5, 3, 7], seed: 9 }],
  ['cellular2DSmooth', 'value', {}, { smoothness: 0.25 }],
  ['cellular3DSmooth', 'value', { fractal: 'fbm' }, { smoothness: 1, octaves: 2 }],
  // Any int32 seed of the integer-hash functions (their WGSL Seeded forms), and 4D at other w.
  ['cellular2DInt', 'F1', {}, { seed: -123456789 }],
  ['cellular2x2Int', 'F2', {}, { seed: 2 ** 31 - 1 }],
  ['cellular2x2ExactInt', 'F2-F1', {}, { seed: -(2 ** 31) }],
  ['cellular3DInt', 'F1', {}, { seed: 7 }],
  ['cellular2x2x2Int', 'F2', {}, { seed: -1 }],
  ['cellular2x2x2ExactInt', 'F1', {}, { seed: 1013904223 }],
  ['cellular2DInt', 'F2', { fractal: 'fbm' }, { seed: 99, octaves: 3 }],
  ['cellular4D', 'F2-F1', {}, { w: 41.5, z: -7.75 }],
  ['cellular4D', 'F1', {}, { w: 1e4 + 0.5 }],
  ['cellular4D', 'F2-F1', { fractal: 'ridged' }, { w: 0.75, octaves: 3, lacunarity: 2.5, gain: 0.6 }],
  ['cellular4D', 'F1', { fractal: 'fbm' }, { w: -3.5, octaves: 4 }],
  // cellular4D's configurable form: the w period reaches the shader (the CPU tiles w by it).
  ['cellular4D', 'F1', { configurable: true, metric: 'manhattan' }, { period: [4, 3, 5, 2], seed: 6, w: 0.25 }],
  ['cellular4D', 'F2-F1', { configurable: true, metric: 'minkowski', minkowski: 1.5 }, { period: [3, 3, 3, 3], seed: 2, w: 2.75 }],
];

/** The CPU's value of one FEATURES case at pixel (i, j). */
function expectedWithFeatures(variant, output, features, parameters, i, j, jitter) {
  const x = Math.fround(Math.fround((i + 0.5) * VIEW.scale) + VIEW.offset[0]);
  const y = Math.fround(Math.fround((j + 0.5) * VIEW.scale) + VIEW.offset[1]);
  const { z = VIEW.z, w = VIEW.w } = parameters;
  const point = [x, y, z, w].slice(0, catalogue[variant].dimension);
  const drawn = features.configurable ? catalogue[variant].configurable : variant;
  const exponent = features.minkowski === undefined ? {} : { minkowski: features.minkowski };
  const smooth = parameters.smoothness === undefined ? undefined : { smoothness: parameters.smoothness };
  const seeded = parameters.seed === undefined ? undefined : { seed: parameters.seed };
  const options = features.configurable ? { period: parameters.period, seed: parameters.seed, metric: features.metric, ...exponent, ...smooth } : (smooth ?? seeded);
  const basis = (p) => outputValue(output, options ? cpu[drawn](p, jitter, options) : cpu[drawn](p, jitter));
  if (!features.fractal) return basis(point);
  const sum = features.fractal === 'fbm' ? cpu.cellularFbm : cpu.cellularRidged;
  return sum(basis, point, { octaves: parameters.octaves ?? 4, lacunarity: parameters.lacunarity ?? 2, gain: parameters.gain ?? 0.5 });
}

test.each(FEATURES)('%s %s with %o and %o draws what the CPU computes', async (variant, output, features, parameters) => {
  const jitter = 0.9;
  const options = { variant, output, ...features };
  const rendered = await drawInPage('render', options, { ...VIEW, jitter, ...parameters });
  const baked = await drawInPage('bake', options, { ...VIEW, jitter, ...parameters });
  let worst = 0;
  let bakeVsRender = 0;
  for (let j = 0; j < SIZE; j++) {
    for (let i = 0; i < SIZE; i++) {
      const n = 4 * (j * SIZE + i);
      worst = Math.max(worst, Math.abs(rendered[n] - expectedWithFeatures(variant, output, features, parameters, i, j, jitter)));
      bakeVsRender = Math.max(bakeVsRender, Math.abs(baked[n] - rendered[n]));
    }
  }
  console.log(`WebGPU ${variant} ${output} ${JSON.stringify(features)} ${JSON.stringify(parameters)}: ${SIZE * SIZE} pixels, max |Δ| against the CPU ${worst.toExponential(2)}, bake against render ${bakeVsRender}`);
  expect(worst).toBeLessThanOrEqual(TOLERANCE);
  expect(bakeVsRender).toBe(0);
});

test('a colour ramp draws ramp(tone(value)), with contrast and invert', async () => {
  const variant = 'cellular2D';
  const params = { ...VIEW, jitter: 1, contrast: 1.5, invert: true };
  const options = { variant, output: 'F2-F1', ramp: 'magma' };
  const rendered = await drawInPage('render', options, params);
  const baked = await drawInPage('bake', options, params);
  let max = 0;
  let bakeVsRender = 0;
  for (let j = 0; j < SIZE; j++) {
    for (let i = 0; i < SIZE; i++) {
      const color = rampColor('magma', tone(expected(variant, 'F2-F1', i, j, VIEW, 1), 1.5, true));
      for (let c = 0; c < 3; c++) {
        const n = 4 * (j * SIZE + i) + c;
        max = Math.max(max, Math.abs(rendered[n] - color[c]));
        bakeVsRender = Math.max(bakeVsRender, Math.abs(baked[n] - rendered[n]));
      }
    }
  }
  console.log(`WebGPU cellular2D F2-F1 magma: render max |Δ| against the CPU colour ${max.toExponential(2)}, bake against render ${bakeVsRender}`);
  expect(max).toBeLessThanOrEqual(TOLERANCE);
  expect(bakeVsRender).toBe(0);
});

// viewWgsl: the stand-alone module of a view (the playground's snippet) draws what the renderer draws, w and int32 seeds
// included, bit for bit (grey: through a colour ramp the constant view differs by up to 5.96e-8, seen on cellular2D viridis).
test.each([
  [{ variant: 'cellular4D', output: 'F2-F1', ramp: null }, { w: 3.375, z: -0.5 }],
  [{ variant: 'cellular4D', output: 'F1', ramp: null, fractal: 'ridged' }, { w: 1.25, octaves: 3 }],
  [{ variant: 'cellular2x2ExactInt', output: 'F1', ramp: null }, { seed: -(2 ** 31) }],
  [{ variant: 'cellular3DInt', output: 'F2', ramp: null, fractal: 'fbm' }, { seed: 2 ** 31 - 1, octaves: 2 }],
])('the stand-alone WGSL of %o with %o draws what the renderer draws', async (options, parameters) => {
  const params = { ...VIEW, jitter: 0.8, contrast: 1, invert: false, ...parameters };
  const rendered = await drawInPage('render', options, params);
  const base64 = await session.page.evaluate(
    async ({ options, params, size }) => {
      const gpu = window.cellularWebGPU;
      const { device } = window.cellularTest;
      const code = gpu.viewWgsl({ ...options, ...params }, size);
      const module = device.createShaderModule({ code });
      const errors = (await module.getCompilationInfo()).messages.filter((m) => m.type === 'error');
      if (errors.length) throw new Error(errors.map((m) => m.message).join('; '));
      const pipeline = await device.createRenderPipelineAsync({
        layout: 'auto',
        vertex: { module, entryPoint: 'cellularVertex' },
        fragment: { module, entryPoint: 'cellularFragment', targets: [{ format: 'rgba32float' }] },
      });
      const target = gpu.createFloatTarget(device, size, size);
      const encoder = device.createCommandEncoder();
      const pass = encoder.beginRenderPass({ colorAttachments: [{ view: target.texture.createView(), loadOp: 'clear', storeOp: 'store' }] });
      pass.setPipeline(pipeline);
      pass.draw(3);
      pass.end();
      device.queue.submit([encoder.finish()]);
      const pixels = new Uint8Array((await target.read()).buffer);
      target.dispose();
      let text = '';
      for (let n = 0; n < pixels.length; n += 0x8000) text += String.fromCharCode(...pixels.subarray(n, n + 0x8000));
      return btoa(text);
    },
    { options, params, size: SIZE },
  );
  const bytes = Buffer.from(base64, 'base64');
  const alone = new Float32Array(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
  let max = 0;
  for (let n = 0; n < rendered.length; n++) max = Math.max(max, Math.abs(alone[n] - rendered[n]));
  console.log(`WebGPU viewWgsl ${JSON.stringify(options)} ${JSON.stringify(parameters)}: ${SIZE * SIZE} pixels, max |Δ| against the renderer ${max}`);
  expect(max).toBe(0);
});

// Headless Chromium destroys the GPUDevice as soon as a WebGPU canvas is configured unless its
// compositor runs on ANGLE's SwiftShader too: this test's browser gets that flag as well.
const CANVAS_ARGS = [...ARGS, ...WEBGPU_ARGS, '--use-angle=swiftshader'];

test('drawing to a canvas shows the value as grey, in 8 bits', async () => {
  const server = await serveStatic(root, '/');
  const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: CANVAS_ARGS });
  const page = await browser.newPage();
  await page.goto(`${server.url.replace('localhost', '127.0.0.1')}test/webgpu-page.html`);
  await page.waitForFunction(() => window.cellularWebGPU, null, { timeout: 30_000 });
  const { width, height, bytes } = await page.evaluate(async ({ view }) => {
    const gpu = window.cellularWebGPU;
    const adapter = await navigator.gpu?.requestAdapter();
    if (!adapter) throw new Error('Chromium offers no WebGPU adapter with the canvas flags');
    const device = await adapter.requestDevice();
    const canvas = Object.assign(document.createElement('canvas'), { width: 96, height: 48 });
    document.body.append(canvas);
    const context = canvas.getContext('webgpu');
    const format = navigator.gpu.getPreferredCanvasFormat();
    context.configure({ device, format, usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC, alphaMode: 'opaque' });
    const renderer = await gpu.createCellularRenderer(device, { variant: 'cellular3D', output: 'F1' });
    renderer.render({ ...view, target: context });
    // Read the canvas's texture back in the same task, before it is presented.
    const texture = context.getCurrentTexture();
    const rowBytes = 256 * Math.ceil((canvas.width * 4) / 256);
    const buffer = device.createBuffer({ size: rowBytes * canvas.height, usage: GPUBufferUsage.COPY_DST | GPUBufferUsage.MAP_READ });
    const encoder = device.createCommandEncoder();
    encoder.copyTextureToBuffer({ texture }, { buffer, bytesPerRow: rowBytes }, [canvas.width, canvas.height]);
    device.queue.submit([encoder.finish()]);
    await buffer.mapAsync(GPUMapMode.READ);
    const data = new Uint8Array(buffer.getMappedRange());
    const bgra = format === 'bgra8unorm';
    const rows = [];
    for (let row = canvas.height - 1; row >= 0; row--) {
      for (let i = 0; i < canvas.width; i++) {
        const n = row * rowBytes + 4 * i;
        rows.push(bgra ? data[n + 2] : data[n], data[n + 1], bgra ? data[n] : data[n + 2]);
      }
    }
    renderer.dispose();
    return { width: canvas.width, height: canvas.height, bytes: rows };
  }, { view: VIEW });
  await browser.close();
  await server.close();
  let max = 0;
  for (let j = 0; j < height; j++) {
    for (let i = 0; i < width; i++) {
      const want = Math.min(1, expected('cellular3D', 'F1', i, j, VIEW, 1)) * 255;
      for (let c = 0; c < 3; c++) max = Math.max(max, Math.abs(bytes[3 * (j * width + i) + c] - want));
    }
  }
  console.log(`WebGPU canvas cellular3D F1: ${width}×${height} pixels, max difference ${max.toFixed(3)}/255`);
  expect(max).toBeLessThanOrEqual(0.51);
});

test('bad input is a CellularError before any GPU call', async () => {
  const messages = await session.page.evaluate(async () => {
    const gpu = window.cellularWebGPU;
    const { device } = window.cellularTest;
    // A device whose every method would fail the test: the checks must come first.
    const untouchable = new Proxy(device, {
      get(target, key) {
        const value = Reflect.get(target, key, target);
        return typeof value === 'function' ? () => { throw new Error(`GPU call ${String(key)} before the check`); } : value;
      },
    });
    const attempt = async (make) => {
      try {
        await make();
        return 'no error';
      } catch (error) {
        return `${error.name}: ${error.message}`;
      }
    };
    const renderer = await gpu.createCellularRenderer(device, { variant: 'cellular2D' });
    const seeded = await gpu.createCellularBake(device, { variant: 'cellular3DInt' });
    const target = gpu.createFloatTarget(device, 4, 4);
    const out = {
      notDevice: await attempt(() => gpu.createCellularRenderer({}, {})),
      variant: await attempt(() => gpu.createCellularRenderer(untouchable, { variant: 'cellular9D' })),
      output: await attempt(() => gpu.createCellularBake(untouchable, { variant: 'cellular2D', output: 'value' })),
      option: await attempt(() => gpu.createCellularRenderer(untouchable, { variant: 'cellular2D', colour: 'red' })),
      ramp: await attempt(() => gpu.createCellularBake(untouchable, { ramp: 'rainbow' })),
      jitter: await attempt(() => renderer.render({ jitter: 2, target })),
      scale: await attempt(() => renderer.render({ scale: 0, target })),
      noTarget: await attempt(() => renderer.render({})),
      period: await attempt(() => renderer.render({ period: [4, 4], target })),
      metric: await attempt(() => gpu.createCellularRenderer(untouchable, { variant: 'cellular2D', metric: 'manhattan' })),
      format: await attempt(() => renderer.render({ target: device.createTexture({ size: [4, 4], format: 'r8unorm', usage: GPUTextureUsage.RENDER_ATTACHMENT }) })),
      // What WebGL2 honours either works here or is refused by name, never ignored.
      snippets: await attempt(() => gpu.createCellularRenderer(untouchable, { variant: 'cellular2D', snippets: {} })),
      bakeSnippets: await attempt(() => gpu.createCellularBake(untouchable, { variant: 'cellular2D', snippets: {} })),
      intSeed: await attempt(() => seeded.bake({ seed: 2 ** 31, target })),
      floatSeed: await attempt(() => seeded.bake({ seed: 1.5, target })),
      plainSeed: await attempt(() => renderer.render({ seed: 3, target })),
      w: await attempt(() => renderer.render({ w: Infinity, target })),
    };
    renderer.dispose();
    seeded.dispose();
    out.disposed = await attempt(() => renderer.render({ target }));
    target.dispose();
    return out;
  });
  expect(messages.notDevice).toMatch(/CellularError: .*expected a GPUDevice/);
  expect(messages.variant).toMatch(/CellularError: .*unknown variant "cellular9D"/);
  expect(messages.output).toMatch(/CellularError: .*output "value" cannot show cellular2D/);
  expect(messages.option).toMatch(/CellularError: .*unknown option "colour"/);
  expect(messages.ramp).toMatch(/CellularError: .*unknown ramp "rainbow"/);
  expect(messages.jitter).toMatch(/CellularError: .*jitter must be in \[0, 1\], got 2/);
  expect(messages.scale).toMatch(/CellularError: .*scale must be greater than 0/);
  expect(messages.noTarget).toMatch(/CellularError: .*render\(\) needs a target/);
  expect(messages.period).toMatch(/CellularError: .*unknown option "period"/);
  expect(messages.metric).toMatch(/CellularError: .*metric "manhattan" needs configurable: true/);
  expect(messages.format).toMatch(/CellularError: .*this renderer draws to rgba32float, .*not r8unorm/);
  expect(messages.disposed).toMatch(/CellularError: .*disposed/);
  expect(messages.snippets).toMatch(/CellularError: .*unknown option "snippets" for createCellularRenderer; allowed: variant, .*formats/);
  expect(messages.bakeSnippets).toMatch(/CellularError: .*unknown option "snippets" for createCellularBake; allowed: variant/);
  expect(messages.intSeed).toMatch(/CellularError: .*seed must be an integer in \[-2147483648, 2147483647\], got 2147483648/);
  expect(messages.floatSeed).toMatch(/CellularError: .*seed must be an integer in \[-2147483648, 2147483647\], got 1.5/);
  expect(messages.plainSeed).toMatch(/CellularError: .*unknown option "seed" for render; allowed: scale, offset, jitter, z, w, contrast, invert, target$/);
  expect(messages.w).toMatch(/CellularError: .*w must be a finite number, got Infinity/);
});

test('a view program that fails leaves nothing behind: WGSL errors show their lines, a bad pipeline frees the buffer', async () => {
  const out = await session.page.evaluate(`(async () => {
    const { buildViewProgram } = await import('/src/webgpu/view-program.js');
    const { device } = window.cellularTest;
    const buffers = [];
    // The device as the builder sees it, recording the buffers it makes and whether they are destroyed.
    const watched = new Proxy(device, {
      get(target, key) {
        const value = Reflect.get(target, key, target);
        if (key !== 'createBuffer') return typeof value === 'function' ? value.bind(target) : value;
        return (descriptor) => {
          const buffer = target.createBuffer(descriptor);
          const entry = { destroyed: false };
          buffers.push(entry);
          const destroy = buffer.destroy.bind(buffer);
          buffer.destroy = () => { entry.destroyed = true; destroy(); };
          return buffer;
        };
      },
    });
    const attempt = async (program, build) => {
      try { await buildViewProgram(watched, program, 'the test pipeline', build); return 'no error'; } catch (error) { return error.name + ': ' + error.message; }
    };
    const broken = await attempt({ name: 'broken', code: 'fn f() -> f32 {\\n  return undefinedThing;\\n}' }, async () => null);
    const afterBroken = buffers.length;
    const noEntry = await attempt({ name: 'no entry point', code: '@compute @workgroup_size(1) fn main() {}' }, (module) =>
      device.createComputePipelineAsync({ layout: 'auto', compute: { module, entryPoint: 'missing' } }));
    return { broken, afterBroken, noEntry, buffers };
  })()`);
  expect(out.broken).toMatch(/CellularError: .*the WGSL of "broken" failed to compile/);
  expect(out.broken).toMatch(/> 2 \| {3}return undefinedThing;/);
  expect(out.afterBroken).toBe(0); // a compile error comes before any buffer
  expect(out.noEntry).toMatch(/CellularError: .*the test pipeline of "no entry point"/);
  expect(out.buffers).toEqual([{ destroyed: true }]);
});
