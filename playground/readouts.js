// The readouts panel's text: the GPU, the canvas and frame time, the steady-state draw
// time and throughput with the timer that measured it, and the octaves a fractal sum drew.
import { TIMER_EXTENSION } from './draw-timer.js';
import { MIN_CELL_PIXELS } from './features.js';

/** A time in ms with three significant figures or so. */
export const formatMs = (ms) => ms.toFixed(ms >= 100 ? 0 : ms >= 10 ? 1 : 2);

/** What each way of timing is, as the readout says it. */
export const TIMERS = {
  'timer query': `${TIMER_EXTENSION} (GPU time)`,
  'wall clock': 'wall clock, idle GPU to a 1-pixel readPixels (no timer query here)',
};

/**
 * @param {{ renderer: string, width: number, height: number, frameMs: number | null, method: string,
 *   timing: { median: number, low: number, high: number, count: number, samples: number } | null,
 *   drawing: string, octaves: string[] }} state drawing: what is drawn, for "measuring …";
 *   octaves: a note per fractal sum that drew fewer octaves than asked
 * @returns {string}
 */
export function readoutText({ renderer, width, height, frameMs, method, timing, drawing, octaves }) {
  const frame = frameMs === null ? 'still (draws on change)' : `${formatMs(frameMs)} ms (${(1000 / frameMs).toFixed(1)} fps)`;
  const draw = timing
    ? `draw ${formatMs(timing.median)} ms (median of ${timing.count}${timing.count > 1 ? `, ${formatMs(timing.low)} to ${formatMs(timing.high)}` : ''}) → ${(timing.samples / timing.median / 1e3).toFixed(1)} M samples/s`
    : `draw: timing ${drawing}…`;
  return [
    `WebGL2 · ${renderer}`,
    `${width}×${height} px · frame ${frame}`,
    draw,
    `timer: ${TIMERS[method]}; compiling not counted`,
    ...octaves.map((note) => `${note} (finer cells than ${MIN_CELL_PIXELS} px only alias)`),
  ].join('\n');
}
