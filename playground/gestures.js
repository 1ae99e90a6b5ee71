// Pointer gestures on the canvas: drag with one pointer to pan, pinch with two or turn the
// wheel to zoom. Reports motion in CSS pixels; what it does to the view is view.js's work.

/**
 * @param {HTMLElement} element
 * @param {{ pan: (dx: number, dy: number) => void, zoom: (factor: number, px: number, py: number) => void }} on
 *   px, py: the zoom's fixed point in CSS pixels from the element's centre
 */
export function listenForGestures(element, on) {
  const pointers = new Map(); // pointerId -> last { x, y } in client pixels
  const fromCentre = (clientX, clientY) => {
    const box = element.getBoundingClientRect();
    return [clientX - box.left - box.width / 2, clientY - box.top - box.height / 2];
  };

  element.addEventListener('pointerdown', (event) => {
    element.setPointerCapture(event.pointerId);
    pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
  });
  element.addEventListener('pointermove', (event) => {
    const last = pointers.get(event.pointerId);
    if (!last) return;
    const now = { x: event.clientX, y: event.clientY };
    if (pointers.size === 1) {
      on.pan(now.x - last.x, now.y - last.y);
    } else if (pointers.size === 2) {
      // Pinch: the pair's spread sets the zoom, the moving finger's half-way shift pans.
      const other = [...pointers].find(([id]) => id !== event.pointerId)[1];
      const before = Math.hypot(last.x - other.x, last.y - other.y);
      const after = Math.hypot(now.x - other.x, now.y - other.y);
      on.pan((now.x - last.x) / 2, (now.y - last.y) / 2);
      if (before > 0 && after > 0) on.zoom(after / before, ...fromCentre((now.x + other.x) / 2, (now.y + other.y) / 2));
    }
    pointers.set(event.pointerId, now);
  });
  const release = (event) => pointers.delete(event.pointerId);
  element.addEventListener('pointerup', release);
  element.addEventListener('pointercancel', release);

  element.addEventListener(
    'wheel',
    (event) => {
      event.preventDefault();
      // Lines and pages are about 16 and 400 pixels; a 100-pixel notch zooms by about 1.16.
      const pixels = event.deltaY * (event.deltaMode === 1 ? 16 : event.deltaMode === 2 ? 400 : 1);
      on.zoom(Math.exp(-pixels * 0.0015), ...fromCentre(event.clientX, event.clientY));
    },
    { passive: false },
  );
}
