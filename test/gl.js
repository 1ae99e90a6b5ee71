// One shared headless-gl context per WebGL version for all tests in a file.
import createGL from 'gl';

let contexts = {};

function create(version) {
  const gl = createGL(64, 64, version === 2 ? { createWebGL2Context: true } : {});
  if (!gl) throw new Error(`headless-gl made no WebGL${version} context: run the tests with npm test (it starts Xvfb)`);
  return gl;
}

/** The shared WebGL2 context. */
export const webgl2 = () => (contexts[2] ??= create(2));
/** The shared WebGL1 context. */
export const webgl1 = () => (contexts[1] ??= create(1));
