// Renders an image in horizontal strips, bottom strip first, through a backend (GL or
// CPU) that turns one strip into values. Between strips it reports progress and yields,
// so a large image shows it is alive and Ctrl-C stops it at once.

const STRIP_PIXELS = 2 ** 18;
const PROGRESS_PIXELS = 2 ** 20;

/**
 * The strips of a width × height image. A strip's pixel (i, j) is the noise at
 * P = (i + 0.5, j + 0.5) × scale + offset: the GLSL helper's formula, so both backends
 * feed the function the same float32 points.
 * @param {{ width: number, height: number, scale: number, offset: number[] }} options
 */
export function strips({ width, height, scale, offset }) {
  const rows = Math.max(1, Math.min(height, Math.floor(STRIP_PIXELS / width)));
  const list = [];
  for (let bottom = 0; bottom < height; bottom += rows) {
    list.push({ bottom, rows: Math.min(rows, height - bottom), offset: [offset[0], offset[1] + bottom * scale] });
  }
  return list;
}

/** Values per pixel: one, or red, green and blue through a colour ramp. */
export const channelsOf = ({ ramp }) => (ramp ? 3 : 1);

/**
 * All values of the image, top row first (as PNG stores them), `channelsOf(options)` a pixel.
 * @param {{ width: number, height: number, scale: number, offset: number[], quiet: boolean, ramp: string | null }} options
 * @param {{ renderStrip: (strip: { rows: number, offset: number[] }) => Float32Array }} backend
 *   returns a strip's values, bottom row first
 * @param {(text: string) => void} log
 */
export async function bake(options, backend, log) {
  const { height } = options;
  const width = options.width * channelsOf(options);
  const image = new Float32Array(width * height);
  const showProgress = !options.quiet && width * height > PROGRESS_PIXELS;
  let shown = 0;
  for (const strip of strips(options)) {
    const values = backend.renderStrip(strip);
    for (let j = 0; j < strip.rows; j++) {
      const row = height - 1 - (strip.bottom + j);
      image.set(values.subarray(j * width, (j + 1) * width), row * width);
    }
    const percent = Math.floor((100 * (strip.bottom + strip.rows)) / height);
    if (showProgress && percent >= shown + 10) {
      shown = percent - (percent % 10);
      log(`${percent}% (${strip.bottom + strip.rows} of ${height} rows)`);
    }
    await new Promise((done) => setImmediate(done));
  }
  return image;
}
