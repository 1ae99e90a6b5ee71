// The readouts' arithmetic and their use of EXT_disjoint_timer_query_webgl2, against a small
// stand-in for a context (SwiftShader, the browser tests' GPU, has no timer query).
import { expect, test } from 'vitest';
import { createReadouts } from '../playground/readouts.js';

const TIMER = { TIME_ELAPSED_EXT: 0x88bf, GPU_DISJOINT_EXT: 0x8fbb };

/** A context whose timer query reports `nanoseconds` on the second poll, and says whether it was disjoint. */
function fakeContext({ timer = true, nanoseconds = 2e6, disjoint = false } = {}) {
  const calls = [];
  let polls = 0;
  return {
    calls,
    QUERY_RESULT_AVAILABLE: 1,
    QUERY_RESULT: 2,
    RENDERER: 3,
    RGBA: 4,
    UNSIGNED_BYTE: 5,
    getExtension: (name) => (name === 'EXT_disjoint_timer_query_webgl2' && timer ? TIMER : null),
    getParameter: (p) => (p === TIMER.GPU_DISJOINT_EXT ? disjoint : 'Test GPU'),
    createQuery: () => ({}),
    beginQuery: (target) => calls.push(['begin', target]),
    endQuery: (target) => calls.push(['end', target]),
    deleteQuery: () => calls.push(['delete']),
    getQueryParameter: (query, p) => (p === 1 ? ++polls >= 2 : nanoseconds),
    readPixels: () => calls.push(['readPixels']),
  };
}

test('with a timer query: the GPU time of the draw gives M samples/s, once the result is in', () => {
  const element = { textContent: '' };
  const readouts = createReadouts(element);
  const gl = fakeContext();
  readouts.attach(gl);
  readouts.measure(() => gl.calls.push(['draw']), 1000, 500, 0);
  expect(gl.calls).toEqual([['begin', TIMER.TIME_ELAPSED_EXT], ['draw'], ['end', TIMER.TIME_ELAPSED_EXT]]);
  readouts.poll(1000, 500, 10);
  expect(element.textContent).toContain('waiting for a draw');
  readouts.poll(1000, 500, 20);
  expect(element.textContent).toBe('WebGL2 · Test GPU\n1000×500 px · frame still (draws on change)\n2.00 ms → 250.0 M samples/s (GPU timer query)');
});

test('a disjoint timing is dropped, not shown', () => {
  const element = { textContent: '' };
  const readouts = createReadouts(element);
  readouts.attach(fakeContext({ disjoint: true }));
  readouts.measure(() => {}, 10, 10, 0);
  readouts.poll(10, 10, 1);
  readouts.poll(10, 10, 2);
  expect(element.textContent).not.toContain('M samples/s');
});

test('without a timer query: a wall-clock timing, waited for with readPixels, and it says so', () => {
  const element = { textContent: '' };
  const readouts = createReadouts(element);
  const gl = fakeContext({ timer: false });
  readouts.attach(gl);
  readouts.measure(() => gl.calls.push(['draw']), 100, 100, 0);
  expect(gl.calls).toEqual([['draw'], ['readPixels']]);
  expect(element.textContent).toMatch(/ms → [\d.]+ M samples\/s \(wall clock: no EXT_disjoint_timer_query_webgl2 here\)$/);
});

test('frame time: the smoothed interval of draws in a row; still once they stop', () => {
  const element = { textContent: '' };
  const readouts = createReadouts(element);
  readouts.attach(fakeContext({ timer: false }));
  for (let frame = 0; frame < 40; frame++) readouts.measure(() => {}, 10, 10, frame * 20);
  expect(element.textContent).toMatch(/frame 20\.0 ms/);
  readouts.poll(10, 10, 39 * 20 + 300);
  expect(element.textContent).toMatch(/frame still/);
});
