// A static file server for a built site, under a sub-path, as a plain static host serves
// it: a page that works here uses only relative paths.
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join } from 'node:path';

const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.png': 'image/png', '.svg': 'image/svg+xml' };

/** Serves `folder` at http://localhost:PORT/`prefix`; resolves with { url, close() }. */
export function serveStatic(folder, prefix) {
  const server = createServer(async (request, response) => {
    const path = decodeURIComponent(new URL(request.url, 'http://localhost').pathname);
    try {
      if (!path.startsWith(prefix) || path.split('/').includes('..')) throw new Error('outside the site');
      const file = join(folder, path.slice(prefix.length), path.endsWith('/') ? 'index.html' : '');
      const body = await readFile(file);
      response.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' });
      response.end(body);
    } catch {
      response.writeHead(404).end();
    }
  });
  return new Promise((resolve) => {
    server.listen(0, '127.0.0.1', () => {
      const url = `http://localhost:${server.address().port}${prefix}`;
      resolve({ url, close: () => new Promise((done) => server.close(done)) });
    });
  });
}
