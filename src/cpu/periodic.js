// cellularPeriodic2D and cellularPeriodic3D on the CPU: cellular2D and cellular3D with the
// cell index wrapped by a period before hashing, a seed hashed in after x, and a metric.
// As in search.js, the fast and the brute-force search differ only in the cells visited.
import { f32, fract, permute } from './float32.js';
import { centredOffset2D, offset3D } from './feature-points.js';
import { metricNamed } from './metric.js';

/** glsl/cellular-wrap.glsl: the integer x wrapped into [0, period). */
export function wrap(x, period) {
  return f32(x - f32(Math.floor(f32(f32(x + 0.5) * f32(1 / period))) * period));
}

const offset = new Float64Array(3);

/** The seeded hash of the wrapped x index: the plain x hash permuted once more. */
export const seededHashX = (ix, seed) => permute(f32(permute(ix) + wrap(seed, 17)));

/** F1, F2 of the 2D feature points of cells i, j in [from, to] around P's cell. */
export function periodicSearch2D(x, y, jitter, { period = [289, 289], seed = 0, metric = 'euclidean' }, from, to) {
  const { compare2, distance } = metricNamed(metric);
  x = f32(x);
  y = f32(y);
  jitter = f32(jitter);
  const pix = Math.floor(x);
  const piy = Math.floor(y);
  const pfx = fract(x);
  const pfy = fract(y);
  let f1 = Infinity;
  let f2 = Infinity;
  for (let i = from; i <= to; i++) {
    const hx = seededHashX(wrap(f32(pix + i), period[0]), seed);
    const cx = f32(pfx - (i + 0.5));
    for (let j = from; j <= to; j++) {
      centredOffset2D(permute(f32(hx + wrap(f32(piy + j), period[1]))), offset);
      const dx = f32(cx + f32(jitter * offset[0]));
      const dy = f32(f32(pfy - (j + 0.5)) + f32(jitter * offset[1]));
      const d = compare2(dx, dy);
      if (d < f1) {
        f2 = f1;
        f1 = d;
      } else if (d < f2) f2 = d;
    }
  }
  return [distance(f1), distance(f2)];
}

/** F1, F2 of the 3D feature points of cubes i, j, k in [from, to] around P's cube. */
export function periodicSearch3D(x, y, z, jitter, { period = [289, 289, 289], seed = 0, metric = 'euclidean' }, from, to) {
  const { compare3, distance } = metricNamed(metric);
  x = f32(x);
  y = f32(y);
  z = f32(z);
  jitter = f32(jitter);
  const pix = Math.floor(x);
  const piy = Math.floor(y);
  const piz = Math.floor(z);
  const px = f32(fract(x) - 0.5);
  const py = f32(fract(y) - 0.5);
  const pz = f32(fract(z) - 0.5);
  let f1 = Infinity;
  let f2 = Infinity;
  for (let i = from; i <= to; i++) {
    const hx = seededHashX(wrap(f32(pix + i), period[0]), seed);
    const cx = f32(px - i);
    for (let j = from; j <= to; j++) {
      const hxy = permute(f32(hx + wrap(f32(piy + j), period[1])));
      const cy = f32(py - j);
      for (let k = from; k <= to; k++) {
        offset3D(permute(f32(hxy + wrap(f32(piz + k), period[2]))), offset);
        const dx = f32(cx + f32(jitter * offset[0]));
        const dy = f32(cy + f32(jitter * offset[1]));
        const dz = f32(f32(pz - k) + f32(jitter * offset[2]));
        const d = compare3(dx, dy, dz);
        if (d < f1) {
          f2 = f1;
          f1 = d;
        } else if (d < f2) f2 = d;
      }
    }
  }
  return [distance(f1), distance(f2)];
}
