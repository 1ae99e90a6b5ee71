// readme.html beside the playground: the project's README as a page of its own, so the
// playground and the three.js example link to it wherever the site is hosted (Vite
// serves it in development and writes it into the build). The Markdown is shown as it is
// written, escaped: readable, and with no Markdown renderer to depend on.
import { readFileSync } from 'node:fs';

const escape = (text) => text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** The page, from the README at `path`. */
export function readmePage(path) {
  return `<!doctype html>
<html lang="en">
  <head>
    <meta charset="utf-8" />
    <meta name="viewport" content="width=device-width, initial-scale=1" />
    <link rel="icon" href="data:," />
    <title>webgl-cellular README</title>
    <style>
      body { margin: 0 auto; max-width: 960px; padding: 12px 16px; background: #111; color: #eee; font: 14px/1.5 system-ui, sans-serif; }
      a { color: #8cc8ff; }
      pre { white-space: pre-wrap; overflow-wrap: anywhere; font: 13px/1.5 ui-monospace, monospace; }
    </style>
  </head>
  <body>
    <nav><a href="./index.html">the playground</a> · <a href="./three.html">the three.js example</a></nav>
    <pre>${escape(readFileSync(path, 'utf8'))}</pre>
  </body>
</html>
`;
}

/** A Vite plugin that serves and builds readme.html from the README at `path`. */
export function readmePlugin(path) {
  return {
    name: 'webgl-cellular-readme',
    configureServer(server) {
      server.middlewares.use((request, response, next) => {
        if (!request.url.split('?')[0].endsWith('/readme.html')) return next();
        response.setHeader('content-type', 'text/html; charset=utf-8');
        response.end(readmePage(path));
      });
    },
    generateBundle() {
      this.emitFile({ type: 'asset', fileName: 'readme.html', source: readmePage(path) });
    },
  };
}
