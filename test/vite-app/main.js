// A bundled app's entry: the root module and a raw .glsl file, as a Vite user imports them.
// It records what it saw for the test to read; it touches no DOM so Node can run the bundle.
import { cellular2D, outputs } from 'webgl-cellular';
import snippetFile from 'webgl-cellular/glsl/cellular2D.glsl?raw';

globalThis.webglCellularApp = { sameSnippet: snippetFile === cellular2D, snippetLength: snippetFile.length, outputs: Object.keys(outputs) };
