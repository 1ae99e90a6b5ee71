// The bake command's --help: one screen, every function and mapping of this version named
// (the lists come from the catalogue and the tables, so a new one appears by itself).
import { catalogue, fractals, metrics } from '../catalogue.js';
import { outputs } from '../results.js';
import { defaults, limits } from '../limits.js';
import { ramps } from '../ramps.js';
import { MAX_SIDE } from './arguments.js';

const WIDTH = 80;
const INDENT = ' '.repeat(24);

// The function list is long: it runs under the option from a narrower margin, to stay on one screen.
const LIST_INDENT = ' '.repeat(4);

/** Names run into lines no wider than the screen, each line indented under its option. */
function wrapped(names, indent = INDENT) {
  const lines = [];
  let line = '';
  for (const name of names) {
    if (line && indent.length + line.length + 1 + name.length > WIDTH) {
      lines.push(indent + line);
      line = name;
    } else line = line ? `${line} ${name}` : name;
  }
  if (line) lines.push(indent + line);
  return lines.join('\n');
}

const quoted = (names) => names.map((name) => (name.includes(' ') ? `"${name}"` : name));

export function helpText() {
  return `Usage: webgl-cellular [options] FILE.png

Bakes cellular (Worley) noise into a PNG: grey, or colour through --ramp. Draws
with headless-gl (the optional npm package "gl", on an X display) when it can,
else with the CPU reference, which gives the same values.

  -f, --function NAME   what to draw (default cellular2D):
${wrapped(Object.keys(catalogue), LIST_INDENT)}
      --output NAME     what a pixel shows (default: F1, or value):
${wrapped(quoted(Object.keys(outputs)))}
  -s, --size N|WxH      pixels, up to ${MAX_SIDE} a side (default 512)
      --scale S         noise units per pixel, e.g. 0.02 or 1/32 (default 1/64)
      --offset X,Y      noise coordinate of the lower-left corner (default 0,0)
      --jitter J        feature point jitter in [${limits.jitter.min}, ${limits.jitter.max}] (default: the function's)
  -z, --z Z             z of the 3D and 4D functions (default 0)
      --w W             w of the 4D functions (default 0)
      --range MIN,MAX   the values drawn black and white, clamped (default 0,1)
      --depth 8|16      bits per sample (default 8)
      --ramp NAME       a colour image: ${Object.keys(ramps).join(', ')}
      --contrast C      with --ramp: contrast about 0.5, at least 0 (default 1)
      --invert          with --ramp: turn the value over
      --fractal NAME    a sum of octaves of the output: ${Object.keys(fractals).join(', ')}
      --octaves N       with --fractal: ${limits.octaves.min} to ${limits.octaves.max} (default ${defaults.octaves})
      --lacunarity L    with --fractal: frequency factor per octave (default ${defaults.lacunarity})
      --gain G          with --fractal: weight factor per octave (default ${defaults.gain})
      --seed N          ${limits.seed.min} to ${limits.seed.max} (…Int: any int32); with --period and --metric
                        for the cellularPeriodic forms and what they tile
      --period N[,N…]   tile every N cells, ${limits.period.min} to ${limits.period.max}, one or one per axis
      --metric NAME     ${Object.keys(metrics).join(', ')}
      --minkowski P     the Minkowski exponent, ${limits.minkowski.min} to ${limits.minkowski.max} (default ${defaults.minkowski})
      --smoothness S    smooth F1's, ${limits.smoothness.min} to ${limits.smoothness.max} (default ${defaults.smoothness})
      --cpu             use the CPU reference even when headless-gl works
  -q, --quiet           print nothing but errors
  -v, --version         print the version
  -h, --help            this text

Example: webgl-cellular -f cellular3D --output F2-F1 --ramp magma cells.png
`;
}
