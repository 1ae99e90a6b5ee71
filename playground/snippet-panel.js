// The snippet panel: the GLSL that reproduces the current view, ready to paste, and a copy
// button. The text comes from the library's viewSnippetSource, built from glsl/'s pieces.
import { viewSnippetSource } from '../src/index.js';

/** @param {HTMLElement} panel the #snippet section of index.html */
export function createSnippetPanel(panel) {
  const code = panel.querySelector('#snippet-code');
  const note = panel.querySelector('#snippet-note');
  const copy = panel.querySelector('#snippet-copy');

  copy.addEventListener('click', async () => {
    try {
      await navigator.clipboard.writeText(code.textContent);
      copy.textContent = 'Copied';
    } catch {
      // No clipboard (an insecure origin, or permission refused): select it for Ctrl+C.
      getSelection().selectAllChildren(code);
      copy.textContent = 'Selected: press Ctrl+C';
    }
    setTimeout(() => (copy.textContent = 'Copy'), 1500);
  });
  panel.querySelector('#snippet-close').addEventListener('click', () => (panel.hidden = true));

  return {
    get open() {
      return !panel.hidden;
    },
    toggle() {
      panel.hidden = !panel.hidden;
    },
    /** Shows the snippet of `view` (settings plus scale and offset) for a width × height target. */
    update(view, width, height) {
      const text = viewSnippetSource(view);
      if (code.textContent !== text) code.textContent = text;
      note.textContent = `GLSL ES 3.00 fragment shader of this view on a ${width}×${height} pixel target: draw one full-screen triangle.`;
    },
  };
}
