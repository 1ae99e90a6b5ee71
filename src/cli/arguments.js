// The bake command's options: parsing, checking, and the help text that lists them.
// Every mistake becomes a UsageError, which the command reports with exit code 2.
import { existsSync, statSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { catalogue } from '../catalogue.js';
import { outputs, results } from '../results.js';
import { limits } from '../limits.js';

export class UsageError extends Error {}

const MAX_SIDE = 16384;

const OPTIONS = {
  function: { type: 'string', short: 'f', default: 'cellular2D' },
  output: { type: 'string', default: 'F1' },
  size: { type: 'string', short: 's', default: '512' },
  scale: { type: 'string', default: '1/64' },
  offset: { type: 'string', default: '0,0' },
  jitter: { type: 'string' },
  z: { type: 'string', short: 'z', default: '0' },
  seed: { type: 'string' },
  period: { type: 'string' },
  range: { type: 'string', default: '0,1' },
  depth: { type: 'string', default: '8' },
  cpu: { type: 'boolean', default: false },
  quiet: { type: 'boolean', short: 'q', default: false },
  help: { type: 'boolean', short: 'h', default: false },
};

export function helpText() {
  const list = (table) => Object.keys(table).join(', ');
  return `Usage: webgl-cellular [options] FILE.png

Writes a greyscale PNG of cellular (Worley) noise. Renders through headless-gl (the
optional npm package "gl", on an X display such as xvfb-run's) when it can, else with the
CPU reference, which gives the same values; stderr says which was used.

Options:
  -f, --function NAME   ${list(catalogue)} (default cellular2D)
      --output NAME     what each pixel shows: ${list(outputs)} (default F1)
  -s, --size N | WxH    image size in pixels, up to ${MAX_SIDE} a side (default 512)
      --scale S         noise units per pixel, a number or a fraction (default 1/64)
      --offset X,Y      noise coordinate of the lower-left corner (default 0,0)
      --jitter J        feature point jitter in [0, 1] (default: the function's own)
  -z, --z Z             z coordinate of the 3D functions (default 0)
      --seed N          which independent pattern, an integer in [${limits.seed.min}, ${limits.seed.max}]
      --period N[,N,N]  tile every N cells, integers in [${limits.period.min}, ${limits.period.max}], one or one per axis
                        (--seed and --period: for functions with a configurable form)
      --range MIN,MAX   values shown from black to white, clamped (default 0,1)
      --depth 8|16      bits per pixel (default 8)
      --cpu             use the CPU reference even when headless-gl works
  -q, --quiet           no progress on stderr
  -h, --help            this text

Example: webgl-cellular --function cellular3D --output F2-F1 --size 1024 cells.png
`;
}

/** A finite number from text such as "0.25", "-3" or "1/64". */
function number(text, flag) {
  const parts = text.split('/');
  const value = parts.length === 2 && parts[0].trim() && parts[1].trim() ? Number(parts[0]) / Number(parts[1]) : Number(text);
  if (!text.trim() || parts.length > 2 || !Number.isFinite(value)) throw new UsageError(`--${flag} must be a number, got "${text}"`);
  return value;
}

/** Comma-separated values, each read by `read`, as many as one of `counts`. */
function list(text, flag, counts, read = number) {
  const values = text.split(',').map((part) => read(part, flag));
  if (!counts.includes(values.length)) throw new UsageError(`--${flag} takes ${counts.join(' or ')} comma-separated numbers, got "${text}"`);
  return values;
}

function integer(text, flag, { min, max }) {
  const value = number(text, flag);
  if (!Number.isInteger(value) || value < min || value > max) throw new UsageError(`--${flag} must be an integer in [${min}, ${max}], got "${text}"`);
  return value;
}

function size(text) {
  const sides = text.toLowerCase().split('x');
  if (sides.length > 2) throw new UsageError(`--size is N or WxH, got "${text}"`);
  const [width, height = width] = sides.map((side) => integer(side, 'size', { min: 1, max: MAX_SIDE }));
  return { width, height };
}

function choice(text, table, flag) {
  if (!Object.hasOwn(table, text)) throw new UsageError(`unknown --${flag} "${text}"; use one of ${Object.keys(table).join(', ')}`);
  return text;
}

/** The output mapping, if it can read what the function returns. */
function outputMapping(text, variant) {
  choice(text, outputs, 'output');
  const { returns } = catalogue[variant];
  if (!results[returns].outputs.includes(text)) {
    throw new UsageError(`--output "${text}" cannot show ${variant} (it returns ${returns}); use one of ${results[returns].outputs.join(', ')}`);
  }
  return text;
}

/**
 * Seed and period belong to the configurable functions and to those whose catalogue entry
 * names a `configurable` counterpart (cellular2D has cellularPeriodic2D); the bake then draws that one.
 */
function requireConfigurable(variant, flag) {
  const tiles = (name) => catalogue[name].configurable !== null || catalogue[name].role === 'configurable';
  if (tiles(variant)) return;
  const takers = Object.keys(catalogue).filter(tiles);
  throw new UsageError(`${variant} takes no --${flag}; ${takers.length ? `functions that do: ${takers.join(', ')}` : 'no function in this version does'}`);
}

/** A period per axis from "N" (every axis) or one number per axis. */
function period(text, variant) {
  requireConfigurable(variant, 'period');
  const axes = catalogue[variant].dimension;
  const values = list(text, 'period', [1, axes], (part) => integer(part, 'period', limits.period));
  return values.length === 1 ? Array(axes).fill(values[0]) : values;
}

function seed(text, variant) {
  requireConfigurable(variant, 'seed');
  return integer(text, 'seed', limits.seed);
}

/** { seed, period } as given (either may be absent), or null when neither is. */
function configurableSettings(values, variant) {
  if (values.seed === undefined && values.period === undefined) return null;
  return {
    ...(values.seed === undefined ? {} : { seed: seed(values.seed, variant) }),
    ...(values.period === undefined ? {} : { period: period(values.period, variant) }),
  };
}

function outputFile(positionals) {
  if (positionals.length !== 1) throw new UsageError(positionals.length ? `one output file, got ${positionals.length}: ${positionals.join(' ')}` : 'no output file; try: webgl-cellular out.png');
  const file = resolve(positionals[0]);
  if (!file.toLowerCase().endsWith('.png')) throw new UsageError(`the output file must end in .png, got "${positionals[0]}"`);
  const folder = dirname(file);
  if (!existsSync(folder) || !statSync(folder).isDirectory()) throw new UsageError(`the folder ${folder} does not exist`);
  return file;
}

const SHORT = Object.fromEntries(Object.entries(OPTIONS).filter(([, o]) => o.short).map(([name, o]) => [`-${o.short}`, name]));

/** Joins a negative number to its option ("--offset -3,2" to "--offset=-3,2"), which parseArgs would refuse. */
function attachNegativeValues(argv) {
  const joined = [];
  for (let n = 0; n < argv.length; n++) {
    const name = argv[n].startsWith('--') ? argv[n].slice(2) : SHORT[argv[n]];
    const takesValue = OPTIONS[name]?.type === 'string';
    if (takesValue && /^-[\d.]/.test(argv[n + 1] ?? '')) joined.push(`--${name}=${argv[++n]}`);
    else joined.push(argv[n]);
  }
  return joined;
}

/**
 * The checked options of one bake, or { help: true }.
 * @param {string[]} argv the arguments after the command's name
 */
export function parseArguments(argv) {
  let parsed;
  try {
    parsed = parseArgs({ args: attachNegativeValues(argv), options: OPTIONS, allowPositionals: true, strict: true });
  } catch (error) {
    throw new UsageError(error.message);
  }
  const { values, positionals } = parsed;
  if (values.help) return { help: true };

  const variant = choice(values.function, catalogue, 'function');
  const [low, high] = list(values.range, 'range', [2]);
  if (!(low < high)) throw new UsageError(`--range needs MIN < MAX, got "${values.range}"`);
  const scale = number(values.scale, 'scale');
  if (!(scale > 0)) throw new UsageError(`--scale must be positive, got "${values.scale}"`);
  const jitter = values.jitter === undefined ? catalogue[variant].defaultJitter : number(values.jitter, 'jitter');
  if (!(jitter >= limits.jitter.min && jitter <= limits.jitter.max)) throw new UsageError(`--jitter must be in [${limits.jitter.min}, ${limits.jitter.max}], got "${values.jitter}"`);
  if (values.depth !== '8' && values.depth !== '16') throw new UsageError(`--depth must be 8 or 16, got "${values.depth}"`);

  return {
    help: false,
    file: outputFile(positionals),
    variant,
    output: outputMapping(values.output, variant),
    ...size(values.size),
    scale,
    offset: list(values.offset, 'offset', [2]),
    jitter,
    z: number(values.z, 'z'),
    configurable: configurableSettings(values, variant),
    range: [low, high],
    depth: Number(values.depth),
    cpu: values.cpu,
    quiet: values.quiet,
  };
}
