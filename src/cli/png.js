// PNG encoding of the baked values, and a write that never leaves a partial file: the bytes
// go to a temporary file beside the target, renamed over it when complete. The encoder is
// our own over node:zlib, so that the package has no dependency a browser app would install.
import { renameSync, rmSync, writeFileSync } from 'node:fs';
import { basename, dirname, join } from 'node:path';
import { deflateSync } from 'node:zlib';

const SIGNATURE = Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a);
/** PNG colour types: one grey sample a pixel, or red, green and blue. */
const COLOR_TYPE = { 1: 0, 3: 2 };

// CRC-32 (ISO 3309, as PNG specifies), one table of the byte remainders.
const CRC_TABLE = new Uint32Array(256).map((_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c;
});

/** The CRC-32 of `bytes`. */
export function crc32(bytes) {
  let c = 0xffffffff;
  for (let n = 0; n < bytes.length; n++) c = CRC_TABLE[(c ^ bytes[n]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** One chunk: length, type, data, and the CRC of type and data. */
function chunk(type, data) {
  const bytes = Buffer.alloc(12 + data.length);
  bytes.writeUInt32BE(data.length, 0);
  bytes.write(type, 4, 'latin1');
  bytes.set(data, 8);
  bytes.writeUInt32BE(crc32(bytes.subarray(4, 8 + data.length)), 8 + data.length);
  return bytes;
}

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
  return Buffer.concat([SIGNATURE, chunk('IHDR', header), chunk('IDAT', data), chunk('IEND', Buffer.alloc(0))]);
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
