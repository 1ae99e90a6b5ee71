// The peers the K-evaluation bench runs beside our functions, read at bench time and never
// copied into this project: the published reference code (stegu/webgl-noise, MIT) from
// ../shared/peers/webgl-noise/ when that folder exists, and glsl-worley (npm, MIT; the 2011
// version of the same algorithm) from node_modules.
import { existsSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

/** Where the reference code is looked for, from the repository root, as the results record it. */
export const REFERENCE_FOLDER = '../shared/peers/webgl-noise/';
const referenceFolder = join(dirname(fileURLToPath(import.meta.url)), '..', REFERENCE_FOLDER);

/** Each of our functions' counterpart: the file and GLSL function name in each peer. */
const COUNTERPARTS = {
  cellular2D: { reference: ['cellular2D.glsl', 'cellular'], glslWorley: 'worley2D.glsl' },
  cellular2x2: { reference: ['cellular2x2.glsl', 'cellular2x2'], glslWorley: 'worley2x2.glsl' },
  cellular3D: { reference: ['cellular3D.glsl', 'cellular'], glslWorley: 'worley3D.glsl' },
  cellular2x2x2: { reference: ['cellular2x2x2.glsl', 'cellular2x2x2'], glslWorley: 'worley2x2x2.glsl' },
};

// Lines GLSL ES 3.00 refuses or has no use for: the desktop #version, glslify's export.
const FOREIGN = /^\s*#(version|pragma glslify)\b.*$/gm;

/** Whether the reference code is there to be read. */
export const referenceFound = () => Object.values(COUNTERPARTS).every(({ reference: [file] }) => existsSync(join(referenceFolder, file)));

/** { source, name } of the reference code's counterpart of `variant`; its jitter is a literal #define, as published. */
export function referencePeer(variant) {
  const [file, name] = COUNTERPARTS[variant].reference;
  return { source: readFileSync(join(referenceFolder, file), 'utf8').replace(FOREIGN, ''), name };
}

/**
 * The same reference code with its jitter #define turned into the uniform u_jitter, so the
 * bench can tell what our functions pay for taking jitter at run time from what their code
 * costs: the reference's own code under the same condition.
 */
export function referencePeerWithRuntimeJitter(variant) {
  const { source, name } = referencePeer(variant);
  const runtime = source.replace(/^#define jitter .*$/m, '#define jitter u_jitter');
  if (runtime === source) throw new Error(`the reference code for ${variant} has no "#define jitter" line to replace`);
  return { source: runtime, name };
}

const glslWorleyRoot = dirname(createRequire(import.meta.url).resolve('glsl-worley/package.json'));

/** GLSL source of glsl-worley's counterpart of `variant`: vec2 worley(P, float jitter, bool manhattanDistance). */
export const glslWorleyPeer = (variant) => readFileSync(join(glslWorleyRoot, COUNTERPARTS[variant].glslWorley), 'utf8').replace(FOREIGN, '');

/** The installed glsl-worley version. */
export const glslWorleyVersion = () => JSON.parse(readFileSync(join(glslWorleyRoot, 'package.json'), 'utf8')).version;
