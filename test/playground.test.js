// The built playground in Debian's Chromium (SwiftShader WebGL2): its pictures (A, A | B,
// A − B, warped, normalised) equal the CPU reference through the same view and colours; its
// readouts time a known draw as it is, and its histogram counts what the CPU counts; export
// leaves the page free and writes the picture and the values; the URL, the controls, keys,
// help, snippet, layouts at phone and laptop size, context loss. Takes the README's screenshots.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import { build } from 'vite';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { outputsOf } from '../src/index.js';
import { vertexSource } from '../src/webgl/sources.js';
import { analysisSize, differences, histogram, BINS } from '../playground/analysis.js';
import { STRIP_MS } from '../playground/export-job.js';
import { octavesDrawn } from '../playground/features.js';
import { settingsFromHash } from '../playground/hash.js';
import { drawable } from '../playground/settings.js';
import { shortcuts } from '../playground/shortcuts.js';
import { CELL_STEP, centreStep, tidy } from '../playground/view.js';
import { tone } from './color-reference.js';
import { analysed, ARGS, canvasPixels, CHROMIUM, compareGrid, drawn, maxDifference, noiseValue, pageState, pixelPoint, TIMER_QUERY_ARGS, viewColor } from './playground-page.js';
import { serveStatic } from './static-server.js';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const output = join(root, 'test', 'output');
const TOLERANCE = 2; // of 255
const f32 = Math.fround;

let site;
let browser;

beforeAll(async () => {
  await build({ configFile: join(root, 'playground', 'vite.config.js'), logLevel: 'warn' });
  site = await serveStatic(join(root, 'dist', 'playground'), '/some/folder/');
  // launch() gives Chromium a fresh, temporary user-data-dir of its own, removed on close.
  browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: ARGS });
  mkdirSync(output, { recursive: true });
}, 120_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
});

/** A fresh browser context and page at the playground with `hash`, once its picture is drawn. */
async function open(hash = '', { width = 640, height = 360, deviceScaleFactor = 1, init = null, on = browser, wait = true } = {}) {
  const context = await on.newContext({ viewport: { width, height }, deviceScaleFactor, acceptDownloads: true });
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(site.url).origin });
  if (init) await context.addInitScript(...[init].flat()); // a function, or [function, argument]
  const page = await context.newPage();
  const errors = [];
  page.on('console', (message) => message.type() === 'error' && errors.push(message.text()));
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(site.url + hash);
  if (wait) await drawn(page);
  return { page, errors, context, close: () => context.close() };
}

/** Sets the hash as a user typing it would, and waits for its picture. */
async function go(page, hash) {
  await page.evaluate((h) => (location.hash = h), hash);
  await drawn(page);
}

const readout = (page) => page.locator('#readouts-text').textContent();
const hashOf = async (page) => new URLSearchParams((await page.evaluate(() => location.hash)).slice(1));

/** Compares the page's flat picture with the CPU; returns a summary and the two figures. */
async function compareWithCPU(page, where) {
  const picture = await canvasPixels(page);
  const state = await pageState(page);
  const [points, max] = compareGrid(picture, viewColor(state, picture.width, picture.height), where);
  return { points, max, picture, state, summary: `${picture.width}×${picture.height} canvas, ${points} pixels against the CPU, max difference ${max}/255` };
}

test('loads with no console error, on a WebGL2 renderer, sized in device pixels, and says how it times', async () => {
  const { page, errors, close } = await open('', { width: 400, height: 250, deviceScaleFactor: 2 });
  const found = await page.evaluate(() => ({
    webgl2: document.querySelector('#view').getContext('webgl2') instanceof WebGL2RenderingContext,
    size: [document.querySelector('#view').width, document.querySelector('#view').height],
  }));
  const text = await readout(page);
  expect(found.webgl2, `playground readouts:\n${text}`).toBe(true);
  expect(text).toMatch(/^WebGL2 · \S/);
  // Debian's headless Chromium offers no timer query by default: the readout says so.
  expect(text).toMatch(/timer: wall clock, idle GPU to a 1-pixel readPixels \(no timer query here\); compiling not counted/);
  expect(found.size).toEqual([800, 500]);
  expect(errors).toEqual([]);
  await close();
}, 60_000);

describe('the draw-time readout', () => {
  // Every draw of the view's fields is made to take BUSY ms more on the CPU, where the wall
  // clock sees it: far above what the small view's draw itself takes here (a few ms).
  const BUSY = 400;
  const slowFieldDraws = (busy) => {
    const drawArrays = WebGL2RenderingContext.prototype.drawArrays;
    WebGL2RenderingContext.prototype.drawArrays = function (...args) {
      const [, , width, height] = this.getParameter(this.VIEWPORT);
      const view = this.getParameter(this.FRAMEBUFFER_BINDING) !== null && width === this.drawingBufferWidth && height === this.drawingBufferHeight;
      if (view) for (const end = performance.now() + busy; performance.now() < end; );
      return drawArrays.apply(this, args);
    };
  };

  test('times a known slow draw as it is, while playing, and the frame time with it', async () => {
    // Playing, the picture runs ahead of the hash (written at most every 100 ms): wait for timings, not for the hash.
    const { page, errors, close } = await open('#variant=cellular3D&play=1&speed=0.1', { width: 320, height: 200, init: [slowFieldDraws, BUSY], wait: false });
    await page.waitForFunction(() => window.cellularPlayground.timing?.count >= 3, null, { timeout: 60_000 });
    const text = await readout(page);
    const { times } = await page.evaluate(() => window.cellularPlayground.timing);
    expect(text, text).not.toMatch(/still/);
    const frame = Number(/frame ([\d.]+) ms/.exec(text)[1]);
    const draw = Number(/draw ([\d.]+) ms \(median of/.exec(text)[1]);
    // The median includes the known BUSY ms of each draw and little else (not two draws, not a compile).
    expect(draw, text).toBeGreaterThanOrEqual(BUSY);
    expect(draw, text).toBeLessThan(2 * BUSY);
    expect(Math.min(...times), text).toBeGreaterThanOrEqual(BUSY);
    // A frame holds one such draw: the frame time is at least as long, however slow.
    expect(frame, text).toBeGreaterThanOrEqual(BUSY);
    console.log(`draws made ${BUSY} ms slower, playing: the readout says draw ${draw} ms, frame ${frame} ms (samples ${times.map((t) => t.toFixed(0)).join(', ')} ms)`);
    expect(errors).toEqual([]);
    await close();
  }, 120_000);

  test("a new program's first, compiling draw goes to a 1×1 target, before any draw that is timed", async () => {
    const record = () => {
      window.created = [];
      window.draws = [];
      const { createProgram, useProgram, drawArrays } = WebGL2RenderingContext.prototype;
      WebGL2RenderingContext.prototype.createProgram = function () {
        const program = createProgram.call(this);
        window.created.push(program);
        return program;
      };
      WebGL2RenderingContext.prototype.useProgram = function (program) {
        this.current = program;
        return useProgram.call(this, program);
      };
      WebGL2RenderingContext.prototype.drawArrays = function (...args) {
        const [, , width, height] = this.getParameter(this.VIEWPORT);
        window.draws.push({ program: this.current, size: `${width}×${height}` });
        return drawArrays.apply(this, args);
      };
    };
    const { page, close } = await open('#variant=cellular2D', { init: record });
    await page.evaluate(() => (window.created = []));
    await go(page, '#variant=cellular2DGrad&output=F1');
    // The one program built for the new function is its field program.
    const sizes = await page.evaluate(() => {
      if (window.created.length !== 1) return [`${window.created.length} programs built`];
      return window.draws.filter(({ program }) => program === window.created[0]).map(({ size }) => size);
    });
    expect(sizes[0], `draws of the new field program: ${sizes.join(', ')}`).toBe('1×1');
    expect(sizes.slice(1)).toContain('640×360');
    await close();
  }, 60_000);

  test('with EXT_disjoint_timer_query_webgl2 (Chromium with --use-gl=angle --use-angle=swiftshader), the GPU times it', async () => {
    const timed = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: [...ARGS, ...TIMER_QUERY_ARGS] });
    try {
      const { page, errors, close } = await open('#variant=cellular3D', { on: timed });
      await page.waitForFunction(() => window.cellularPlayground.timing?.count >= 3, null, { timeout: 60_000 });
      const text = await readout(page);
      expect(text).toMatch(/timer: EXT_disjoint_timer_query_webgl2 \(GPU time\); compiling not counted/);
      const { median, samples } = await page.evaluate(() => window.cellularPlayground.timing);
      expect(samples).toBe(640 * 360);
      expect(median).toBeGreaterThan(0);
      console.log(`cellular3D at 640×360 on ${text.split('\n')[0]}: GPU timer query ${median.toFixed(2)} ms → ${(samples / median / 1e3).toFixed(1)} M samples/s`);
      expect(errors).toEqual([]);
      await close();
    } finally {
      await timed.close();
    }
  }, 90_000);

  test('the throughput of each function, as the readout gives it (printed)', async () => {
    const { page, errors, close } = await open('#cell=32');
    const rows = [];
    for (const variant of drawable) {
      await go(page, `#variant=${variant}&output=${outputsOf(variant)[0]}&cell=32&z=0.5`);
      await page.waitForFunction((hash) => location.hash === hash && window.cellularPlayground.timing?.count >= 3, await page.evaluate(() => location.hash), { timeout: 60_000 });
      const { median, samples, count } = await page.evaluate(() => window.cellularPlayground.timing);
      expect(median).toBeGreaterThan(0);
      rows.push(`${variant.padEnd(24)} ${median.toFixed(2).padStart(8)} ms ${(samples / median / 1e3).toFixed(1).padStart(7)} M samples/s (median of ${count})`);
    }
    console.log(`Readout throughput, 640×360 canvas, cells 32 px (${(await readout(page)).split('\n')[0]}; wall clock):\n${rows.join('\n')}`);
    expect(errors).toEqual([]);
    await close();
  }, 300_000);
});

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
  expect(await page.getByRole('alert').filter({ hasText: 'WebGL2' }).textContent()).toMatch(/needs WebGL2/);
  await context.close();
}, 30_000);

describe.each([
  ['#variant=cellular2D&output=F1&jitter=1&cell=40&x=12.5&y=-3.25&ramp=viridis&contrast=1.4&invert=0', { deviceScaleFactor: 2, width: 320, height: 200 }],
  ['#variant=cellular3D&output=F2-F1&jitter=0.9&cell=56&x=-100&y=40&z=2.75&ramp=magma&contrast=2&invert=1&resolution=0.5', {}],
  ['#variant=cellular2D&output=F2-F1&cell=40&x=3&y=-2&ramp=inferno&configurable=1&metric=manhattan&periodX=5&periodY=3&seed=4&fractal=ridged&octaves=3&lacunarity=2&gain=0.6', {}],
  ['#variant=cellular3D&output=F1&cell=48&z=0.75&ramp=plasma&configurable=1&metric=chebyshev&periodX=4&periodY=6&periodZ=2&seed=11', {}],
  // Twelve octaves asked at 24 px cells: the finer ones are not drawn, and the CPU sums as many.
  ['#variant=cellular2D&output=F1&cell=24&fractal=ridged&octaves=12&ramp=grey', {}],
  ['#variant=cellular2D&output=F1&cell=40&warp=0.8&ramp=viridis', {}],
  ['#variant=cellular3D&output=F2-F1&cell=44&z=0.4&warp=0.5&normalise=1&ramp=magma', {}],
  ['#variant=cellular4D&output=F1&cell=40&x=2&y=-1&z=0.5&w=-1.25&ramp=viridis', {}],
  ['#variant=cellular4D&output=F1&cell=40&z=0.5&w=2.75&ramp=viridis&configurable=1&metric=manhattan&periodX=4&periodY=3&periodZ=5&periodW=2&seed=3', {}],
  ['#variant=cellular2DInt&output=F2-F1&cell=40&intSeed=-123456&ramp=magma', {}],
])('the picture of %s', (hash, screen) => {
  test('equals the CPU reference through the same view, levels and ramp', async () => {
    const { page, errors, close } = await open(hash, screen);
    const { points, max, summary } = await compareWithCPU(page);
    expect(points, summary).toBeGreaterThan(500);
    expect(max, summary).toBeLessThanOrEqual(TOLERANCE);
    expect(errors).toEqual([]);
    await close();
  }, 60_000);
});

test('the ridged sum of twelve octaves draws those whose cells are at least 2 px, and says so', async () => {
  const { page, close } = await open('#variant=cellular2D&cell=24&fractal=ridged&octaves=12');
  const { settings, ratio } = await pageState(page);
  const drawnOctaves = octavesDrawn(settings, settings.cell * ratio);
  expect(drawnOctaves).toBeLessThan(12);
  expect(await readout(page)).toContain(`the ridged sum: ${drawnOctaves} of 12 octaves drawn`);
  await close();
}, 30_000);

describe('comparing two noises', () => {
  test('A | B: the left part is A and the right part B, each against the CPU', async () => {
    const { page, errors, close } = await open('#variant=cellular2D&output=F1&mode=split&split=0.4&b.variant=cellular2x2&b.output=F2-F1&cell=36&ramp=viridis');
    const picture = await canvasPixels(page);
    const splitAt = Math.round(0.4 * picture.width);
    const left = await compareWithCPU(page, (i) => i < splitAt);
    const right = await compareWithCPU(page, (i) => i >= splitAt);
    for (const [name, half] of [['A (left)', left], ['B (right)', right]]) {
      expect(half.points, `${name}: ${half.summary}`).toBeGreaterThan(500);
      expect(half.max, `${name}: ${half.summary}`).toBeLessThanOrEqual(TOLERANCE);
    }
    // The halves really are different noises: A's formula on the right would be far off.
    const wrong = compareGrid(picture, viewColor({ ...left.state, settings: { ...left.state.settings, mode: 'single' } }, picture.width, picture.height), (i) => i >= splitAt);
    expect(wrong[1]).toBeGreaterThan(32);
    expect(await page.locator('#label-b').textContent()).toBe('B: cellular2x2 · F2-F1');
    expect(errors).toEqual([]);
    await close();
  }, 60_000);

  test('A − B: the difference against the CPU, and the count of samples that differ against the CPU\'s', async () => {
    // F2 of the quadrant-picked 2×2 search against the brute force over the same points: wrong now and then at jitter 1.
    const { page, errors, close } = await open('#variant=cellular2x2Exact&jitter=1&output=F2&mode=difference&b.variant=cellular2DBruteForce&b.jitter=1&b.output=F2&cell=30&ramp=grey&contrast=4');
    await analysed(page);
    const { points, max, summary, state } = await compareWithCPU(page);
    expect(points, summary).toBeGreaterThan(500);
    expect(max, summary).toBeLessThanOrEqual(TOLERANCE);
    // The readout's count, on the analysis grid, against the CPU's at the same points.
    const { width, height, values } = await page.evaluate(() => window.cellularPlayground.analysis);
    const { settings, ratio } = state;
    const canvas = await page.evaluate(() => [document.querySelector('#view').width, document.querySelector('#view').height]);
    expect([width, height]).toEqual(analysisSize(...canvas));
    const gridRatio = (ratio * width) / canvas[0];
    const a = new Float32Array(width * height);
    const b = new Float32Array(width * height);
    for (let j = 0; j < height; j++) {
      for (let i = 0; i < width; i++) {
        a[j * width + i] = noiseValue(settings, pixelPoint(settings, width, height, gridRatio, i, j), settings.cell * ratio);
        b[j * width + i] = noiseValue(settings.b, pixelPoint(settings, width, height, gridRatio, i, j, settings.b), settings.cell * ratio);
      }
    }
    const onCpu = differences(a, b);
    const onGpu = differences(Float32Array.from(Object.values(values[0])), Float32Array.from(Object.values(values[1])));
    const text = await page.locator('#range-text').textContent();
    expect(onCpu.differing, text).toBeGreaterThan(0);
    expect(onGpu.differing, text).toBe(onCpu.differing);
    expect(text).toContain(`differs at ${onCpu.differing.toLocaleString('en')} of ${(width * height).toLocaleString('en')} samples`);
    console.log(`A − B, cellular2x2Exact − cellular2DBruteForce F2 at jitter 1: ${onGpu.differing} of ${width * height} grid samples differ (CPU: ${onCpu.differing}); picture ${summary}`);
    expect(errors).toEqual([]);
    await close();
  }, 120_000);
});

describe('the value-range readout', () => {
  test.each([
    ['#variant=cellular2D&output=F1&cell=40&x=5&y=2'],
    ['#variant=cellular3D&output=F2-F1&cell=30&z=1.5&fractal=fbm&octaves=4&mode=split&b.variant=cellular2x2x2&b.output=F1'],
  ])('%s: the histogram counts what the CPU counts at the same points', async (hash) => {
    const { page, errors, close } = await open(hash);
    await analysed(page);
    const { width, height, values, histograms, range } = await page.evaluate(() => window.cellularPlayground.analysis);
    const { settings, ratio, levels } = await pageState(page);
    const canvas = await page.evaluate(() => [document.querySelector('#view').width, document.querySelector('#view').height]);
    const gridRatio = (ratio * width) / canvas[0];
    const noises = settings.mode === 'split' ? [settings, settings.b] : [settings];
    noises.forEach((noise, n) => {
      const cpuValues = new Float32Array(width * height);
      for (let j = 0; j < height; j++) for (let i = 0; i < width; i++) cpuValues[j * width + i] = noiseValue(noise, pixelPoint(settings, width, height, gridRatio, i, j, noise), settings.cell * ratio);
      const expected = histogram(cpuValues, levels.low, levels.high, BINS);
      const got = histograms[n];
      const total = got.counts.reduce((sum, c) => sum + c, 0) + got.below + got.above;
      const off = got.counts.reduce((sum, c, bin) => sum + Math.abs(c - expected.counts[bin]), 0);
      const summary = `${hash.split('&')[0]} ${'AB'[n]}: ${total} samples, ${off} in another bin than on the CPU`;
      expect(total, summary).toBe(width * height);
      expect([got.below, got.above], summary).toEqual([expected.below, expected.above]);
      // GPU and CPU agree to a float32 rounding or so: a sample may cross a bin edge, rarely.
      expect(off, summary).toBeLessThanOrEqual(Math.ceil(width * height * 1e-3));
      console.log(summary);
      const gpu = Float32Array.from(Object.values(values[n]));
      expect(Math.max(...gpu.map((v, k) => Math.abs(v - cpuValues[k]))), summary).toBeLessThan(1e-5);
    });
    expect(range.low).toBeLessThan(range.high);
    expect(await page.locator('#range-text').textContent()).toMatch(/lowest [\d.]+ · highest [\d.]+ · mean [\d.]+/);
    expect(errors).toEqual([]);
    await close();
  }, 120_000);

  test('auto-normalise stretches the levels to the measured range, and the picture follows', async () => {
    const { page, close } = await open('#variant=cellular2D&output=F2-F1&normalise=1&ramp=grey');
    const { range } = await page.evaluate(() => window.cellularPlayground.analysis);
    const { levels } = await pageState(page);
    expect([levels.low, levels.high]).toEqual([range.low, range.high]);
    expect([range.low, range.high]).not.toEqual([0, 1]); // so normalising changes the levels
    const { max, summary } = await compareWithCPU(page);
    expect(max, summary).toBeLessThanOrEqual(TOLERANCE);
    await close();
  }, 60_000);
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
}, 60_000);

test('a setting that is a uniform reuses the programs; one that changes the GLSL builds one more', async () => {
  const count = () => {
    const createProgram = WebGL2RenderingContext.prototype.createProgram;
    window.programsBuilt = 0;
    WebGL2RenderingContext.prototype.createProgram = function () {
      window.programsBuilt++;
      return createProgram.call(this);
    };
  };
  const { page, close } = await open('#ramp=viridis', { init: count });
  const built = () => page.evaluate(() => window.programsBuilt);
  const start = await built(); // the field's and the picture's
  await page.locator('.lil-title', { hasText: /^View \(drag, wheel, pinch\)$/ }).click();
  for (const [name, value] of [['jitter', '0.5'], ['contrast', '2'], ['cell size (CSS px)', '90']]) {
    const field = page.getByRole('textbox', { name, exact: true });
    await field.fill(value);
    await field.press('Enter');
  }
  await page.getByRole('checkbox', { name: 'invert' }).check();
  await page.waitForFunction(() => location.hash.includes('invert=1'));
  await drawn(page);
  expect(await built()).toBe(start);
  await page.getByRole('combobox', { name: 'output', exact: true }).selectOption('F2');
  await page.waitForFunction(() => location.hash.includes('output=F2&'));
  await drawn(page);
  expect(await built()).toBe(start + 1);
  // Back to a program it has: none built.
  await page.getByRole('combobox', { name: 'output', exact: true }).selectOption('F1');
  await page.waitForFunction(() => location.hash.includes('output=F1&'));
  await drawn(page);
  expect(await built()).toBe(start + 1);
  await close();
}, 60_000);

test('dragging pans the picture under the pointer, the wheel zooms, with tidy numbers', async () => {
  const { page, close } = await open('#cell=50');
  const before = await canvasPixels(page);
  await page.mouse.move(100, 150); // left of the control panel
  await page.mouse.down();
  await page.mouse.move(160, 120, { steps: 3 });
  await page.mouse.up();
  // 60 px right and 30 px up the screen: the centre moves 60/50 left and 30/50 down in noise units.
  await page.waitForFunction(() => {
    const hash = new URLSearchParams(location.hash.slice(1));
    return hash.get('x') === '-1.2' && hash.get('y') === '-0.6';
  });
  await drawn(page);
  const after = await canvasPixels(page);
  // GL rows count upwards too, so the picture moves by (+60, +30) canvas pixels.
  const max = maxDifference(before, after, [60, 30]);
  expect(max, `drag by (60, 30) px: the moved picture differs from the shifted old one by at most ${max}/255`).toBeLessThanOrEqual(TOLERANCE);

  // A wheel turn towards the user zooms in, about the pointer: the cell size to the hundredth.
  await page.mouse.wheel(0, -200);
  await page.waitForFunction((cell) => new URLSearchParams(location.hash.slice(1)).get('cell') === String(cell), tidy(50 * Math.exp(0.3), CELL_STEP), { timeout: 10_000 });
  await close();
}, 60_000);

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
  await page.waitForFunction((cell) => Math.abs(new URLSearchParams(location.hash.slice(1)).get('cell') - cell) <= 0.05, expected, { timeout: 10_000 });
  const { settings } = settingsFromHash(await page.evaluate(() => location.hash));
  // Each move rounds the cell size and the centre a little: the fixed point stays within a few steps.
  expect(Math.abs(settings.x - 110 / settings.cell - -110 / 40)).toBeLessThan(4 * (centreStep(settings.cell) + (110 * 0.05) / settings.cell ** 2));
  expect(settings.y).toBe(0);
  await context.close();
}, 30_000);

test('playing keeps z tidy in the URL and the field', async () => {
  const { page, close } = await open('#variant=cellular3D&play=1&speed=0.37', { wait: false });
  await page.waitForTimeout(1500);
  await page.waitForFunction(() => Number(new URLSearchParams(location.hash.slice(1)).get('z')) > 0);
  const z = (await hashOf(page)).get('z');
  expect((z.split('.')[1] ?? '').length, `z=${z}`).toBeLessThanOrEqual(4);
  const field = await page.getByRole('textbox', { name: 'z', exact: true }).inputValue();
  expect((field.split('.')[1] ?? '').length, `the z field: ${field}`).toBeLessThanOrEqual(4);
  await close();
}, 30_000);

/**
 * Draws a full-screen triangle of `fragment` in a fresh WebGL2 context of the picture's size,
 * in the page, with float uniforms set by name; returns its pixels as canvasPixels gives them.
 */
async function drawInFreshContext(page, fragment, picture, uniforms = {}) {
  const base64 = await page.evaluate(
    ({ vertex, fragment, width, height, uniforms }) => {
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
      for (const [name, values] of Object.entries(uniforms)) gl[`uniform${values.length}fv`](gl.getUniformLocation(program, name), values);
      gl.bindVertexArray(gl.createVertexArray());
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      const pixels = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      let text = '';
      for (let n = 0; n < pixels.length; n += 0x8000) text += String.fromCharCode(...pixels.subarray(n, n + 0x8000));
      return btoa(text);
    },
    { vertex: vertexSource, fragment, width: picture.width, height: picture.height, uniforms },
  );
  return { ...picture, data: new Uint8Array(Buffer.from(base64, 'base64')) };
}

describe('the copied snippet', () => {
  test.each([
    ['#variant=cellular2x2x2&output=F1&z=0.6&ramp=plasma&cell=36&contrast=1.2'],
    // The playground's own stages written in: the warp, and the levels of auto-normalise.
    ['#variant=cellular2D&output=F2-F1&cell=40&warp=0.6&normalise=1&ramp=magma'],
  ])('%s compiles and draws the same picture in a fresh WebGL2 context', async (hash) => {
    const { page, errors, close } = await open(hash);
    await page.getByRole('button', { name: 'GLSL' }).click();
    await page.locator('#snippet-code').filter({ hasText: 'void main' }).waitFor();
    await page.locator('#snippet-copy').click();
    await expect.poll(() => page.locator('#snippet-copy').textContent()).toBe('Copied');
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    expect(copied).toBe(await page.locator('#snippet-code').textContent());
    expect(copied).toMatch(/^#version 300 es\n/);
    if (hash.includes('warp')) expect(copied).toContain('#define CELLULAR_WARP 0.6');

    const picture = await canvasPixels(page);
    const snippetPicture = await drawInFreshContext(page, copied, picture);
    const max = maxDifference(picture, snippetPicture);
    expect(max, `snippet in a fresh context: ${picture.width * picture.height} pixels, max difference from the playground ${max}/255`).toBeLessThanOrEqual(TOLERANCE);
    expect(errors).toEqual([]);
    await close();
  }, 60_000);
});

test('the snippet panel\'s Shadertoy form draws the same picture as an Image tab would', async () => {
  const { page, errors, close } = await open('#variant=cellular2x2x2&output=F1&z=0.6&ramp=plasma&cell=36&contrast=1.2');
  await page.getByRole('button', { name: 'GLSL' }).click();
  await page.locator('#snippet-code').filter({ hasText: 'void main' }).waitFor();
  await page.locator('#snippet-form').click();
  await page.locator('#snippet-code').filter({ hasText: 'void mainImage' }).waitFor();
  expect(await page.locator('#snippet-note').textContent()).toContain('Shadertoy');
  const text = await page.locator('#snippet-code').textContent();
  expect(text).toContain('#define CELLULAR_WIDTH');
  const picture = await canvasPixels(page);
  // What Shadertoy adds around an Image tab: the version, precision, iResolution, iTime and a main.
  const fragment = `#version 300 es\nprecision highp float;\nuniform vec3 iResolution;\nuniform float iTime;\nout vec4 shadertoyColor;\n${text}\nvoid main() { mainImage(shadertoyColor, gl_FragCoord.xy); }\n`;
  const shadertoyPicture = await drawInFreshContext(page, fragment, picture, { iResolution: [picture.width, picture.height, 1], iTime: [0] });
  const max = maxDifference(picture, shadertoyPicture);
  // CELLULAR_WIDTH / iResolution.x rounds the scale once more than the playground does: a pixel on a border may flip.
  expect(max, `Shadertoy form: ${picture.width * picture.height} pixels, max difference from the playground ${max}/255`).toBeLessThanOrEqual(TOLERANCE);
  expect(errors).toEqual([]);
  await close();
}, 60_000);

describe('export', () => {
  /** Exports through the panel; `size` null keeps the canvas's. Returns the download. */
  const exportFile = async (page, { format = 'png8', size = null } = {}) => {
    if (!(await page.locator('#export').isVisible())) await page.getByRole('button', { name: 'Export', exact: true }).click();
    await page.selectOption('#export-format', format);
    if (size) {
      await page.fill('#export-width', String(size.width));
      await page.fill('#export-height', String(size.height));
      await page.locator('#export-height').dispatchEvent('change');
    } else {
      await page.getByRole('button', { name: 'canvas size' }).click();
    }
    const [download] = await Promise.all([page.waitForEvent('download', { timeout: 120_000 }), page.getByRole('button', { name: 'Export file' }).click()]);
    return download;
  };

  test('at canvas size, the 8-bit PNG is the canvas picture; its name holds the settings; a chosen size is kept', async () => {
    const { page, errors, close } = await open('#variant=cellular2D&ramp=grey&cell=30&fractal=fbm&octaves=3');
    const download = await exportFile(page);
    expect(download.suggestedFilename()).toBe('webgl-cellular_cellular2D_F1_fractal=fbm_octaves=3_cell=30_grey_640x360.png');
    const png = PNG.sync.read(readFileSync(await download.path()));
    const picture = await canvasPixels(page);
    expect([png.width, png.height]).toEqual([picture.width, picture.height]);
    // PNG rows run top down, GL rows bottom up.
    const flipped = { width: png.width, height: png.height, data: new Uint8Array(png.data.length) };
    for (let row = 0; row < png.height; row++) flipped.data.set(png.data.subarray(row * png.width * 4, (row + 1) * png.width * 4), (png.height - 1 - row) * png.width * 4);
    const max = maxDifference(picture, flipped);
    // Strips shift each offset by whole rows, which can move a value by a float32 rounding.
    expect(max, `PNG export at canvas size ${png.width}×${png.height}: max difference from the canvas ${max}/255`).toBeLessThanOrEqual(1);
    const chosen = PNG.sync.read(readFileSync(await (await exportFile(page, { size: { width: 300, height: 120 } })).path()));
    expect([chosen.width, chosen.height]).toEqual([300, 120]);
    expect(errors).toEqual([]);
    await close();
  }, 120_000);

  test('16-bit PNG and PFM hold the toned and the raw values, against the CPU', async () => {
    const { page, errors, close } = await open('#variant=cellular2D&output=F2-F1&cell=24&x=2&contrast=1.5&ramp=magma');
    const { settings } = await pageState(page);
    const [width, height] = [400, 240];
    const exportRatio = width / 640; // the canvas's view spread over the export's width
    const at = (i, j) => noiseValue(settings, pixelPoint(settings, width, height, exportRatio, i, j), settings.cell * exportRatio);

    const grey = PNG.sync.read(readFileSync(await (await exportFile(page, { format: 'png16', size: { width, height } })).path()), { skipRescale: true });
    expect([grey.width, grey.height, grey.depth, grey.colorType]).toEqual([width, height, 16, 0]);
    const pfmDownload = await exportFile(page, { format: 'pfm', size: { width, height } });
    expect(pfmDownload.suggestedFilename()).toMatch(/_400x240_float\.pfm$/);
    const pfm = readFileSync(await pfmDownload.path());
    const header = `Pf\n${width} ${height}\n-1.0\n`;
    expect(pfm.subarray(0, header.length).toString()).toBe(header);
    const floats = new Float32Array(pfm.buffer.slice(pfm.byteOffset + header.length, pfm.byteOffset + pfm.length));
    expect(floats.length).toBe(width * height);
    let worstValue = 0;
    let worstLevel = 0;
    for (let j = 0; j < height; j += 7) {
      for (let i = 0; i < width; i += 5) {
        const value = at(i, j);
        worstValue = Math.max(worstValue, Math.abs(floats[j * width + i] - value));
        const level = Math.round(tone(value, f32(settings.contrast), settings.invert) * 65535);
        worstLevel = Math.max(worstLevel, Math.abs(grey.data[4 * ((height - 1 - j) * width + i)] - level));
      }
    }
    const summary = `${width}×${height}: PFM max |Δ| ${worstValue}, 16-bit max Δ ${worstLevel}/65535`;
    console.log(summary);
    expect(worstValue, summary).toBeLessThan(1e-5);
    expect(worstLevel, summary).toBeLessThanOrEqual(2);
    expect(errors).toEqual([]);
    await close();
  }, 120_000);

  test('a long export leaves the page answering, shows its progress, and can be cancelled', async () => {
    const { page, errors, close } = await open('#variant=cellular3D&fractal=ridged&octaves=12&z=0.5');
    await page.getByRole('button', { name: 'Export', exact: true }).click();
    await page.fill('#export-width', '2048');
    await page.fill('#export-height', '2048');
    await page.locator('#export-height').dispatchEvent('change');
    // A timer that should tick every 20 ms: how late it comes is how long the page was stuck.
    await page.evaluate(() => {
      window.gaps = [];
      let last = performance.now();
      window.beat = setInterval(() => {
        const now = performance.now();
        window.gaps.push(now - last);
        last = now;
      }, 20);
    });
    const started = Date.now();
    const download = page.waitForEvent('download', { timeout: 300_000 });
    await page.getByRole('button', { name: 'Export file' }).click();
    const shares = [];
    for (let n = 0; n < 3; n++) {
      await page.waitForTimeout(700);
      shares.push(await page.locator('#export-progress progress').evaluate((bar) => bar.value));
    }
    await download;
    const seconds = (Date.now() - started) / 1000;
    const gaps = await page.evaluate(() => {
      clearInterval(window.beat);
      return window.gaps;
    });
    const longest = Math.max(...gaps);
    const summary = `2048² ridged, 12 octaves: ${seconds.toFixed(1)} s; the page's longest pause ${longest.toFixed(0)} ms over ${gaps.length} ticks (strips of about ${STRIP_MS} ms)`;
    console.log(summary);
    expect(shares[0], summary).toBeGreaterThan(0);
    expect(shares[2], summary).toBeGreaterThan(shares[0]);
    // Blocking, the page would pause for the whole export; here a strip at most, and the machine's noise.
    expect(seconds, summary).toBeGreaterThan(2);
    expect(longest, summary).toBeLessThan(Math.min(1000, (seconds * 1000) / 4));

    // Cancelled half way: no file, the panel says so, the page carries on.
    let downloaded = false;
    page.on('download', () => (downloaded = true));
    await page.getByRole('button', { name: 'Export file' }).click();
    await page.waitForFunction(() => document.querySelector('#export-progress progress').value > 0.1, null, { timeout: 60_000 });
    await page.getByRole('button', { name: 'Cancel' }).click();
    await expect.poll(() => page.locator('#export-note').textContent(), { timeout: 10_000 }).toBe('Export cancelled.');
    await page.waitForTimeout(1000);
    expect(downloaded).toBe(false);
    expect(await page.locator('#export-progress').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await close();
  }, 300_000);
});

test('a bad hash typed into the address bar is named, with what is allowed, and the view keeps its values', async () => {
  const { page, close } = await open('#variant=cellular3D&jitter=0.7&cell=60');
  await page.evaluate(() => (location.hash = '#variant=perlin&jitter=2&cell=60'));
  await page.locator('#notice').waitFor();
  const text = await page.locator('#notice-text').textContent();
  expect(text).toMatch(/^webgl-cellular: this link's hash has 2 problems:\n• variant=perlin is not one of the choices; use one of cellular2D, .*; kept variant=cellular3D\n• jitter=2 must be a number in \[0, 1\]; kept jitter=0.7$/);
  await page.waitForFunction(() => location.hash.includes('variant=cellular3D'));
  const hash = await hashOf(page);
  expect([hash.get('variant'), hash.get('jitter'), hash.get('cell')]).toEqual(['cellular3D', '0.7', '60']);
  await page.getByRole('button', { name: 'Dismiss' }).click();
  expect(await page.locator('#notice').isVisible()).toBe(false);
  await close();
}, 30_000);

test('metric, period and seed are off, with the reason in words, until "configurable" is ticked', async () => {
  const { page, close } = await open('#variant=cellular2D');
  await page.locator('.lil-title', { hasText: /^Tiling, seed, metric$/ }).click();
  const metric = page.getByRole('combobox', { name: 'metric', exact: true });
  expect(await metric.isDisabled()).toBe(true);
  const hint = page.locator('.lil-gui .hint').first();
  expect(await hint.textContent()).toBe('Off: only the configurable form (cellularPeriodic2D) takes a metric, period and seed: tick "configurable".');
  expect((await hashOf(page)).has('metric')).toBe(false);
  await page.getByRole('checkbox', { name: 'configurable' }).check();
  await page.waitForFunction(() => location.hash.includes('configurable=1'));
  expect(await metric.isDisabled()).toBe(false);
  expect(await hint.isVisible()).toBe(false);
  await page.waitForFunction(() => location.hash.includes('metric=euclidean'));
  await close();
}, 30_000);

test('keyboard shortcuts do what the help lists, and keys typed into a field stay there', async () => {
  const { page, close } = await open('#variant=cellular2D');
  await page.locator('#view').focus();
  await page.keyboard.press('f');
  await page.waitForFunction((next) => location.hash.includes(`variant=${next}&`), drawable[1]);
  await page.keyboard.press('2');
  await page.waitForFunction(() => location.hash.includes('mode=split'));
  await page.keyboard.press('i');
  await page.waitForFunction(() => location.hash.includes('invert=1'));
  await page.keyboard.press('?');
  const help = page.getByRole('dialog', { name: 'help' });
  await help.waitFor();
  const listed = await help.locator('dt').allTextContents();
  for (const { does } of shortcuts) expect(await help.getByText(does, { exact: true }).count(), does).toBe(1);
  expect(listed).toContain('?');
  expect(await help.getByRole('link', { name: 'README' }).getAttribute('href')).toBe('./readme.html');
  expect(await help.getByRole('link', { name: 'the three.js example' }).getAttribute('href')).toBe('./three.html');
  expect(await help.getByText(/^F1: the distance from the pixel to the nearest feature point/).count()).toBe(1);
  await page.keyboard.press('Escape');
  await expect.poll(() => help.isVisible()).toBe(false);
  // "f" typed into the jitter field is the field's.
  const jitter = page.getByRole('textbox', { name: 'jitter', exact: true });
  await jitter.focus();
  await page.keyboard.press('f');
  expect((await hashOf(page)).get('variant')).toBe(drawable[1]);
  await close();
}, 30_000);

test('controls and options say what they mean', async () => {
  const { page, close } = await open('');
  const functionRow = page.locator('.lil-controller', { has: page.getByRole('combobox', { name: 'function', exact: true }) });
  expect(await functionRow.getAttribute('title')).toBe('the GLSL function drawn');
  const option = page.getByRole('combobox', { name: 'output', exact: true }).locator('option', { hasText: 'F1' }).first();
  expect(await option.getAttribute('title')).toMatch(/^F1: the distance/);
  const cellular2x2 = page.getByRole('combobox', { name: 'function', exact: true }).locator('option', { hasText: /^cellular2x2$/ });
  expect(await cellular2x2.getAttribute('title')).toMatch(/^cellular2x2: 2D P, a 2×2 search \(4 feature points\)/);
  for (const id of ['#open-snippet', '#open-export', '#reset-all', '#open-help']) expect(await page.locator(id).getAttribute('title'), id).toMatch(/\w/);
  await close();
}, 30_000);

test('reset puts every setting back, and Back brings the view before', async () => {
  const { page, close } = await open('#variant=cellular3D&cell=90&ramp=magma');
  await page.getByRole('button', { name: 'Reset' }).click();
  await page.waitForFunction(() => location.hash.includes('variant=cellular2D&'));
  expect((await hashOf(page)).get('cell')).toBe('48');
  await page.goBack();
  await page.waitForFunction(() => location.hash.includes('variant=cellular3D'));
  await drawn(page);
  expect((await hashOf(page)).get('ramp')).toBe('magma');
  await close();
}, 30_000);

test('a shaded output starts in grey, not through a colour ramp', async () => {
  const { page, close } = await open('#variant=cellular2DGrad&output=F1');
  await page.getByRole('combobox', { name: 'output', exact: true }).selectOption('shaded');
  await page.waitForFunction(() => location.hash.includes('output=shaded'));
  expect((await hashOf(page)).get('ramp')).toBe('grey');
  await close();
}, 30_000);

describe('layout', () => {
  const box = (page, selector) => page.locator(selector).boundingBox();
  const inside = (b, width, height) => b && b.x >= 0 && b.y >= 0 && b.x + b.width <= width && b.y + b.height <= height;
  const overlap = (a, b) => a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
  /** The largest difference, at CSS points `points`, between the screenshot `png` and the canvas's own pixels there. */
  const shownAsDrawn = async (page, png, points) => {
    const shot = PNG.sync.read(png);
    const picture = await canvasPixels(page);
    const ratio = picture.width / (await page.evaluate(() => innerWidth));
    let worst = 0;
    for (const [x, y] of points) {
      const s = 4 * (Math.round(y * ratio) * shot.width + Math.round(x * ratio));
      const c = 4 * ((picture.height - 1 - Math.round(y * ratio)) * picture.width + Math.round(x * ratio));
      for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(shot.data[s + k] - picture.data[c + k]));
    }
    return worst;
  };

  test('at 1280×800 the main actions are in view without scrolling, beside the readouts and the panel', async () => {
    const { page, close } = await open('', { width: 1280, height: 800 });
    for (const id of ['#mode', '#open-snippet', '#open-export', '#reset-all', '#open-help']) expect(inside(await box(page, id), 1280, 800), id).toBe(true);
    await page.getByRole('button', { name: 'Export', exact: true }).click();
    expect(inside(await box(page, '#export-start'), 1280, 800)).toBe(true);
    expect(overlap(await box(page, '#readouts'), await box(page, '.lil-gui.lil-root'))).toBe(false);
    await page.getByRole('button', { name: 'Close' }).click();
    const shot = await page.screenshot({ path: join(output, 'playground-1280x800.png') });
    // Below the panel the picture shows, as drawn (an opaque panel once left it unpainted there).
    const panel = await box(page, '.lil-gui.lil-root');
    expect(await shownAsDrawn(page, shot, [[panel.x + panel.width / 2, panel.y + panel.height + 40], [panel.x + 20, 790]])).toBeLessThanOrEqual(TOLERANCE);
    await close();
  }, 30_000);

  test('on a 390×844 phone: the actions along the bottom, the open panel clear of the readouts, an opaque snippet that scrolls', async () => {
    const { page, close } = await open('#variant=cellular3D&z=0.3&fractal=fbm&octaves=3', { width: 390, height: 844, deviceScaleFactor: 3 });
    for (const id of ['#mode', '#open-snippet', '#open-export', '#reset-all', '#open-help']) expect(inside(await box(page, id), 390, 844), id).toBe(true);
    await page.screenshot({ path: join(output, 'playground-phone.png') });
    await page.locator('.lil-gui.lil-root > .lil-title').click();
    await page.waitForTimeout(300);
    const panel = await box(page, '.lil-gui.lil-root');
    const readouts = await box(page, '#readouts');
    expect(panel.width).toBeGreaterThan(380);
    expect(overlap(panel, readouts), `panel ${JSON.stringify(panel)}, readouts ${JSON.stringify(readouts)}`).toBe(false);
    expect(overlap(panel, await box(page, '#toolbar'))).toBe(false);
    const shot = await page.screenshot({ path: join(output, 'playground-phone-panel.png') });
    // Between the readouts and the open panel, the picture shows as drawn.
    const gap = (readouts.y + readouts.height + panel.y) / 2;
    expect(await shownAsDrawn(page, shot, [[50, gap], [200, gap], [340, gap]])).toBeLessThanOrEqual(TOLERANCE);
    await page.locator('.lil-gui.lil-root > .lil-title').click();
    await page.getByRole('button', { name: 'GLSL' }).click();
    const code = page.locator('#snippet-code');
    await code.filter({ hasText: 'void main' }).waitFor();
    expect(await page.locator('#snippet').evaluate((element) => getComputedStyle(element).backgroundColor)).toMatch(/^rgb\(\d+, \d+, \d+\)$/); // no alpha: opaque
    const scroll = await code.evaluate((element) => ({ overflow: getComputedStyle(element).overflow, scrollHeight: element.scrollHeight, clientHeight: element.clientHeight, scrollWidth: element.scrollWidth, clientWidth: element.clientWidth }));
    expect(scroll.overflow).toBe('auto');
    expect(scroll.scrollHeight).toBeGreaterThan(scroll.clientHeight);
    expect(scroll.scrollWidth, 'no code line runs off the screen').toBeLessThanOrEqual(scroll.clientWidth);
    expect(inside(await box(page, '#snippet-copy'), 390, 844)).toBe(true);
    await page.screenshot({ path: join(output, 'playground-phone-snippet.png') });
    await close();
  }, 60_000);
});

test('the height map: lit, turned by dragging, from the same settings', async () => {
  const { page, errors, close } = await open('#variant=cellular2D&output=F1&mode=height&cell=60&ramp=viridis', { width: 800, height: 500 });
  const before = await canvasPixels(page);
  // Lit and raised: many shades, not a flat picture.
  const shades = new Set();
  for (let n = 0; n < before.data.length; n += 4 * 97) shades.add(before.data[n] * 65536 + before.data[n + 1] * 256 + before.data[n + 2]);
  expect(shades.size).toBeGreaterThan(200);
  await page.screenshot({ path: join(output, 'playground-height-map.png') });
  await page.mouse.move(300, 300);
  await page.mouse.down();
  await page.mouse.move(200, 280, { steps: 4 });
  await page.mouse.up();
  await page.waitForFunction(() => new URLSearchParams(location.hash.slice(1)).get('yaw') !== '30');
  await drawn(page);
  const hash = await hashOf(page);
  expect(Number(hash.get('yaw'))).toBeCloseTo(30 + 100 * 0.4, 6);
  expect(hash.get('x')).toBe('0'); // turning is not panning
  expect(maxDifference(before, await canvasPixels(page))).toBeGreaterThan(64);
  expect(errors).toEqual([]);
  await close();
}, 60_000);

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
  const { points, max, picture } = await compareWithCPU(page);
  expect(maxDifference(before, picture), 'after context restore: max difference from before, /255').toBe(0);
  expect(max, `after context restore: ${points} pixels against the CPU, max difference ${max}/255`).toBeLessThanOrEqual(TOLERANCE);
  expect(await page.locator('#message').isVisible()).toBe(false);
  await close();
}, 60_000);

test('the playground, the three.js example and the README page link to each other', async () => {
  const context = await browser.newContext();
  const page = await context.newPage();
  await page.goto(`${site.url}three.html`);
  expect(await page.getByRole('link', { name: 'The playground' }).getAttribute('href')).toBe('./index.html');
  await page.getByRole('link', { name: 'README' }).click();
  await page.waitForURL(/readme\.html$/);
  expect(await page.locator('pre').textContent()).toContain('## Playground');
  expect(await page.getByRole('link', { name: 'the three.js example' }).getAttribute('href')).toBe('./three.html');
  await page.getByRole('link', { name: 'the playground' }).click();
  await page.waitForURL(/index\.html/);
  await drawn(page);
  await context.close();
}, 30_000);

test('takes the README screenshots', async () => {
  const shots = [
    ['playground.png', '#variant=cellular2x2&output=F2-F1&jitter=0.8&cell=64&x=3.2&y=1.7&ramp=magma&contrast=1.3&mode=split&split=0.5&b.variant=cellular2D&b.output=F2-F1&b.jitter=0.8'],
    ['playground-height-map.png', '#variant=cellular3D&output=F1&cell=90&z=0.8&ramp=viridis&fractal=fbm&octaves=3&normalise=1&mode=height&yaw=25&pitch=38&relief=0.15'],
  ];
  for (const [name, hash] of shots) {
    const { page, close } = await open(hash, { width: 1100, height: 640 });
    await analysed(page);
    const png = await page.screenshot();
    expect(PNG.sync.read(png).width).toBe(1100);
    writeFileSync(join(output, name), png);
    // `npm run screenshot:playground` refreshes the committed copies the README shows.
    if (process.env.CELLULAR_SCREENSHOTS === '1') writeFileSync(join(root, 'bench', 'images', name), png);
    await close();
  }
}, 60_000);
