// cellular3D on a three.js ShaderMaterial: a plane filling the view, moving through z.
// The snippet goes into the fragment shader as it is; three.js adds the version line,
// the precision and the gl_FragColor output. ?time=T shows one still frame at z = T.
import * as THREE from 'three';
import { cellular3D } from '../../src/index.js';

const CELLS = 6;

const material = new THREE.ShaderMaterial({
  uniforms: { cells: { value: CELLS }, aspect: { value: 1 }, time: { value: 0 } },
  vertexShader: /* glsl */ `
    varying vec2 vUv;
    void main() {
      vUv = uv;
      gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
    }`,
  fragmentShader: /* glsl */ `
    ${cellular3D}
    uniform float cells;
    uniform float aspect;
    uniform float time;
    varying vec2 vUv;
    void main() {
      vec2 F = cellular3D(vec3(vUv * vec2(aspect, 1.0) * cells, time));
      gl_FragColor = vec4(vec3(F.x), 1.0);
    }`,
});

const renderer = new THREE.WebGLRenderer();
renderer.setPixelRatio(window.devicePixelRatio);
document.body.append(renderer.domElement);
const scene = new THREE.Scene();
scene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material));
const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);

function resize() {
  renderer.setSize(window.innerWidth, window.innerHeight);
  material.uniforms.aspect.value = window.innerWidth / window.innerHeight;
}

/** Draws one frame at z = `time`. */
function draw(time) {
  material.uniforms.time.value = time;
  renderer.render(scene, camera);
}

resize();
window.addEventListener('resize', resize);
const still = new URLSearchParams(location.search).get('time');
if (still !== null) {
  draw(Number(still));
} else {
  renderer.setAnimationLoop((milliseconds) => draw(milliseconds / 4000));
}

// For the browser test: what it needs to draw a frame and read it back.
window.cellularExample = { renderer, material, cells: CELLS, draw };
document.body.dataset.ready = 'true';
