// PNG export: the view drawn again off screen at the size asked for, read back and encoded
// by the browser. The view is the canvas's, spread over the export's width.
import { createFloatTarget } from '../src/index.js';

/** The largest export side; a float read-back of 4096² pixels is already 256 MB. */
export const MAX_EXPORT_SIDE = 4096;

/**
 * Draws the view into a width × height float target and encodes it as a PNG.
 * @param {WebGL2RenderingContext} gl
 * @param {(target: object, width: number, height: number) => void} draw renders the view into the target
 * @returns {Promise<Blob>}
 */
export async function exportPNG(gl, draw, width, height) {
  const target = createFloatTarget(gl, width, height);
  let floats;
  try {
    draw(target, width, height);
    floats = target.read();
  } finally {
    target.dispose();
  }
  // GL rows run bottom up, PNG rows top down; colours in [0, 1] become bytes as the canvas rounds them.
  const bytes = new Uint8ClampedArray(width * height * 4);
  for (let row = 0; row < height; row++) {
    const from = (height - 1 - row) * width * 4;
    for (let n = 0; n < width * 4; n++) bytes[row * width * 4 + n] = Math.round(floats[from + n] * 255);
  }
  const canvas = new OffscreenCanvas(width, height);
  canvas.getContext('2d').putImageData(new ImageData(bytes, width, height), 0, 0);
  return canvas.convertToBlob({ type: 'image/png' });
}

/** Offers `blob` to the user as a download named `name`. */
export function download(blob, name) {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(blob);
  link.download = name;
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
}
