// Where the noise lies on a target: the settings' centre and cell size in CSS pixels,
// turned into the renderer's scale and offset for a target of so many pixels; and the
// pan and zoom that the pointer gestures make.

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
  return { x: x - dx / cell, y: y + dy / cell };
}

/**
 * The cell size and centre after zooming by `factor` about the point (px, py), in CSS
 * pixels from the canvas centre: the noise under that point stays under it.
 */
export function zoomAbout({ cell, x, y }, factor, px, py, [minCell, maxCell]) {
  const next = Math.min(Math.max(cell * factor, minCell), maxCell);
  return { cell: next, x: x + px / cell - px / next, y: y - py / cell + py / next };
}
