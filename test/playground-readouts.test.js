// The draw timer, the frame clock and the readout text, against a small stand-in for a
// context whose timer query reports a known time: the figure is the median of the frames'
// draws but the first, belongs to what it measured, and a slow frame reads as slow, not as still.
import { expect, test } from 'vitest';
import { createDrawTimer, KEPT_SAMPLES, STILL_BUDGET_MS, TIMER_EXTENSION, WANTED_SAMPLES } from '../playground/draw-timer.js';
import { createFrameClock } from '../playground/frame-clock.js';
import { MIN_CELL_PIXELS } from '../playground/features.js';
import { formatMs, readoutText, TIMERS } from '../playground/readouts.js';

const TIMER = { TIME_ELAPSED_EXT: 0x88bf, GPU_DISJOINT_EXT: 0x8fbb };

/** A context whose timer queries report the next of `nanoseconds`, each available on the poll after it ended. */
function fakeContext({ timer = true, nanoseconds = [], disjoint = false } = {}) {
  const calls = [];
  const times = [...nanoseconds];
  return {
    calls,
    QUERY_RESULT_AVAILABLE: 1,
    QUERY_RESULT: 2,
    RGBA: 3,
    UNSIGNED_BYTE: 4,
    FLOAT: 5,
    FRAMEBUFFER: 6,
    COLOR_BUFFER_BIT: 7,
    TEXTURE_2D: 8,
    getExtension: (name) => (name === TIMER_EXTENSION && timer ? TIMER : null),
    getParameter: (p) => (p === TIMER.GPU_DISJOINT_EXT ? disjoint : null),
    createQuery: () => ({ ns: times.shift(), ended: false }),
    beginQuery: (target) => calls.push(['begin', target]),
    endQuery: (target) => calls.push(['end', target]),
    deleteQuery: () => calls.push(['delete']),
    getQueryParameter: (query, p) => (p === 1 ? query.ns !== undefined : query.ns),
    readPixels: () => calls.push(['readPixels']),
    clear: () => calls.push(['clear']),
    bindFramebuffer: () => {},
    createTexture: () => ({}),
    bindTexture: () => {},
    texStorage2D: () => {},
    texParameteri: () => {},
    createFramebuffer: () => ({}),
    framebufferTexture2D: () => {},
  };
}

const target = { framebuffer: {}, readType: 5 };

test('with a timer query: the GPU time of the draws, the median over the frames but the first, once their results are in', () => {
  // The first, 40 ms, still holds part of a compile; the others are steady, one of them stalled.
  const gl = fakeContext({ nanoseconds: [40e6, 2e6, 4e6, 3e6, 9e6, 2.5e6] });
  const timer = createDrawTimer();
  timer.attach(gl);
  expect(timer.method).toBe('timer query');
  for (let frame = 0; frame < 6; frame++) timer.time('view', 1000 * 500, () => (gl.calls.push(['draw']), target));
  expect(gl.calls.slice(0, 3)).toEqual([['begin', TIMER.TIME_ELAPSED_EXT], ['draw'], ['end', TIMER.TIME_ELAPSED_EXT]]);
  expect(timer.result('view')).toBe(null); // nothing read yet
  timer.poll();
  expect(timer.result('view')).toEqual({ median: 3, low: 2, high: 9, count: 5, samples: 500_000, times: [2, 4, 3, 9, 2.5] });
  const text = readoutText({ renderer: 'Test GPU', width: 1000, height: 500, frameMs: null, method: timer.method, timing: timer.result('view'), drawing: 'cellular2D F1', octaves: [] });
  expect(text).toBe(`WebGL2 · Test GPU\n1000×500 px · frame still (draws on change)\ndraw 3.00 ms (median of 5, 2.00 to 9.00) → ${(500_000 / 3 / 1e3).toFixed(1)} M samples/s\ntimer: ${TIMERS['timer query']}; compiling not counted`);
});

test('a figure belongs to what it measured: another key starts afresh, and late results of the old one are dropped', () => {
  const gl = fakeContext({ nanoseconds: [5e6, 6e6, 1e6, 2e6] });
  const timer = createDrawTimer();
  timer.attach(gl);
  timer.time('cellular2D', 100, () => target);
  timer.time('cellular2D', 100, () => target);
  timer.time('cellular2DGrad', 100, () => target);
  timer.time('cellular2DGrad', 100, () => target);
  timer.poll();
  expect(timer.result('cellular2D')).toBe(null);
  expect(timer.result('cellular2DGrad').times).toEqual([2]);
});

test('a disjoint timing is dropped, not shown', () => {
  const timer = createDrawTimer();
  timer.attach(fakeContext({ nanoseconds: [1e6, 1e6], disjoint: true }));
  timer.time('view', 100, () => target);
  timer.time('view', 100, () => target);
  timer.poll();
  expect(timer.result('view')).toBe(null);
});

test('without a timer query: an idle GPU first (a cleared pixel read back), then the draws, waited for with readPixels', () => {
  const gl = fakeContext({ timer: false });
  const timer = createDrawTimer();
  timer.attach(gl);
  expect(timer.method).toBe('wall clock');
  timer.time('view', 100, () => (gl.calls.push(['draw']), target));
  expect(gl.calls).toEqual([['clear'], ['readPixels'], ['draw'], ['readPixels']]);
  expect(timer.result('view')).toBe(null); // the first is dropped
  timer.time('view', 100, () => target);
  expect(timer.result('view').count).toBe(1);
});

test('standing still, the view draws again until it has WANTED_SAMPLES or has spent STILL_BUDGET_MS', () => {
  const timer = createDrawTimer();
  timer.attach(fakeContext({ timer: false }));
  expect(timer.wantsMore('view')).toBe(true);
  for (let n = 0; n < WANTED_SAMPLES + 1; n++) {
    expect(timer.wantsMore('view')).toBe(true);
    timer.time('view', 100, () => target);
  }
  expect(timer.wantsMore('view')).toBe(false);
  expect(timer.result('view').count).toBe(WANTED_SAMPLES);
  // A slow draw: the budget ends it early.
  timer.time('slow', 100, () => target);
  timer.record('slow', STILL_BUDGET_MS);
  expect(timer.wantsMore('slow')).toBe(false);
  // The median is over the latest KEPT_SAMPLES.
  for (let n = 0; n < KEPT_SAMPLES + 5; n++) timer.record('slow', 10);
  expect(timer.result('slow')).toMatchObject({ median: 10, count: KEPT_SAMPLES });
});

test('frame time: the mean interval of frames that drew one after another, however long; still once a frame draws nothing', () => {
  const clock = createFrameClock();
  expect(clock.ms).toBe(null);
  // Slow frames, 900 ms apart: read as 900 ms, not as "still" nor as a smoothed 66.7 ms.
  for (let frame = 0; frame < 6; frame++) clock.drew(frame * 900);
  expect(clock.ms).toBe(900);
  clock.idle();
  expect(clock.ms).toBe(null);
  for (let frame = 0; frame < 40; frame++) clock.drew(10_000 + frame * 20);
  expect(clock.ms).toBeCloseTo(20, 9);
  const text = readoutText({ renderer: 'R', width: 1, height: 1, frameMs: 900, method: 'wall clock', timing: null, drawing: 'cellular3D F1', octaves: ['the fbm sum: 5 of 12 octaves drawn'] });
  expect(text.split('\n').slice(1)).toEqual([
    `1×1 px · frame ${formatMs(900)} ms (${(1000 / 900).toFixed(1)} fps)`,
    'draw: timing cellular3D F1…',
    `timer: ${TIMERS['wall clock']}; compiling not counted`,
    `the fbm sum: 5 of 12 octaves drawn (finer cells than ${MIN_CELL_PIXELS} px only alias)`,
  ]);
});
