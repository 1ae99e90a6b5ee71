// The command line's own PNG encoder, read back by an independent decoder (pngjs, a
// devDependency only): every sample, at both depths, grey and RGB, odd sizes.
import { describe, expect, test } from 'vitest';
import pngjs from 'pngjs';
import { encodePng, encodePngSamples } from '../src/cli/png.js';
import { crc32 } from '../src/png-chunks.js';

/** Integer samples that change along rows and columns and reach both ends of the range. */
function pattern(count, max) {
  return Array.from({ length: count }, (_, n) => (n * 2654435761) % (max + 1));
}

test('crc32 gives the check value of the CRC-32 standard', () => {
  expect(crc32(Buffer.from('123456789', 'latin1'))).toBe(0xcbf43926);
  expect(crc32(Buffer.alloc(0))).toBe(0);
});

describe.each([
  [1, 8],
  [1, 16],
  [3, 8],
  [3, 16],
])('%d channel(s), %d bits', (channels, depth) => {
  test.each([
    [1, 1],
    [7, 3],
    [64, 33],
  ])('%d×%d: every sample reads back', (width, height) => {
    const max = 2 ** depth - 1;
    const samples = pattern(width * height * channels, max);
    const file = encodePngSamples({ samples, width, height, channels, depth });
    const png = pngjs.PNG.sync.read(file, { skipRescale: true });
    expect([png.width, png.height, png.depth, png.color, png.alpha]).toEqual([width, height, depth, channels === 3, false]);
    const read = [];
    for (let n = 0; n < width * height; n++) read.push(...Array.from(png.data.subarray(4 * n, 4 * n + channels)));
    expect(read).toEqual(samples);
  });
});

test('encodePng maps the range to black..white, clamps outside it, and rounds', () => {
  const values = new Float32Array([-1, 0, 0.25, 0.5, 1, 2]);
  for (const [depth, max] of [[8, 255], [16, 65535]]) {
    const png = pngjs.PNG.sync.read(encodePng(values, { width: 6, height: 1, range: [0, 1], depth }), { skipRescale: true });
    const grey = Array.from({ length: 6 }, (_, n) => png.data[4 * n]);
    expect(grey).toEqual([0, 0, Math.round(0.25 * max), Math.round(0.5 * max), max, max]);
  }
  const shifted = pngjs.PNG.sync.read(encodePng(new Float32Array([1, 1.5, 3]), { width: 3, height: 1, range: [1, 3], depth: 8 }));
  expect([0, 1, 2].map((n) => shifted.data[4 * n])).toEqual([0, Math.round(0.25 * 255), 255]);
});
