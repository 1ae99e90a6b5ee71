// PNG encoding of the baked values, and a write that never leaves a partial file: the bytes
// go to a temporary file beside the target, renamed over it when complete. The encoder is
// our own over node:zlib, so that the package has no dependency a browser app would install.
import { renameSync, rmSync, writeFileSync } from 'node:fs';
import { basename, dirname, join } from 'node:path';
import { deflateSync } from 'node:zlib';
import { PNG_SIGNATURE, pngChunk } from '../png-chunks.js';

/** PNG colour types: one grey sample a pixel, or red, green and blue. */
const COLOR_TYPE = { 1: 0, 3: 2 };

/**
 * The scanlines as PNG stores them: each row a filter byte and its samples, big-endian.
 * Filter 2 ("Up": each byte less the byte above) suits noise, which is smooth down a column;
 * the rows are filtered in place from the bottom up, so the image is held once.
 */
function scanlines(samples, width, height, channels, depth) {
  const rowBytes = width * channels * (depth / 8);
  const lines = Buffer.alloc((rowBytes + 1) * height);
  for (let row = 0; row < height; row++) {
    const start = row * (rowBytes + 1) + 1;
    const first = row * width * channels;
    for (let n = 0; n < width * channels; n++) {
      if (depth === 16) lines.writeUInt16BE(samples[first + n], start + 2 * n);
      else lines[start + n] = samples[first + n];
    }
  }
  for (let row = height - 1; row > 0; row--) {
    const start = row * (rowBytes + 1);
    lines[start] = 2;
    for (let i = 1; i <= rowBytes; i++) lines[start + i] -= lines[start + i - rowBytes - 1];
  }
  return lines;
}

/**
 * A PNG file of integer samples, top row first: 1 channel (grey) or 3 (RGB), 8 or 16 bits.
 * @param {{ samples: ArrayLike<number>, width: number, height: number, channels: 1 | 3, depth: 8 | 16 }} image
 * @returns {Buffer}
 */
export function encodePngSamples({ samples, width, height, channels, depth }) {
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  // Bit depth, colour type; then compression, filter method and interlace, all 0 (the only or plain choice).
  header[8] = depth;
  header[9] = COLOR_TYPE[channels];
  const data = deflateSync(scanlines(samples, width, height, channels, depth));
  return Buffer.concat([PNG_SIGNATURE, pngChunk('IHDR', header), pngChunk('IDAT', data), pngChunk('IEND', new Uint8Array(0))]);
}

/**
 * The baked values as a PNG: grey, each value mapped from `range` to black..white, clamped;
 * or with 3 channels, colours in [0, 1].
 * @param {Float32Array} values top row first
 * @param {{ width: number, height: number, range: number[], depth: 8 | 16, channels?: 1 | 3 }} options
 * @returns {Buffer}
 */
export function encodePng(values, { width, height, range, depth, channels = 1 }) {
  const [low, high] = channels === 3 ? [0, 1] : range;
  const max = depth === 16 ? 65535 : 255;
  const samples = new Uint16Array(values.length);
  for (let n = 0; n < values.length; n++) {
    const t = (values[n] - low) / (high - low);
    samples[n] = Math.round(Math.min(1, Math.max(0, t)) * max);
  }
  return encodePngSamples({ samples, width, height, channels, depth });
}

/** The temporary file a write to `file` goes through. */
export const temporaryPath = (file) => join(dirname(file), `.${basename(file)}.${process.pid}.partial`);

/**
 * Writes `bytes` to `file` all at once or not at all.
 * @param {string} file
 * @param {Uint8Array} bytes
 */
export function writeFileAtomically(file, bytes) {
  const temporary = temporaryPath(file);
  try {
    writeFileSync(temporary, bytes);
    renameSync(temporary, file);
  } finally {
    rmSync(temporary, { force: true });
  }
}
