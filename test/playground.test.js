// The built playground in Debian's Chromium (SwiftShader WebGL2): it loads cleanly, its
// pixels equal the CPU reference through the same view and colours, its controls, URL,
// snippet, PNG export and context-loss recovery work. Also takes the README's screenshot.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import * as cpu from '../src/cpu/index.js';
import { catalogue } from '../src/index.js';
import { drawable } from '../playground/settings.js';
import { vertexSource } from '../src/webgl/sources.js';
import { settingsFromHash } from '../playground/settings.js';
import { featureParams, featuresOf } from '../playground/features.js';
import { viewTransform } from '../playground/view.js';
import { colorBytes } from './color-reference.js';
import { serveStatic } from './static-server.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const CHROMIUM = '/usr/bin/chromium';
const ARGS = ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'];
const TOLERANCE = 2; // of 255
const f32 = Math.fround;
// The CPU side of the output mappings these tests show.
const OUTPUTS = { F1: ([f1]) => f1, 'F2-F1': ([f1, f2]) => f32(f2 - f1) };

let site;
let browser;

beforeAll(async () => {
  await build({ configFile: join(root, 'playground', 'vite.config.js'), logLevel: 'warn' });
  site = await serveStatic(join(root, 'dist', 'playground'), '/some/folder/');
  // launch() gives Chromium a fresh, temporary user-data-dir of its own, removed on close.
  browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: ARGS });
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

/** A fresh browser context and page at the playground with `hash`, once its picture is drawn. */
async function open(hash = '', { width = 640, height = 360, deviceScaleFactor = 1 } = {}) {
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor });
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(site.url).origin });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (message) => message.type() === 'error' && errors.push(message.text()));
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(site.url + hash);
  await drawn(page);
  return { page, errors, close: () => context.close() };
}

/** Waits until the canvas shows what the URL hash says. */
const drawn = (page) => page.waitForFunction(() => document.querySelector('#view').dataset.drawn === location.hash, null, { timeout: 20_000 });

/** The canvas's pixels, bottom row first, as the page's own WebGL2 context reads them. */
async function canvasPixels(page) {
  const { width, height, base64 } = await page.evaluate(() => {
    const gl = document.querySelector('#view').getContext('webgl2');
    const { drawingBufferWidth: width, drawingBufferHeight: height } = gl;
    const pixels = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    let text = '';
    for (let n = 0; n < pixels.length; n += 0x8000) text += String.fromCharCode(...pixels.subarray(n, n + 0x8000));
    return { width, height, base64: btoa(text) };
  });
  return { width, height, data: new Uint8Array(Buffer.from(base64, 'base64')) };
}

/** The largest difference of two pictures' RGB, over the pixels where `from` maps b's (i, j) onto a's. */
function maxDifference(a, b, shift = [0, 0]) {
  let max = 0;
  for (let j = Math.max(0, shift[1]); j < Math.min(b.height, a.height + shift[1]); j++) {
    for (let i = Math.max(0, shift[0]); i < Math.min(b.width, a.width + shift[0]); i++) {
      const pb = 4 * (j * b.width + i);
      const pa = 4 * ((j - shift[1]) * a.width + (i - shift[0]));
      for (let c = 0; c < 3; c++) max = Math.max(max, Math.abs(a.data[pa + c] - b.data[pb + c]));
    }
  }
  return max;
}

/** The CPU value the playground shows at `point`: the function (or its configurable form), or a fractal sum of it. */
function valueAt(settings, point) {
  const { configurable, metric, fractal } = featuresOf(settings);
  const { period, seed, octaves, lacunarity, gain } = featureParams(settings);
  const F = configurable
    ? (p) => cpu[catalogue[settings.variant].configurable](p, settings.jitter, { period, seed, metric })
    : (p) => cpu[settings.variant](p, settings.jitter);
  const value = (p) => OUTPUTS[settings.output](F(p));
  if (!fractal) return value(point);
  return (fractal === 'fbm' ? cpu.cellularFbm : cpu.cellularRidged)(value, point, { octaves, lacunarity, gain });
}

/** Compares a grid of the canvas's pixels with the CPU reference; returns [points, max difference]. */
async function compareWithCPU(page, picture) {
  const { settings } = settingsFromHash(await page.evaluate(() => location.hash));
  const ratio = await page.evaluate((resolution) => devicePixelRatio * resolution, settings.resolution);
  const { scale, offset } = viewTransform(settings, picture.width, picture.height, ratio);
  const at = (pixel, k) => f32(f32((pixel + 0.5) * f32(scale)) + f32(offset[k]));
  let points = 0;
  let max = 0;
  for (let j = 1; j < picture.height; j += 7) {
    for (let i = 2; i < picture.width; i += 5) {
      const xy = [at(i, 0), at(j, 1)];
      const expected = colorBytes(valueAt(settings, [...xy, ...(catalogue[settings.variant].dimension === 3 ? [f32(settings.z)] : [])]), settings);
      const n = 4 * (j * picture.width + i);
      for (let c = 0; c < 3; c++) max = Math.max(max, Math.abs(picture.data[n + c] - expected[c]));
      points++;
    }
  }
  return [points, max];
}

test('loads with no console error, on a WebGL2 renderer, sized in device pixels', async () => {
  const { page, errors, close } = await open('', { width: 400, height: 250, deviceScaleFactor: 2 });
  const found = await page.evaluate(() => ({
    webgl2: document.querySelector('#view').getContext('webgl2') instanceof WebGL2RenderingContext,
    readouts: document.querySelector('#readouts').textContent,
    size: [document.querySelector('#view').width, document.querySelector('#view').height],
  }));
  expect(found.webgl2, `playground readouts:\n${found.readouts}`).toBe(true);
  expect(found.readouts).toMatch(/^WebGL2 · \S/);
  expect(found.readouts).toMatch(/M samples\/s \((GPU timer query|wall clock: no EXT_disjoint_timer_query_webgl2 here)\)/);
  expect(found.size).toEqual([800, 500]);
  expect(errors).toEqual([]);
  await close();
});

test('the throughput readout, after the first draws (SwiftShader compiles a shader on its first draw)', async () => {
  const { page, errors, close } = await open();
  for (const variant of drawable) {
    for (const jitter of [0.7, 0.8, 0.9, 1]) {
      await page.evaluate((hash) => (location.hash = hash), `#variant=${variant}&jitter=${jitter}&z=0.5`);
      await drawn(page);
    }
    const readout = (await page.locator('#readouts').textContent()).split('\n').at(-1);
    expect(Number(/→ ([\d.]+) M samples\/s/.exec(readout)[1]), `throughput readout, ${variant} on a 640×360 canvas: ${readout}`).toBeGreaterThan(0);
  }
  expect(errors).toEqual([]);
  await close();
}, 60_000);

test('without WebGL2, the page says so instead of showing a blank canvas', async () => {
  const context = await browser.newContext({ viewport: { width: 480, height: 300 } });
  // A browser that offers no WebGL2: getContext('webgl2') gives null, as the standard says.
  await context.addInitScript(() => {
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
      return type === 'webgl2' ? null : getContext.call(this, type, ...rest);
    };
  });
  const page = await context.newPage();
  await page.goto(site.url);
  await page.waitForFunction(() => document.documentElement.dataset.state === 'no-webgl2');
  expect(await page.getByRole('alert').textContent()).toMatch(/needs WebGL2/);
  expect(await page.getByRole('alert').isVisible()).toBe(true);
  await context.close();
});

describe.each([
  ['#variant=cellular2D&output=F1&jitter=1&cell=40&x=12.5&y=-3.25&ramp=viridis&contrast=1.4&invert=0', { deviceScaleFactor: 2, width: 320, height: 200 }],
  ['#variant=cellular3D&output=F2-F1&jitter=0.9&cell=56&x=-100&y=40&z=2.75&ramp=magma&contrast=2&invert=1&resolution=0.5', {}],
  ['#variant=cellular2D&output=F2-F1&cell=40&x=3&y=-2&ramp=inferno&configurable=1&metric=manhattan&periodX=5&periodY=3&seed=4&fractal=ridged&octaves=3&lacunarity=2&gain=0.6', {}],
  ['#variant=cellular3D&output=F1&cell=48&z=0.75&ramp=plasma&configurable=1&metric=chebyshev&periodX=4&periodY=6&periodZ=2&seed=11', {}],
])('the picture of %s', (hash, screen) => {
  test('equals the CPU reference through the same mapping and ramp', async () => {
    const { page, errors, close } = await open(hash, screen);
    const picture = await canvasPixels(page);
    const [points, max] = await compareWithCPU(page, picture);
    const summary = `${hash.split('&')[0]}: ${picture.width}×${picture.height} canvas, ${points} pixels against the CPU, max difference ${max}/255`;
    expect(points, summary).toBeGreaterThan(500);
    expect(max, summary).toBeLessThanOrEqual(TOLERANCE);
    expect(errors).toEqual([]);
    await close();
  }, 30_000);
});

test('a control changes the picture and the hash, and that URL reproduces the picture', async () => {
  const { page, errors, close } = await open('#ramp=viridis&cell=32');
  const before = await canvasPixels(page);
  await page.getByRole('combobox', { name: 'ramp', exact: true }).selectOption('inferno');
  await page.waitForFunction(() => location.hash.includes('ramp=inferno'));
  await drawn(page);
  const after = await canvasPixels(page);
  expect(maxDifference(before, after)).toBeGreaterThan(64);

  const again = await open(new URL(page.url()).hash);
  const reloaded = await canvasPixels(again.page);
  expect(maxDifference(after, reloaded), "ramp control: the reloaded URL's picture against the live one, max difference /255").toBe(0);
  expect([...errors, ...again.errors]).toEqual([]);
  await again.close();
  await close();
}, 30_000);

test('a setting that is a uniform reuses the program; one that changes the GLSL builds a new one', async () => {
  const context = await browser.newContext({ viewport: { width: 640, height: 360 } });
  await context.addInitScript(() => {
    const createProgram = WebGL2RenderingContext.prototype.createProgram;
    window.programsBuilt = 0;
    WebGL2RenderingContext.prototype.createProgram = function () {
      window.programsBuilt++;
      return createProgram.call(this);
    };
  });
  const page = await context.newPage();
  await page.goto(`${site.url}#ramp=viridis`);
  await drawn(page);
  const built = () => page.evaluate(() => window.programsBuilt);
  expect(await built()).toBe(1);
  for (const [name, value] of [['jitter', '0.5'], ['contrast', '2'], ['cell size (CSS px)', '90']]) {
    const field = page.getByRole('textbox', { name, exact: true });
    await field.fill(value);
    await field.press('Enter');
  }
  await page.getByRole('checkbox', { name: 'invert' }).check();
  await page.waitForFunction(() => location.hash.includes('invert=1'));
  await drawn(page);
  expect(await built()).toBe(1);
  await page.getByRole('combobox', { name: 'output', exact: true }).selectOption('F2');
  await page.waitForFunction(() => location.hash.includes('output=F2&'));
  await drawn(page);
  expect(await built()).toBe(2);
  await context.close();
}, 30_000);

test('dragging pans the picture under the pointer, the wheel zooms', async () => {
  const { page, close } = await open('#cell=50');
  const before = await canvasPixels(page);
  await page.mouse.move(100, 150); // left of the control panel
  await page.mouse.down();
  await page.mouse.move(160, 120, { steps: 3 });
  await page.mouse.up();
  // 60 px right and 30 px up the screen: the centre moves 60/50 left and 30/50 down in noise units.
  await page.waitForFunction(() => {
    const hash = new URLSearchParams(location.hash.slice(1));
    return Math.abs(Number(hash.get('x')) + 1.2) < 1e-9 && Math.abs(Number(hash.get('y')) + 0.6) < 1e-9;
  });
  await drawn(page);
  const after = await canvasPixels(page);
  // GL rows count upwards too, so the picture moves by (+60, +30) canvas pixels.
  const max = maxDifference(before, after, [60, 30]);
  expect(max, `drag by (60, 30) px: the moved picture differs from the shifted old one by at most ${max}/255`).toBeLessThanOrEqual(TOLERANCE);

  // A wheel turn towards the user zooms in, about the pointer.
  await page.mouse.wheel(0, -200);
  await page.waitForFunction((cell) => Math.abs(new URLSearchParams(location.hash.slice(1)).get('cell') - cell) < 1e-9, 50 * Math.exp(0.3), { timeout: 10_000 });
  await close();
}, 30_000);

test('pinching with two fingers zooms about their midpoint', async () => {
  const context = await browser.newContext({ viewport: { width: 480, height: 300 }, hasTouch: true });
  const page = await context.newPage();
  await page.goto(`${site.url}#cell=40`);
  await drawn(page);
  // Real touch input through the DevTools protocol: Chromium turns it into pointer events.
  const cdp = await context.newCDPSession(page);
  const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map(([x, y], id) => ({ x, y, id })) });
  await touch('touchStart', [[100, 150], [160, 150]]);
  for (let step = 1; step <= 4; step++) await touch('touchMove', [[100 - 10 * step, 150], [160 + 10 * step, 150]]);
  await touch('touchEnd', []);
  // Spread from 60 to 140 px about (130, 150), 110 px left of the centre: the noise there stays there.
  const expected = (40 * 140) / 60;
  await page.waitForFunction((cell) => Math.abs(new URLSearchParams(location.hash.slice(1)).get('cell') - cell) < 1e-9, expected, { timeout: 10_000 });
  const { settings } = settingsFromHash(await page.evaluate(() => location.hash));
  expect(settings.x - 110 / settings.cell).toBeCloseTo(-110 / 40, 9);
  expect(settings.y).toBe(0);
  await context.close();
});

test('the copied snippet compiles and draws the same picture in a fresh WebGL2 context', async () => {
  const { page, errors, close } = await open('#variant=cellular2x2x2&output=F1&z=0.6&ramp=plasma&cell=36&contrast=1.2');
  await page.getByRole('button', { name: 'GLSL snippet' }).click();
  await page.locator('#snippet-code').filter({ hasText: 'void main' }).waitFor();
  await page.locator('#snippet-copy').click();
  await expect.poll(() => page.locator('#snippet-copy').textContent()).toBe('Copied');
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  expect(copied).toBe(await page.locator('#snippet-code').textContent());
  expect(copied).toMatch(/^#version 300 es\n/);

  const picture = await canvasPixels(page);
  const base64 = await page.evaluate(
    ({ vertex, fragment, width, height }) => {
      const gl = Object.assign(document.createElement('canvas'), { width, height }).getContext('webgl2');
      const program = gl.createProgram();
      for (const [type, source] of [[gl.VERTEX_SHADER, vertex], [gl.FRAGMENT_SHADER, fragment]]) {
        const shader = gl.createShader(type);
        gl.shaderSource(shader, source);
        gl.compileShader(shader);
        if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(shader));
        gl.attachShader(program, shader);
      }
      gl.linkProgram(program);
      if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
      gl.useProgram(program);
      gl.bindVertexArray(gl.createVertexArray());
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      const pixels = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      let text = '';
      for (let n = 0; n < pixels.length; n += 0x8000) text += String.fromCharCode(...pixels.subarray(n, n + 0x8000));
      return btoa(text);
    },
    { vertex: vertexSource, fragment: copied, width: picture.width, height: picture.height },
  );
  const snippetPicture = { ...picture, data: new Uint8Array(Buffer.from(base64, 'base64')) };
  const max = maxDifference(picture, snippetPicture);
  expect(max, `snippet in a fresh context: ${picture.width * picture.height} pixels, max difference from the playground ${max}/255`).toBeLessThanOrEqual(TOLERANCE);
  expect(errors).toEqual([]);
  await close();
}, 30_000);

describe('PNG export', () => {
  const exportAt = async (page, size) => {
    const gui = page.locator('.lil-gui');
    if (size) {
      for (const [key, value] of Object.entries(size)) {
        const input = gui.getByRole('textbox', { name: `PNG ${key} (px)`, exact: true });
        await input.fill(String(value));
        await input.press('Enter');
      }
    } else {
      await gui.getByRole('button', { name: 'use canvas size' }).click();
    }
    const [download] = await Promise.all([page.waitForEvent('download'), gui.getByRole('button', { name: 'export PNG' }).click()]);
    return PNG.sync.read(readFileSync(await download.path()));
  };

  test('gives a valid PNG of the chosen size, and at canvas size the canvas picture', async () => {
    const { page, errors, close } = await open('#variant=cellular2D&ramp=grey&cell=30');
    const chosen = await exportAt(page, { width: 300, height: 120 });
    expect([chosen.width, chosen.height]).toEqual([300, 120]);

    const picture = await canvasPixels(page);
    const png = await exportAt(page, null);
    expect([png.width, png.height]).toEqual([picture.width, picture.height]);
    // PNG rows run top down, GL rows bottom up.
    const flipped = { ...picture, data: new Uint8Array(png.data.length) };
    for (let row = 0; row < png.height; row++) flipped.data.set(png.data.subarray(row * png.width * 4, (row + 1) * png.width * 4), (png.height - 1 - row) * png.width * 4);
    const max = maxDifference(picture, flipped);
    expect(max, `PNG export at canvas size ${png.width}×${png.height}: max difference from the canvas ${max}/255`).toBeLessThanOrEqual(1); // the float read-back is rounded to bytes here, not by the GPU
    expect(errors).toEqual([]);
    await close();
  }, 30_000);
});

test('after a forced context loss and restore, the picture is back and correct', async () => {
  const { page, close } = await open('#variant=cellular3D&output=F1&z=0.3&ramp=viridis&cell=44');
  const before = await canvasPixels(page);
  await page.evaluate(() => {
    window.loseContext = document.querySelector('#view').getContext('webgl2').getExtension('WEBGL_lose_context');
    window.loseContext.loseContext();
  });
  await page.waitForFunction(() => document.documentElement.dataset.state === 'lost');
  expect(await page.locator('#message').isVisible()).toBe(true);
  await page.evaluate(() => window.loseContext.restoreContext());
  await page.waitForFunction(() => document.documentElement.dataset.state === 'ready');
  await drawn(page);
  const after = await canvasPixels(page);
  const [points, max] = await compareWithCPU(page, after);
  expect(maxDifference(before, after), 'after context restore: max difference from before, /255').toBe(0);
  expect(max, `after context restore: ${points} pixels against the CPU, max difference ${max}/255`).toBeLessThanOrEqual(TOLERANCE);
  expect(await page.locator('#message').isVisible()).toBe(false);
  await close();
}, 30_000);

test('takes the README screenshot', async () => {
  const { page, close } = await open('#variant=cellular3D&output=F2-F1&jitter=1&cell=72&x=3.2&y=1.7&z=0.8&ramp=magma&contrast=1.3', { width: 1100, height: 640 });
  await page.getByRole('button', { name: 'GLSL snippet' }).click();
  await page.locator('#snippet-code').filter({ hasText: 'void main' }).waitFor();
  const png = await page.screenshot();
  expect(PNG.sync.read(png).width).toBe(1100);
  mkdirSync(join(root, 'test', 'output'), { recursive: true });
  writeFileSync(join(root, 'test', 'output', 'playground.png'), png);
  // `npm run screenshot:playground` refreshes the committed copy the README shows.
  if (process.env.CELLULAR_SCREENSHOTS === '1') writeFileSync(join(root, 'bench', 'images', 'playground.png'), png);
  await close();
}, 30_000);
