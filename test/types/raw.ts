// A Vite user's TypeScript file importing a snippet file as text: it type-checks only with
// Vite's client types (`"types": ["vite/client"]`), which declare every `?raw` import a string.
import cellular2DSource from 'webgl-cellular/glsl/cellular2D.glsl?raw';
import cellular2DMinSource from 'webgl-cellular/glsl/cellular2D.min.glsl?raw';

const sources: string[] = [cellular2DSource, cellular2DMinSource];

export { sources };
