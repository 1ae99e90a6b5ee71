#!/usr/bin/env node
// webgl-cellular: bakes cellular noise into a PNG file. Messages and progress go to
// stderr; exit code 0 on success, 2 for a bad argument, 1 for any other failure.
import { constants } from 'node:os';
import { helpText, parseArguments, UsageError } from './arguments.js';
import { bake } from './bake.js';
import { createCpuBackend } from './cpu-backend.js';
import { createGLBackend, openHeadlessGL } from './gl-backend.js';
import { encodePng, writeFileAtomically } from './png.js';
import { CellularError } from '../checks.js';

const log = (text) => process.stderr.write(`webgl-cellular: ${text}\n`);

async function chooseBackend(options) {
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
  const { width, height, variant, output, depth, file } = options;
  const backend = await chooseBackend(options);
  log(`rendering ${width}×${height} ${variant} ${output} with ${backend.name}`);
  let values;
  try {
    values = await bake(options, backend, log);
  } finally {
    backend.dispose();
  }
  const bytes = encodePng(values, options);
  writeFileAtomically(file, bytes);
  log(`wrote ${file} (${depth}-bit, ${bytes.length} bytes)`);
}

// A signal waits for the synchronous write and rename to finish, so a stopped bake leaves
// either the whole file or nothing.
for (const signal of ['SIGINT', 'SIGTERM']) process.on(signal, () => process.exit(128 + constants.signals[signal]));

main(process.argv.slice(2)).catch((error) => {
  if (error instanceof UsageError) {
    log(`${error.message}\nRun "webgl-cellular --help" for the options.`);
    process.exitCode = 2;
  } else {
    // The library's errors already start with "webgl-cellular: ".
    process.stderr.write(`${error instanceof CellularError ? error.message : `webgl-cellular: ${error.message}`}\n`);
    process.exitCode = 1;
  }
});
