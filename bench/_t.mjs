import createGL from 'gl';
const gl = createGL(1, 1, { createWebGL2Context: true });
if (!gl) { console.log('no context'); process.exit(1); }
const p = Object.getPrototypeOf(Object.getPrototypeOf(Object.getPrototypeOf(gl)));
console.log(p.getParameter.call(gl, gl.RENDERER));
