// What each control means, for its tooltip and the help overlay. A function's tooltip is
// written from its catalogue entry, so a new function explains itself; the outputs and
// settings are described here, and a test checks that every output has its line.
import { catalogue, pointCount } from '../src/index.js';
import { MIN_CELL_PIXELS } from './features.js';

/** What each output mapping shows. */
export const outputMeanings = Object.freeze({
  F1: 'F1: the distance from the pixel to the nearest feature point (one point per cell); 0 at the points',
  F2: 'F2: the distance to the second-nearest feature point',
  F3: 'F3: the distance to the third-nearest feature point (the F3 functions)',
  'F2-F1': 'F2 − F1: 0 on the border between two cells, largest near the points: cell walls',
  'F1*F2': 'F1 × F2: the two distances multiplied, dark at the points',
  value: 'the function\'s one value: the distance to the border of the Voronoi cell (edge functions), smooth F1, or the n-sphere radius',
  'cell value': 'a value in [0, 1) fixed per cell, from its hash: one flat shade per cell',
  shaded: 'F1 as a height field lit from the upper left through its analytic gradient (lighting, so the grey ramp suits it)',
});

/** A function's tooltip, from the catalogue. */
export function functionMeaning(name) {
  const { dimension, block, hash, defaultJitter, returns, role } = catalogue[name];
  const side = block.to - block.from + 1;
  const search = Array(dimension).fill(side).join('×');
  const parts = [
    `${name}: ${dimension}D P, a ${search} search${block.quadrant ? ' picked by quadrant' : ''} (${pointCount(name)} feature points)`,
    hash === 'pcg3d' ? 'pcg3d integer hash (no 289-cell repeat)' : 'mod-289 permutation hash',
    `default jitter ${Number(defaultJitter.toFixed(4))}`,
    `returns ${returns}`,
  ];
  if (role === 'brute force') parts.push('a wide search for measuring: its F1 and F2 are the true ones');
  return parts.join('; ');
}

/** What each other setting does. */
export const settingMeanings = Object.freeze({
  variant: 'the GLSL function drawn',
  output: 'how the function\'s result becomes one value',
  jitter: 'how far each feature point moves from its cell\'s anchor, as a fraction of the most its layout allows; 0: a regular grid',
  configurable: 'draw the function\'s configurable form (cellularPeriodic…), which takes a period, a seed and, where its formula allows, a metric',
  metric: 'the distance measure of the configurable form, chosen when the shader is built',
  minkowski: 'the exponent p of the Minkowski metric: 1 is Manhattan, 2 Euclidean, and it tends to Chebyshev as p grows',
  smoothness: 'smooth F1\'s smoothness: 0 is F1 itself, 1 rounds off the creases where two points are equally near',
  periodX: 'the tile width in cells; 289, the hash\'s own repeat, is untiled',
  periodY: 'the tile height in cells',
  periodZ: 'the tile depth in cells (3D): a z period loops an animation',
  periodW: 'the w period in cells (4D): a w period loops an animation in w',
  seed: 'one of the hash\'s 17 uncorrelated seeds',
  intSeed: 'any 32-bit integer: each its own pattern, uncorrelated with every other (the integer-hash functions)',
  fractal: 'a weighted sum of octaves of the output: fbm, or ridged ((1 − v)² per octave)',
  octaves: `octaves summed; one whose cells would be under ${MIN_CELL_PIXELS} px wide is not drawn (it would only alias)`,
  lacunarity: 'the frequency factor from one octave to the next',
  gain: 'the weight factor from one octave to the next',
  warp: 'domain warp in noise units: the value is read at P moved by the value itself read at two far places; 0: off (costs three values per pixel)',
  cell: 'CSS pixels per noise unit (one cell)',
  x: 'the noise coordinate at the centre of the view',
  y: 'the noise coordinate at the centre of the view',
  z: 'the z coordinate of the 3D and 4D functions (3D: time, when playing)',
  w: 'the w coordinate of the 4D functions (time, when playing: 3D noise that changes in place)',
  play: 'move through z (4D: through w)',
  speed: 'z (4D: w) units per second while playing',
  ramp: 'the colour ramp: grey or one of matplotlib\'s perceptual ramps',
  contrast: 'the value\'s contrast about the middle of the ramp',
  invert: 'turn the ramp over',
  normalise: 'levels from the view\'s own lowest and highest value (A − B: symmetric about 0)',
  resolution: 'canvas pixels per device pixel: lower is faster',
  mode: 'A alone, A and B side by side, A − B, or A as a lit height map',
  split: 'where B starts, as a fraction of the width (drag the line)',
  yaw: 'the height map\'s turn about the vertical, in degrees (drag)',
  pitch: 'the height map\'s view angle above the ground, in degrees (drag)',
  relief: 'the height of the highest level, as a fraction of the map\'s depth',
});
