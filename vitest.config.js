// The test suite in four projects, by what a test file needs to run. `npm test` runs them
// all; `vitest run --project unit` (or gl, browser, package) runs one.
//
//   unit     the CPU reference, the catalogue, the playground's arithmetic: plain Node, no
//            GL. Every test file not listed below is a unit test, and in this project the
//            package "gl" resolves to test/no-gl.js, which throws: a file that needs
//            headless-gl fails here at once, naming the project it belongs to.
//   gl       headless-gl (WebGL2 on Mesa, in the Xvfb that scripts/with-display.js starts).
//   browser  the playground and the three.js example, built with Vite and loaded in
//            Chromium through playwright-core; and the WGSL twins in Chromium's WebGPU
//            (SwiftShader), which fail, never skip, without an adapter.
//   package  end to end as a user runs it: `npm pack` and a fresh install, and the CLI
//            spawned as a Node process (on headless-gl and on the CPU).
//
// Timeouts: vitest's 5 s default fails on a busy two-core machine. Each project's limit is
// several times its slowest test as measured on a quiet machine, so that a second suite
// running beside it (which halves the CPU) still leaves it room; a test that needs more
// says so where it is written.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

const gl = [
  'test/bench.test.js',
  'test/brute-force-glsl.test.js',
  'test/cell.test.js',
  'test/color-stage.test.js',
  'test/edge.test.js',
  'test/errors.test.js',
  'test/f3.test.js',
  'test/exact-rings.test.js',
  'test/feature-options.test.js',
  'test/feature-snippet.test.js',
  'test/fractal.test.js',
  'test/glsl-snippets.test.js',
  'test/gpu-vs-cpu.test.js',
  'test/gradient.test.js',
  'test/integer-hash.test.js',
  'test/metrics.test.js',
  'test/minkowski.test.js',
  'test/outputs.test.js',
  'test/periodic.test.js',
  'test/periodic-cell.test.js',
  'test/periodic-rest.test.js',
  'test/periodic-4d.test.js',
  'test/forced-rings.test.js',
  'test/reference-code.test.js',
  'test/renderer.test.js',
  'test/smooth.test.js',
  'test/sphere-radius.test.js',
  'test/snippet-forms.test.js',
];
const browser = ['test/playground.test.js', 'test/three-example.test.js', 'test/wgsl-vs-cpu.test.js', 'test/wgsl-snippets.test.js', 'test/wgsl-features.test.js', 'test/wgsl-parity.test.js', 'test/webgpu-renderer.test.js', 'test/tsl.test.js', 'test/playground-webgpu.test.js'];
const pkg = ['test/package.test.js', 'test/cli.test.js', 'test/readme-examples.test.js'];

export default defineConfig({
  test: {
    projects: [
      {
        extends: true,
        resolve: { alias: { gl: fileURLToPath(new URL('test/no-gl.js', import.meta.url)) } },
        test: { name: 'unit', include: ['test/**/*.test.js'], exclude: [...gl, ...browser, ...pkg], testTimeout: 60_000, hookTimeout: 60_000 },
      },
      { extends: true, test: { name: 'gl', include: gl, testTimeout: 60_000, hookTimeout: 60_000 } },
      { extends: true, test: { name: 'browser', include: browser, testTimeout: 60_000, hookTimeout: 180_000 } },
      { extends: true, test: { name: 'package', include: pkg, testTimeout: 120_000, hookTimeout: 180_000 } },
    ],
  },
});
