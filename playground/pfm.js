// A PFM (portable float map) writer for the float export: a three-line text header, then
// every value as a little-endian float32, rows bottom to top, as GL reads them. Greyscale
// ("Pf"); a negative scale marks little-endian. GIMP, ImageMagick, OpenCV and most
// HDR tools read it.

/** @param {{ width: number, height: number }} size */
export function createPfmWriter({ width, height }) {
  const parts = [new TextEncoder().encode(`Pf\n${width} ${height}\n-1.0\n`)];
  const littleEndian = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;
  return {
    /** Adds rows of values, bottom row first. */
    async addRows(values) {
      if (littleEndian) {
        parts.push(values);
        return;
      }
      const bytes = new DataView(new ArrayBuffer(values.length * 4));
      values.forEach((v, n) => bytes.setFloat32(n * 4, v, true));
      parts.push(bytes);
    },
    async finish() {
      return new Blob(parts, { type: 'image/x-portable-floatmap' });
    },
    abort() {},
  };
}
