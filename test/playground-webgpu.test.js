// The playground's backend switch (playground/webgpu-backend.js), built with Vite and driven
// in Chromium: with WebGPU (SwiftShader) the switch offers it, and the WebGPU picture of A
// equals the WebGL2 canvas's (tiled, fractal and coloured views too); the snippet panel then holds WGSL that compiles; a view WebGPU
// cannot draw keeps the WebGL2 picture and says why. Without an adapter, no switch.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { build } from 'vite';
import { afterAll, beforeAll, expect, test } from 'vitest';
import { ARGS, canvasPixels, CHROMIUM, drawn, maxDifference } from './playground-page.js';
import { serveStatic } from './static-server.js';
import { WEBGPU_ARGS } from './webgpu-page.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
// A WebGPU canvas needs the compositor on ANGLE's SwiftShader too (see test/webgpu-renderer.test.js).
const GPU_ARGS = [...ARGS, ...WEBGPU_ARGS, '--use-angle=swiftshader'];
const outDir = mkdtempSync(join(tmpdir(), 'webgl-cellular-playground-webgpu-'));
let site;
let browsers = [];

beforeAll(async () => {
  await build({ configFile: join(root, 'playground', 'vite.config.js'), logLevel: 'warn', build: { outDir } });
  site = await serveStatic(outDir, '/site/');
}, 180_000);

afterAll(async () => {
  await Promise.all(browsers.map((browser) => browser.close()));
  await site?.close();
  rmSync(outDir, { recursive: true, force: true });
});

async function open(args, hash) {
  const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args });
  browsers.push(browser);
  const page = await browser.newPage({ viewport: { width: 320, height: 200 }, deviceScaleFactor: 1 });
  const errors = [];
  page.on('console', (message) => message.type() === 'error' && errors.push(message.text()));
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(`${site.url.replace('localhost', '127.0.0.1')}${hash}`);
  await drawn(page);
  return { page, errors };
}

/** Chooses `value` in the backend switch, once it is offered. */
async function choose(page, value) {
  await page.waitForFunction(() => !document.querySelector('#backend').closest('label').hidden, null, { timeout: 30_000 });
  await page.selectOption('#backend', value);
}

const webgpuDrawn = (page) => page.waitForFunction(() => document.querySelector('#view-webgpu').dataset.drawn === location.hash, null, { timeout: 30_000 });
const webgpuPixels = (page) =>
  page.evaluate(async () => {
    const { width, height, data } = await window.cellularPlayground.backend.backend().read();
    return { width, height, data: Array.from(data) };
  });

test.each([
  ['cellular2D F2-F1, magma', '#variant=cellular2D&output=F2-F1&ramp=magma&contrast=1.4&invert=1'],
  ['cellular3D F1, grey, z 0.3', '#variant=cellular3D&z=0.3&cell=40&x=12.5'],
  ['cellularPeriodic2D, Manhattan, tiled', '#variant=cellular2D&configurable=1&metric=manhattan&periodX=5&periodY=3&seed=4'],
  ['cellular3D ridged F2-F1, 5 octaves, inferno', '#variant=cellular3D&output=F2-F1&fractal=ridged&octaves=5&ramp=inferno'],
  ['cellularPeriodic2D, Minkowski p 1.5, tiled', '#variant=cellular2D&configurable=1&metric=minkowski&minkowski=1.5&periodX=6&periodY=4&seed=2'],
  ['cellular2DSmooth, smoothness 0.3, viridis', '#variant=cellular2DSmooth&output=value&smoothness=0.3&ramp=viridis'],
  ['cellular4D F1 at z 0.5, w -1.25, viridis', '#variant=cellular4D&output=F1&cell=40&x=2&y=-1&z=0.5&w=-1.25&ramp=viridis'],
  ['cellular2DInt F2-F1, seed -2^31', '#variant=cellular2DInt&output=F2-F1&intSeed=-2147483648'],
  ['cellular3DInt F1, seed 123456789, fbm', '#variant=cellular3DInt&intSeed=123456789&fractal=fbm&octaves=3'],
  ['cellular4D ridged F2-F1, 3 octaves, w 2.5', '#variant=cellular4D&output=F2-F1&fractal=ridged&octaves=3&w=2.5'],
  ['cellularPeriodic4D, Manhattan, tiled in w', '#variant=cellular4D&configurable=1&metric=manhattan&periodX=4&periodY=3&periodZ=5&periodW=2&seed=3&z=0.5&w=2.75'],
])('WebGPU draws the picture the WebGL2 canvas shows: %s', async (name, hash) => {
  const { page, errors } = await open(GPU_ARGS, hash);
  const gl = await canvasPixels(page);
  await choose(page, 'webgpu');
  await webgpuDrawn(page);
  expect(await page.locator('#view-webgpu').isVisible()).toBe(true);
  const gpu = await webgpuPixels(page);
  const picture = { width: gpu.width, height: gpu.height, data: new Uint8Array(gpu.data) };
  expect([picture.width, picture.height]).toEqual([gl.width, gl.height]);
  const max = maxDifference(gl, picture);
  console.log(`playground ${name}: WebGPU against WebGL2, ${gl.width}×${gl.height} pixels, max difference ${max}/255`);
  expect(max).toBeLessThanOrEqual(1);
  expect(errors).toEqual([]);
});

test('with WebGPU chosen, the snippet panel shows WGSL that compiles', async () => {
  const { page, errors } = await open(GPU_ARGS, '#variant=cellular3D&output=F2-F1&ramp=viridis');
  await choose(page, 'webgpu');
  await webgpuDrawn(page);
  await page.click('#open-snippet');
  await page.waitForFunction(() => document.querySelector('#snippet-code').textContent.includes('@fragment'), null, { timeout: 10_000 });
  const { note, formHidden, messages } = await page.evaluate(async () => {
    const code = document.querySelector('#snippet-code').textContent;
    const { device } = window.cellularPlayground.backend.backend();
    const info = await device.createShaderModule({ code }).getCompilationInfo();
    return { note: document.querySelector('#snippet-note').textContent, formHidden: document.querySelector('#snippet-form').hidden, messages: info.messages.filter((m) => m.type === 'error').map((m) => m.message) };
  });
  expect(messages).toEqual([]);
  expect(note).toMatch(/^WGSL module of this picture of A on a 320×200 pixel target/);
  expect(formHidden).toBe(true);
  await page.selectOption('#backend', 'webgl2');
  await page.waitForFunction(() => document.querySelector('#snippet-code').textContent.startsWith('#version 300 es'), null, { timeout: 10_000 });
  expect(await page.locator('#view-webgpu').isVisible()).toBe(false);
  expect(errors).toEqual([]);
});

test('a view WebGPU cannot draw keeps the WebGL2 picture and says why', async () => {
  const { page } = await open(GPU_ARGS, '#variant=cellular2D&warp=0.3');
  await choose(page, 'webgpu');
  await page.waitForFunction(() => document.querySelector('#notice-text').textContent.includes('warp'), null, { timeout: 10_000 });
  expect(await page.locator('#notice-text').textContent()).toMatch(/WebGPU draws no domain warp: the WebGL2 picture is shown/);
  expect(await page.locator('#view-webgpu').isVisible()).toBe(false);
});

test('without a WebGPU adapter there is no switch, and WebGL2 draws', async () => {
  const { page, errors } = await open(ARGS, '');
  await page.waitForTimeout(1000); // the adapter request has had time to come back empty
  const { options, hidden } = await page.evaluate(() => ({
    options: [...document.querySelector('#backend').options].map((option) => option.value),
    hidden: document.querySelector('#backend').closest('label').hidden,
  }));
  expect(options).toEqual(['webgl2']);
  expect(hidden).toBe(true);
  expect(errors).toEqual([]);
});
