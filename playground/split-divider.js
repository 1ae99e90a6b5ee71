// The A | B view's divider: a line over the canvas where B starts, dragged to move it, and
// the two noises' names at the top of their halves (A − B names both). HTML over the
// canvas, not pixels in it, so the picture stays exactly the noises'.

/** What a noise is called on its label: function, output, and a fractal sum if any. */
const labelOf = ({ variant, output, fractal, warp }) => [variant, output, fractal !== 'none' ? fractal : '', warp > 0 ? `warp ${warp}` : ''].filter(Boolean).join(' · ');

/**
 * @param {HTMLElement} overlay the #compare element of index.html
 * @param {(fraction: number) => void} moved called with the new split while dragging
 */
export function createSplitDivider(overlay, moved) {
  const line = overlay.querySelector('#divider');
  const labelA = overlay.querySelector('#label-a');
  const labelB = overlay.querySelector('#label-b');

  line.addEventListener('pointerdown', (event) => {
    line.setPointerCapture(event.pointerId);
    event.preventDefault();
  });
  line.addEventListener('pointermove', (event) => {
    if (!line.hasPointerCapture(event.pointerId)) return;
    const box = overlay.getBoundingClientRect();
    moved((event.clientX - box.left) / box.width);
  });

  return {
    /** Shows the overlay for `settings`' view. */
    update(settings) {
      const split = settings.mode === 'split';
      overlay.hidden = !(split || settings.mode === 'difference');
      line.hidden = !split;
      line.style.left = `${100 * settings.split}%`;
      labelA.textContent = split ? `A: ${labelOf(settings)}` : `A − B: ${labelOf(settings)} − ${labelOf(settings.b)}`;
      labelB.textContent = `B: ${labelOf(settings.b)}`;
      labelB.hidden = !split;
      labelB.style.left = `calc(${100 * settings.split}% + 8px)`;
    },
  };
}
