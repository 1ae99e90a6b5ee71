// A fresh project with the package installed from its own `npm pack` tarball, as a user
// gets it: the package tests and the README's examples run there, never in the repository.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const root = fileURLToPath(new URL('..', import.meta.url));

/**
 * Packs the package and installs the tarball into a new folder. devDependencies never
 * install; the package has no other dependency, so npm fetches nothing.
 * @param {string} prefix the temporary folder's name
 * @returns {{ project: string, installed: string, packed: { filename: string, files: { path: string }[], size: number, unpackedSize: number }, dispose: () => void }}
 */
export function packedProject(prefix) {
  const project = mkdtempSync(join(tmpdir(), prefix));
  const [packed] = JSON.parse(execFileSync('npm', ['pack', '--json', '--pack-destination', project], { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] }));
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  execFileSync('npm', ['install', join(project, packed.filename), '--prefer-offline', '--no-audit', '--no-fund', '--ignore-scripts'], { cwd: project, stdio: 'ignore' });
  return { project, installed: join(project, 'node_modules', 'webgl-cellular'), packed, dispose: () => rmSync(project, { recursive: true, force: true }) };
}

/**
 * Makes a package the repository has installed (three, vite, gl) available to the project,
 * as `npm install NAME` of the same pinned version would, without the network.
 * @param {string} project
 * @param {string} name
 */
export function linkFromRepository(project, name) {
  symlinkSync(join(root, 'node_modules', name), join(project, 'node_modules', name), 'dir');
}
