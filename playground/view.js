// Where the noise lies on a target: the settings' centre and cell size in CSS pixels,
// turned into the renderer's scale and offset for a target of so many pixels; and the
// pan and zoom that the pointer gestures make. Gestures give tidy numbers (a centre to a
// small fraction of a pixel, a cell size to 1/100 pixel), so the URL and the fields show
// "x=1.25", not "x=1.2500000000000002".

/** `value` rounded to a multiple of `step`, a power of ten, without binary leftovers. */
export function tidy(value, step) {
  const decimals = Math.max(0, -Math.floor(Math.log10(step)));
  return Number((Math.round(value / step) * step).toFixed(decimals));
}

/** The step a centre coordinate is kept to at `cell` CSS pixels per unit: a power of ten under 1/16 CSS pixel. */
export const centreStep = (cell) => 10 ** Math.floor(Math.log10(1 / (16 * cell)));

/** The step the cell size is kept to, in CSS pixels. */
export const CELL_STEP = 0.01;

/**
 * The renderer's { scale, offset } that show the settings' view on a width × height pixel
 * target, at `pixelsPerCss` target pixels per CSS pixel (devicePixelRatio × resolution on
 * the canvas; more for a larger export of the same view).
 */
export function viewTransform({ cell, x, y }, width, height, pixelsPerCss) {
  const scale = 1 / (cell * pixelsPerCss);
  return { scale, offset: [x - (width / 2) * scale, y - (height / 2) * scale] };
}

/** The centre after dragging the picture by (dx, dy) CSS pixels (y down on screen, up in noise). */
export function pan({ cell, x, y }, dx, dy) {
  const step = centreStep(cell);
  return { x: tidy(x - dx / cell, step), y: tidy(y + dy / cell, step) };
}

/**
 * The cell size and centre after zooming by `factor` about the point (px, py), in CSS
 * pixels from the canvas centre: the noise under that point stays under it (to the
 * rounding of the tidy numbers).
 */
export function zoomAbout({ cell, x, y }, factor, px, py, [minCell, maxCell]) {
  const next = tidy(Math.min(Math.max(cell * factor, minCell), maxCell), CELL_STEP);
  const step = centreStep(next);
  return { cell: next, x: tidy(x + px / cell - px / next, step), y: tidy(y - py / cell + py / next, step) };
}
