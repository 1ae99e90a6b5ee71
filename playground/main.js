// The playground: one canvas that shows the settings' view, redrawn on the frame after
// anything changes. The program is rebuilt only when the function, output, ramp, metric,
// fractal sum or configurable form changes (they change the GLSL); every other setting is a
// uniform.
import { createCellularRenderer, catalogue } from '../src/index.js';
import { createControls } from './controls.js';
import { featureParams, featuresOf } from './features.js';
import { download, exportPNG } from './export-png.js';
import { listenForGestures } from './gestures.js';
import { createReadouts } from './readouts.js';
import { clampToLimits, hashFromSettings, limits, settingsFromHash } from './settings.js';
import { createSnippetPanel } from './snippet-panel.js';
import { pan, viewTransform, zoomAbout } from './view.js';
import './style.css';

const canvas = document.querySelector('#view');
const message = document.querySelector('#message');
const state = (name, text = '') => {
  document.documentElement.dataset.state = name; // for the browser tests: ready, lost or no-webgl2
  message.textContent = text;
  message.hidden = !text;
};

// preserveDrawingBuffer: the picture stays readable (readPixels, screenshots) after it is shown.
const gl = canvas.getContext('webgl2', { preserveDrawingBuffer: true, antialias: false, depth: false });
if (!gl) {
  state('no-webgl2', 'This playground needs WebGL2, and this browser offers none here. Try a current Chrome, Edge, Firefox or Safari, with hardware acceleration turned on.');
} else {
  start(gl);
}

function start(gl) {
  const { settings, ignored } = settingsFromHash(location.hash);
  if (ignored.length) console.warn(`webgl-cellular playground: left at their defaults, the hash's unknown or out-of-range ${ignored.join(', ')}`);
  const readouts = createReadouts(document.querySelector('#readouts'));
  const snippet = createSnippetPanel(document.querySelector('#snippet'));
  let renderer = null;
  let dirty = true;
  let hashTimer = null;

  const changed = () => {
    clampToLimits(settings); // typed numbers may fall outside; the hash would not take them back
    dirty = true;
    controls.refresh();
    // The hash trails the view by at most 100 ms, so dragging or playing does not rewrite it every frame.
    hashTimer ??= setTimeout(() => {
      hashTimer = null;
      history.replaceState(null, '', hashFromSettings(settings));
    }, 100);
  };

  const pixelsPerCss = () => devicePixelRatio * settings.resolution;
  const params = (width, height, ratio) => ({
    ...viewTransform(settings, width, height, ratio),
    jitter: settings.jitter,
    z: settings.z,
    contrast: settings.contrast,
    invert: settings.invert,
    ...featureParams(settings),
  });

  /** The renderer of the current function, output, ramp and features, built when they change. */
  let built = '';
  function currentRenderer() {
    const { variant, output, ramp } = settings;
    const options = { variant, output, ramp, ...featuresOf(settings) };
    if (renderer && built === JSON.stringify(options)) return renderer;
    renderer?.dispose();
    renderer = createCellularRenderer(gl, options);
    built = JSON.stringify(options);
    return renderer;
  }

  const controls = createControls(settings, {
    changed,
    toggleSnippet: () => {
      snippet.toggle();
      dirty = true;
    },
    exportPNG: async (width, height) => {
      try {
        const blob = await exportPNG(gl, (target) => currentRenderer().render({ ...params(width, height, (width / canvas.width) * pixelsPerCss()), target }), width, height);
        download(blob, `${settings.variant}-${settings.output}-${width}x${height}.png`);
      } catch (error) {
        // Too large for this GPU, or the context is lost: say so, and carry on.
        message.textContent = `No PNG: ${error.message}`;
        message.hidden = false;
        setTimeout(() => (message.hidden = document.documentElement.dataset.state === 'ready'), 4000);
      }
    },
  });

  // Checked every frame: a window resize, a browser zoom and a move to a screen of another
  // devicePixelRatio all change the pixels the canvas covers.
  function resize() {
    const ratio = pixelsPerCss();
    const width = Math.max(1, Math.round(canvas.clientWidth * ratio));
    const height = Math.max(1, Math.round(canvas.clientHeight * ratio));
    if (canvas.width !== width || canvas.height !== height) {
      canvas.width = width;
      canvas.height = height;
      controls.canvasSizeChanged([width, height]);
      dirty = true;
    }
  }

  listenForGestures(canvas, {
    pan: (dx, dy) => {
      Object.assign(settings, pan(settings, dx, dy));
      changed();
    },
    zoom: (factor, px, py) => {
      Object.assign(settings, zoomAbout(settings, factor, px, py, limits.cell));
      changed();
    },
  });

  // A hash typed or pasted into the address bar: shown, and written back in full.
  addEventListener('hashchange', () => {
    Object.assign(settings, settingsFromHash(location.hash).settings);
    history.replaceState(null, '', hashFromSettings(settings));
    controls.refresh();
    dirty = true;
  });

  canvas.addEventListener('webglcontextlost', (event) => {
    event.preventDefault(); // asks the browser to restore the context
    renderer = null; // its program died with the context
    canvas.dataset.drawn = '';
    state('lost', 'The WebGL2 context was lost; waiting for the browser to restore it…');
  });
  canvas.addEventListener('webglcontextrestored', () => {
    readouts.attach(gl);
    state('ready');
    dirty = true;
  });

  readouts.attach(gl);
  history.replaceState(null, '', hashFromSettings(settings));
  state('ready');
  let last = performance.now();
  requestAnimationFrame(function frame(now) {
    requestAnimationFrame(frame);
    if (gl.isContextLost()) return;
    resize();
    if (settings.play && (catalogue[settings.variant].dimension === 3)) {
      settings.z = Math.min(Math.max(settings.z + settings.speed * ((now - last) / 1000), limits.z[0]), limits.z[1]);
      changed();
    }
    last = now;
    if (dirty) {
      dirty = false;
      const view = params(canvas.width, canvas.height, pixelsPerCss());
      const drawing = currentRenderer(); // built outside the timing: compiling is not drawing
      readouts.measure(() => drawing.render(view), canvas.width, canvas.height, now);
      canvas.dataset.drawn = hashFromSettings(settings); // what the canvas shows, for the browser tests
      if (snippet.open) snippet.update({ ...settings, ...view, ...featuresOf(settings) }, canvas.width, canvas.height);
    }
    readouts.poll(canvas.width, canvas.height, now);
  });
}
