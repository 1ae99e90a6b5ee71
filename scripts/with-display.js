#!/usr/bin/env node
// Runs a command where headless-gl can make a WebGL2 context: on the current X display,
// or, on a headless Linux machine, on an Xvfb started here and stopped afterwards.
// Usage: node scripts/with-display.js <command> [args...]
import { spawn, spawnSync } from 'node:child_process';

const PACKAGES = 'xvfb xauth libgl1-mesa-dri';
const PROBE = "import('gl').then(({ default: createGL }) => process.exit(createGL(1, 1, { createWebGL2Context: true }) ? 0 : 1))";

function fail(message) {
  console.error(`webgl-cellular: ${message}`);
  process.exit(1);
}

/** Starts Xvfb on a free display and resolves with [process, ':N']. */
function startXvfb() {
  return new Promise((resolve, reject) => {
    const xvfb = spawn('Xvfb', ['-displayfd', '3', '-screen', '0', '1280x1024x24', '-nolisten', 'tcp'], {
      stdio: ['ignore', 'ignore', 'ignore', 'pipe'],
    });
    xvfb.on('error', () => reject(new Error(`Xvfb is not installed; on Debian: apt-get install ${PACKAGES}`)));
    xvfb.on('exit', (code) => reject(new Error(`Xvfb exited (code ${code}) before it was ready`)));
    let text = '';
    xvfb.stdio[3].on('data', (chunk) => {
      text += chunk;
      if (text.includes('\n')) resolve([xvfb, `:${text.trim()}`]);
    });
  });
}

const [command, ...args] = process.argv.slice(2);
if (!command) fail('usage: node scripts/with-display.js <command> [args...]');

let xvfb = null;
if (!process.env.DISPLAY && process.platform === 'linux') {
  try {
    const [child, display] = await startXvfb();
    xvfb = child;
    xvfb.removeAllListeners('exit');
    process.env.DISPLAY = display;
  } catch (error) {
    fail(error.message);
  }
}

const probe = spawnSync(process.execPath, ['--input-type=module', '-e', PROBE], { stdio: 'ignore' });
if (probe.status !== 0) {
  xvfb?.kill();
  fail(`headless-gl could not create a WebGL2 context on display ${process.env.DISPLAY}; on Debian: apt-get install ${PACKAGES}`);
}

const child = spawn(command, args, { stdio: 'inherit', shell: process.platform === 'win32' });
const stop = (signal) => child.kill(signal);
process.on('SIGINT', stop);
process.on('SIGTERM', stop);
child.on('exit', (code, signal) => {
  xvfb?.kill();
  process.exit(code ?? (signal ? 1 : 0));
});
