// The playground's settings and view arithmetic, in Node: the URL hash stores every setting
// exactly and rejects what it cannot use; pan and zoom move the noise as the pointer does.
import { expect, test } from 'vitest';
import { outputsOf, ramps, catalogue } from '../src/index.js';
import { clampToLimits, defaults, drawable, hashFromSettings, limits, settingsFromHash } from '../playground/settings.js';
import { pan, viewTransform, zoomAbout } from '../playground/view.js';

test('a hash reads back as the settings it was written from, numbers exactly', () => {
  const settings = { ...defaults, variant: 'cellular3D', output: 'F2-F1', jitter: 0.3, cell: 75.27898490352811, x: -1 / 3, y: 1e5 + 0.1, z: 0.6375000000000001, play: true, ramp: 'magma', invert: true, contrast: 2.5, resolution: 0.5 };
  expect(settingsFromHash(hashFromSettings(settings))).toEqual({ settings, ignored: [] });
});

test('every function, each with every output it can show, and every ramp is a choice the hash accepts', () => {
  for (const variant of drawable) {
    for (const output of outputsOf(variant)) {
      const { settings, ignored } = settingsFromHash(hashFromSettings({ ...defaults, variant, output }));
      expect([settings.variant, settings.output, ignored]).toEqual([variant, output, []]);
    }
  }
  for (const ramp of Object.keys(ramps)) expect(settingsFromHash(hashFromSettings({ ...defaults, ramp })).settings.ramp).toBe(ramp);
});

test('an output the function cannot show falls back to its first output, and is named', () => {
  const { settings, ignored } = settingsFromHash('#variant=cellular2DEdge&output=F2');
  expect([settings.output, ignored]).toEqual([outputsOf('cellular2DEdge')[0], ['output']]);
});

test('unknown names, out-of-range or malformed numbers are ignored and named', () => {
  const { settings, ignored } = settingsFromHash('#variant=perlin&jitter=1.5&cell=&contrast=abc&invert=yes&colour=red&x=7');
  expect(ignored).toEqual(['variant', 'jitter', 'cell', 'contrast', 'invert', 'colour']);
  expect(settings).toEqual({ ...defaults, x: 7 });
});

test('a link without jitter gets its function\'s default jitter', () => {
  expect(settingsFromHash('#variant=cellular2x2').settings.jitter).toBe(catalogue.cellular2x2.defaultJitter);
  expect(settingsFromHash('#variant=cellular2x2&jitter=1').settings.jitter).toBe(1);
});

test('the view puts the centre at the middle of the target, cell CSS pixels to a unit', () => {
  const { scale, offset } = viewTransform({ cell: 50, x: 3, y: -2 }, 800, 600, 2);
  expect(scale).toBe(1 / 100);
  expect(offset[0] + 400 * scale).toBeCloseTo(3, 12);
  expect(offset[1] + 300 * scale).toBeCloseTo(-2, 12);
});

test('panning moves the noise with the pointer; zooming keeps the noise under the pointer', () => {
  const start = { cell: 40, x: 1, y: 2 };
  // Noise coordinate at (px, py) CSS pixels from the centre (y down on screen).
  const under = ({ cell, x, y }, px, py) => [x + px / cell, y - py / cell];
  const moved = { ...start, ...pan(start, 30, -10) };
  expect(under(moved, 30, -10)[0]).toBeCloseTo(under(start, 0, 0)[0], 12);
  expect(under(moved, 30, -10)[1]).toBeCloseTo(under(start, 0, 0)[1], 12);

  const zoomed = { ...start, ...zoomAbout(start, 1.7, -120, 55, limits.cell) };
  expect(zoomed.cell).toBeCloseTo(68, 12);
  expect(under(zoomed, -120, 55)[0]).toBeCloseTo(under(start, -120, 55)[0], 12);
  expect(under(zoomed, -120, 55)[1]).toBeCloseTo(under(start, -120, 55)[1], 12);
  expect(zoomAbout(start, 1e6, 0, 0, limits.cell).cell).toBe(limits.cell[1]);
});

test('clamping brings typed numbers back into range and leaves the rest', () => {
  const settings = { ...defaults, jitter: 3, cell: 1, x: -5e6, contrast: 2 };
  clampToLimits(settings);
  expect(settings).toEqual({ ...defaults, jitter: 1, cell: limits.cell[0], x: limits.x[0], contrast: 2 });
});
