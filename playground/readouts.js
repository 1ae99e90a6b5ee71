// The readouts: the GPU's name, the frame time, and the draw's throughput in M samples/s.
// The throughput comes from EXT_disjoint_timer_query_webgl2 (GPU time of the draw alone)
// where the browser offers it; elsewhere from the wall clock of a draw that is waited for
// with a one-pixel readPixels, which the readout says.

/** @param {HTMLElement} element */
export function createReadouts(element) {
  let gl = null;
  let timer = null; // the extension, or null
  let pending = null; // { query, samples } of a timed draw whose result has not come
  let frameMs = null;
  let lastDrawAt = null;
  let throughput = 'waiting for a draw';
  let renderer = '';

  /** Draw time → "12.3 ms → 45.6 M samples/s". */
  const rate = (ms, samples) => `${ms.toFixed(2)} ms → ${(samples / ms / 1e3).toFixed(1)} M samples/s`;

  function show(width, height) {
    const frame = frameMs === null ? 'still (draws on change)' : `${frameMs.toFixed(1)} ms`;
    element.textContent = [renderer, `${width}×${height} px · frame ${frame}`, throughput].join('\n');
  }

  return {
    /** Takes a (new or restored) context: the timer query objects of a lost one are gone. */
    attach(context) {
      gl = context;
      timer = gl.getExtension('EXT_disjoint_timer_query_webgl2');
      pending = null;
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      renderer = `WebGL2 · ${info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER)}`;
    },

    /** Times one draw of width × height samples. */
    measure(draw, width, height, now) {
      frameMs = lastDrawAt !== null && now - lastDrawAt < 250 ? (frameMs ?? now - lastDrawAt) * 0.8 + (now - lastDrawAt) * 0.2 : null;
      lastDrawAt = now;
      const samples = width * height;
      if (timer && !pending) {
        const query = gl.createQuery();
        gl.beginQuery(timer.TIME_ELAPSED_EXT, query);
        draw();
        gl.endQuery(timer.TIME_ELAPSED_EXT);
        pending = { query, samples };
      } else if (timer) {
        draw();
      } else {
        const start = performance.now();
        draw();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
        throughput = `${rate(performance.now() - start, samples)} (wall clock: no EXT_disjoint_timer_query_webgl2 here)`;
      }
      show(width, height);
    },

    /** Collects a finished timer query, and notices when drawing has stopped; call once a frame. */
    poll(width, height, now) {
      if (frameMs !== null && now - lastDrawAt > 250) {
        frameMs = null;
        show(width, height);
      }
      if (!pending || !gl.getQueryParameter(pending.query, gl.QUERY_RESULT_AVAILABLE)) return;
      const disjoint = gl.getParameter(timer.GPU_DISJOINT_EXT);
      if (!disjoint) throughput = `${rate(gl.getQueryParameter(pending.query, gl.QUERY_RESULT) / 1e6, pending.samples)} (GPU timer query)`;
      gl.deleteQuery(pending.query);
      pending = null;
      show(width, height);
    },
  };
}
