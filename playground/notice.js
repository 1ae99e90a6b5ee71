// A notice over the top of the page for something the user should read: a link whose hash
// had problems, an export that failed. It stays until dismissed, or, when given a time,
// until that time has passed; a newer notice replaces it.

/** @param {HTMLElement} box the #notice element of index.html */
export function createNotice(box) {
  const text = box.querySelector('#notice-text');
  let timer = null;
  const hide = () => {
    box.hidden = true;
    clearTimeout(timer);
  };
  box.querySelector('#notice-close').addEventListener('click', hide);

  return {
    /** Shows `message`; with `ms`, hides it after that long. */
    show(message, ms = null) {
      clearTimeout(timer);
      text.textContent = message;
      box.hidden = false;
      if (ms !== null) timer = setTimeout(hide, ms);
    },
    hide,
  };
}
