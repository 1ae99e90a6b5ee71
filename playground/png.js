// A PNG writer for the exports: 8-bit RGB or 16-bit grey, rows given top to bottom as they
// are drawn, compressed by the browser's CompressionStream ("deflate" is the zlib stream
// PNG wants) off the main thread. Every row uses filter 0 (none): the rows go out as they
// come, with no pass over the whole image. A text chunk can carry the view's URL hash.

import { PNG_SIGNATURE, pngChunk } from '../src/png-chunks.js';

/** The bytes of one row per filter 0: the filter byte, then the samples. */
export const rowBytes = (width, format) => 1 + width * (format === 'grey16' ? 2 : 3);

/**
 * @param {{ width: number, height: number, format: 'rgb8' | 'grey16', text?: Record<string, string> }} image
 *   text: tEXt chunks, keyword to Latin-1 text
 */
export function createPngWriter({ width, height, format, text = {} }) {
  const header = new Uint8Array(13);
  const view = new DataView(header.buffer);
  view.setUint32(0, width);
  view.setUint32(4, height);
  header[8] = format === 'grey16' ? 16 : 8; // bit depth
  header[9] = format === 'grey16' ? 0 : 2; // colour type: grey, or RGB
  const parts = [PNG_SIGNATURE, pngChunk('IHDR', header)];
  for (const [keyword, value] of Object.entries(text)) parts.push(pngChunk('tEXt', new TextEncoder().encode(`${keyword}\0${value}`)));

  const compressor = new CompressionStream('deflate');
  const writer = compressor.writable.getWriter();
  const compressed = (async () => {
    const reader = compressor.readable.getReader();
    for (;;) {
      const { done, value } = await reader.read();
      if (done) return;
      parts.push(pngChunk('IDAT', value));
    }
  })();
  compressed.catch(() => {}); // an aborted export rejects it; nobody waits for it then

  return {
    /** Adds filtered rows (rowBytes each), top row first. */
    async addRows(bytes) {
      await writer.ready;
      await writer.write(bytes);
    },
    /** The finished PNG. */
    async finish() {
      await writer.close();
      await compressed;
      parts.push(pngChunk('IEND', new Uint8Array(0)));
      return new Blob(parts, { type: 'image/png' });
    },
    abort() {
      writer.abort().catch(() => {});
    },
  };
}
