// Compiles and links a program from two sources, and throws an error that names the stage
// and shows the failing lines when either step fails. Nothing is left behind on failure.
import { CellularError } from '../checks.js';
import { formatShaderError } from './shader-error.js';

function compile(gl, type, stage, source, name) {
  const shader = gl.createShader(type);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (gl.getShaderParameter(shader, gl.COMPILE_STATUS)) return shader;
  const log = gl.getShaderInfoLog(shader) ?? '';
  gl.deleteShader(shader);
  throw new CellularError(formatShaderError(stage, name, source, log));
}

/**
 * Compiles and links a WebGL2 program.
 * @param {WebGL2RenderingContext} gl
 * @param {{ vertex: string, fragment: string, name: string }} sources
 * @returns {WebGLProgram}
 * @throws {CellularError} naming the stage and showing the failing source lines
 */
export function createProgramFromSources(gl, { vertex, fragment, name }) {
  const vertexShader = compile(gl, gl.VERTEX_SHADER, 'vertex', vertex, name);
  let fragmentShader;
  try {
    fragmentShader = compile(gl, gl.FRAGMENT_SHADER, 'fragment', fragment, name);
  } catch (error) {
    gl.deleteShader(vertexShader);
    throw error;
  }
  const program = gl.createProgram();
  gl.attachShader(program, vertexShader);
  gl.attachShader(program, fragmentShader);
  gl.linkProgram(program);
  gl.deleteShader(vertexShader);
  gl.deleteShader(fragmentShader);
  if (gl.getProgramParameter(program, gl.LINK_STATUS)) return program;
  const log = gl.getProgramInfoLog(program) ?? '';
  gl.deleteProgram(program);
  throw new CellularError(`the program "${name}" failed to link:\n${log.trim()}`);
}
