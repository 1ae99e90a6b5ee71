// Greyscale PNG encoding of the baked values, and a write that never leaves a partial
// file: the bytes go to a temporary file beside the target, renamed over it when complete.
import { renameSync, rmSync, writeFileSync } from 'node:fs';
import { basename, dirname, join } from 'node:path';
import pngjs from 'pngjs';

/**
 * @param {Float32Array} values top row first
 * @param {{ width: number, height: number, range: number[], depth: number }} options
 * @returns {Buffer}
 */
export function encodePng(values, { width, height, range: [low, high], depth }) {
  const max = depth === 16 ? 65535 : 255;
  const samples = depth === 16 ? new Uint16Array(values.length) : new Uint8Array(values.length);
  for (let n = 0; n < values.length; n++) {
    const t = (values[n] - low) / (high - low);
    samples[n] = Math.round(Math.min(1, Math.max(0, t)) * max);
  }
  // Sized after construction, so pngjs allocates no RGBA buffer of its own.
  const png = Object.assign(new pngjs.PNG(), { width, height, data: depth === 16 ? samples : Buffer.from(samples.buffer) });
  // Colour type 0 is greyscale, in and out: one sample a pixel, no alpha.
  return pngjs.PNG.sync.write(png, { colorType: 0, inputColorType: 0, inputHasAlpha: false, bitDepth: depth });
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
