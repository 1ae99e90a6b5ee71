// A bundled app's entry, as a Vite user writes one: a snippet and the output table from the
// root module, a raw .glsl file, and the lean WebGL2 helpers given that one snippet. It
// records what it saw for the test to read; it touches no DOM so Node can run the bundle.
import { cellular2D, outputs } from 'webgl-cellular';
import { createCellularRenderer } from 'webgl-cellular/webgl';
import snippetFile from 'webgl-cellular/glsl/cellular2D.glsl?raw';

// What an app would call once it has a WebGL2 context.
const drawNoise = (gl) => createCellularRenderer(gl, { variant: 'cellular2D', snippets: { cellular2D } });

globalThis.webglCellularApp = { sameSnippet: snippetFile === cellular2D, snippetLength: snippetFile.length, outputs: Object.keys(outputs), drawNoise };
