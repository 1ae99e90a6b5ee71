// Steady-state time of the view's noise draws. With EXT_disjoint_timer_query_webgl2 the GPU
// times them itself (TIME_ELAPSED around the draws, read a frame or more later); without it,
// the wall clock from an idle GPU to a 1-pixel readPixels that waits for the last draw.
// "Idle" is a 1-pixel clear read back: Chromium's finish() does not wait for the GPU (a
// program compiled on its warm-up draw still landed in the next timing). Compiling is not in
// it: ANGLE compiles on a program's first draw, so the caller draws each new program once,
// untimed, before timing it; and the first timed draw of each key is dropped too, since with
// the timer query on SwiftShader it still carried part of the compile (182 ms against a
// steady 40 for a 4-octave fBm). Samples are kept per key (the programs, octaves and size
// being drawn), so a figure never outlives what it measured, and the readout shows their
// median: on a shared machine one stalled frame would pull a mean far off.

import { createTarget } from './targets.js';

/** Samples the view gathers while it stands still, redrawing the same picture to time it. */
export const WANTED_SAMPLES = 5;

/** How much drawing time, in ms, standing still may spend on gathering them. */
export const STILL_BUDGET_MS = 3000;

/** The most samples the median is taken over: the latest ones. */
export const KEPT_SAMPLES = 10;

export const TIMER_EXTENSION = 'EXT_disjoint_timer_query_webgl2';

export function createDrawTimer() {
  let gl = null;
  let ext = null;
  let pending = []; // [{ query, key }] timer queries not yet read
  let current = null; // { key, samples, times: [], dropped: false }
  let sink = null; // a 1×1 target whose read-back waits for everything queued before it

  /** Waits until the GPU has done every command given so far. */
  const drain = () => {
    gl.bindFramebuffer(gl.FRAMEBUFFER, sink.framebuffer);
    gl.clear(gl.COLOR_BUFFER_BIT);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  };

  return {
    /** Takes a (new or restored) context: the queries of a lost one are gone. */
    attach(context) {
      gl = context;
      ext = gl.getExtension(TIMER_EXTENSION);
      sink = ext ? null : createTarget(gl, 'rgba8', 1, 1);
      pending = [];
      current = null;
    },

    /** 'timer query' or 'wall clock': how draws are timed here. */
    get method() {
      return ext ? 'timer query' : 'wall clock';
    },

    /**
     * Runs `draw` and times it as one sample of `key`, `samples` pixels in all.
     * @param {string} key what is drawn: a sample counts only towards the figure of its key
     * @param {number} samples
     * @param {() => import('./targets.js').Target} draw issues the draws; returns the target the
     *   last one wrote (the wall clock reads a pixel of it)
     */
    time(key, samples, draw) {
      if (current?.key !== key) current = { key, samples, times: [], dropped: false };
      if (ext) {
        const query = gl.createQuery();
        gl.beginQuery(ext.TIME_ELAPSED_EXT, query);
        draw();
        gl.endQuery(ext.TIME_ELAPSED_EXT);
        pending.push({ query, key });
        return;
      }
      drain(); // whatever was queued before is not these draws'
      const start = performance.now();
      const last = draw();
      gl.bindFramebuffer(gl.FRAMEBUFFER, last.framebuffer);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, last.readType, last.readType === gl.FLOAT ? new Float32Array(4) : new Uint8Array(4));
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      this.record(key, performance.now() - start);
    },

    /** Adds one timing of `key`, in ms; the first of each key is dropped. */
    record(key, ms) {
      if (current?.key !== key) return;
      if (!current.dropped) {
        current.dropped = true;
        return;
      }
      current.times.push(ms);
      if (current.times.length > KEPT_SAMPLES) current.times.shift();
    },

    /** Reads the timer queries that have finished; call once a frame. A disjoint period spoils every one in flight. */
    poll() {
      if (!ext || pending.length === 0) return;
      if (gl.getParameter(ext.GPU_DISJOINT_EXT)) {
        pending.forEach(({ query }) => gl.deleteQuery(query));
        pending = [];
        return;
      }
      while (pending.length && gl.getQueryParameter(pending[0].query, gl.QUERY_RESULT_AVAILABLE)) {
        const { query, key } = pending.shift();
        this.record(key, gl.getQueryParameter(query, gl.QUERY_RESULT) / 1e6);
        gl.deleteQuery(query);
      }
    },

    /** Whether the view, standing still on `key`, should draw again to time it. */
    wantsMore(key) {
      if (current?.key !== key) return true;
      const inFlight = pending.filter((p) => p.key === key).length;
      const spent = current.times.reduce((sum, t) => sum + t, 0);
      const coming = current.times.length + inFlight - (current.dropped ? 0 : 1); // the first in flight is dropped
      return coming < WANTED_SAMPLES && spent < STILL_BUDGET_MS && inFlight < 2;
    },

    /** The figure of `key`: { median, low, high, count, samples, times } in ms, or null while there is no sample. */
    result(key) {
      if (current?.key !== key || current.times.length === 0) return null;
      const { times, samples } = current;
      const sorted = [...times].sort((a, b) => a - b);
      const middle = sorted.length >> 1;
      const median = sorted.length % 2 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
      return { median, low: sorted[0], high: sorted.at(-1), count: times.length, samples, times: [...times] };
    },
  };
}
