#!/usr/bin/env node
// webgl-cellular: bakes cellular noise into a PNG file. Messages and progress go to
// stderr (none with --quiet but errors); exit code 0 on success, 2 for a bad argument, 1 for
// any other failure.
import { readFileSync } from 'node:fs';
import { constants } from 'node:os';
import { parseArguments, UsageError } from './arguments.js';
import { helpText } from './help-text.js';
import { bake, channelsOf } from './bake.js';
import { createCpuBackend } from './cpu-backend.js';
import { createGLBackend, openHeadlessGL } from './gl-backend.js';
import { encodePng, writeFileAtomically } from './png.js';
import { CellularError } from '../checks.js';
import { catalogue } from '../catalogue.js';

const error = (text) => process.stderr.write(`webgl-cellular: ${text}\n`);

async function chooseBackend(options, log) {
  if (options.cpu) return createCpuBackend(options);
  const opened = await openHeadlessGL();
  if ('gl' in opened) return createGLBackend(opened.gl, options);
  log(`${opened.reason}; using the CPU reference`);
  return createCpuBackend(options);
}

async function main(argv) {
  const options = parseArguments(argv);
  if (options.help) {
    process.stdout.write(helpText());
    return;
  }
  if (options.version) {
    const { version } = JSON.parse(readFileSync(new URL('../../package.json', import.meta.url), 'utf8'));
    process.stdout.write(`${version}\n`);
    return;
  }
  const log = options.quiet ? () => {} : error;
  const { width, height, variant, output, depth, file } = options;
  const backend = await chooseBackend(options, log);
  // A tiling option draws the function's configurable form: say which.
  const drawn = options.configurable && catalogue[variant].configurable ? ` (as ${catalogue[variant].configurable})` : '';
  log(`rendering ${width}×${height} ${variant}${drawn} ${output}${options.ramp ? ` through ${options.ramp}` : ''} with ${backend.name}`);
  let values;
  try {
    values = await bake(options, backend, log);
  } finally {
    backend.dispose();
  }
  const bytes = encodePng(values, { ...options, channels: channelsOf(options) });
  writeFileAtomically(file, bytes);
  log(`wrote ${file} (${channelsOf(options) === 3 ? 'RGB' : 'grey'}, ${depth}-bit, ${bytes.length} bytes)`);
}

// A signal waits for the synchronous write and rename to finish, so a stopped bake leaves
// either the whole file or nothing.
for (const signal of ['SIGINT', 'SIGTERM']) process.on(signal, () => process.exit(128 + constants.signals[signal]));

main(process.argv.slice(2)).catch((failure) => {
  if (failure instanceof UsageError) {
    error(`${failure.message}\nRun "webgl-cellular --help" for the options.`);
    process.exitCode = 2;
  } else {
    // The library's errors already start with "webgl-cellular: ".
    process.stderr.write(`${failure instanceof CellularError ? failure.message : `webgl-cellular: ${failure.message}`}\n`);
    process.exitCode = 1;
  }
});
