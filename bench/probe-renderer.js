#!/usr/bin/env node
// Prints the renderer headless-gl's WebGL2 would run on here (exit 1: no context), so a
// script can pick the environment that reaches a real GPU before the bench starts.
import createGL from 'gl';
import { rendererInfo } from './gpu.js';

const gl = createGL(1, 1, { createWebGL2Context: true });
if (!gl) {
  console.log('no WebGL2 context');
  process.exit(1);
}
console.log(rendererInfo(gl).renderer);
