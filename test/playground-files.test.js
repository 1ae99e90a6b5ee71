// The export's file formats and name, in Node: the PNG writer's 8-bit and 16-bit files decode
// to the rows given (turned top side up) and carry the view's hash; the PFM holds the floats;
// the name holds the settings.
import { expect, test } from 'vitest';
import { PNG } from 'pngjs';
import { pngRows } from '../playground/export-job.js';
import { exportFileName } from '../playground/file-name.js';
import { hashFromSettings } from '../playground/hash.js';
import { createPfmWriter } from '../playground/pfm.js';
import { createPngWriter } from '../playground/png.js';
import { crc32 } from '../src/png-chunks.js';
import { freshSettings } from '../playground/settings.js';
import { random } from './random.js';

const WIDTH = 37;
const HEIGHT = 11;

/** RGBA pixels as a strip's read-back holds them: GL rows, bottom row first. */
const stripPixels = (Type, next) => Type.from({ length: WIDTH * HEIGHT * 4 }, next);

const bytesOf = async (blob) => Buffer.from(await blob.arrayBuffer());

test('CRC-32 as PNG computes it', () => {
  // The check value of the CRC-32 of "123456789".
  expect(crc32(new TextEncoder().encode('123456789'))).toBe(0xcbf43926);
});

test('an 8-bit PNG: the RGB of the rows, top row first, and the hash in a text chunk', async () => {
  const next = random(3);
  const pixels = stripPixels(Uint8Array, () => Math.floor(next() * 256));
  const text = { Comment: `webgl-cellular playground view ${hashFromSettings(freshSettings())}` };
  const writer = createPngWriter({ width: WIDTH, height: HEIGHT, format: 'rgb8', text });
  // In two strips of rows, as the export writes them.
  const rows = pngRows(pixels, WIDTH, HEIGHT, 'rgb8');
  await writer.addRows(rows.subarray(0, 4 * (1 + 3 * WIDTH)));
  await writer.addRows(rows.subarray(4 * (1 + 3 * WIDTH)));
  const file = await bytesOf(await writer.finish());
  const png = PNG.sync.read(file);
  expect([png.width, png.height, png.depth, png.colorType]).toEqual([WIDTH, HEIGHT, 8, 2]);
  for (let row = 0; row < HEIGHT; row++) {
    for (let i = 0; i < WIDTH; i++) {
      const from = 4 * ((HEIGHT - 1 - row) * WIDTH + i);
      const to = 4 * (row * WIDTH + i);
      expect([...png.data.subarray(to, to + 3)]).toEqual([...pixels.subarray(from, from + 3)]);
    }
  }
  expect(file.includes(Buffer.from(`tEXtComment\0${text.Comment}`))).toBe(true);
});

test('a 16-bit grey PNG: the tone (the second float of each pixel) in 65,536 levels, clamped to [0, 1]', async () => {
  const next = random(5);
  const pixels = stripPixels(Float32Array, () => next() * 1.2 - 0.1);
  const writer = createPngWriter({ width: WIDTH, height: HEIGHT, format: 'grey16' });
  await writer.addRows(pngRows(pixels, WIDTH, HEIGHT, 'grey16'));
  const png = PNG.sync.read(await bytesOf(await writer.finish()), { skipRescale: true });
  expect([png.width, png.height, png.depth, png.colorType]).toEqual([WIDTH, HEIGHT, 16, 0]);
  const level = (t) => Math.round(Math.min(Math.max(t, 0), 1) * 65535);
  for (const [row, i] of [[0, 0], [5, 17], [HEIGHT - 1, WIDTH - 1]]) {
    // pngjs gives grey as RGBA.
    expect(png.data[4 * (row * WIDTH + i)]).toBe(level(pixels[4 * ((HEIGHT - 1 - row) * WIDTH + i) + 1]));
  }
});

test('a PFM: its header, then the float32 values, bottom row first', async () => {
  const writer = createPfmWriter({ width: 3, height: 2 });
  const values = Float32Array.of(0.5, -1.25, 3, 1e-7, 0, 2);
  await writer.addRows(values.subarray(0, 3));
  await writer.addRows(values.subarray(3));
  const file = await bytesOf(await writer.finish());
  const header = 'Pf\n3 2\n-1.0\n';
  expect(file.subarray(0, header.length).toString()).toBe(header);
  expect([...new Float32Array(file.buffer.slice(file.byteOffset + header.length, file.byteOffset + file.length))]).toEqual([...values]);
});

test('the file name holds the settings the view uses, apart from defaults: fractal, period, seed, metric, ramp, B', () => {
  const settings = { ...freshSettings(), variant: 'cellular3D', output: 'F1*F2', configurable: true, metric: 'manhattan', periodX: 5, seed: 3, fractal: 'ridged', octaves: 6, ramp: 'magma', z: 0.8 };
  const name = exportFileName(settings, 4096, 2048, 'png', '16bit');
  expect(name).toBe('webgl-cellular_cellular3D_F1xF2_configurable=1_metric=manhattan_periodX=5_seed=3_fractal=ridged_octaves=6_z=0.8_magma_4096x2048_16bit.png');
  const split = exportFileName({ ...freshSettings(), mode: 'split', split: 0.4 }, 10, 10, 'pfm', 'float');
  expect(split).toBe('webgl-cellular_cellular2D_F1_viridis_mode=split_split=0.4_B-cellular2x2_B-F1_10x10_float.pfm');
});
