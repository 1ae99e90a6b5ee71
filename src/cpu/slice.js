// cellularSlice2D on the CPU: cellular2D's feature points, each also moved off the plane by
// cellular3D's z offset, and 3D distances from P in the plane.
import { f32, fract, mod289, permute } from './float32.js';
import { offset3D } from './feature-points.js';

const offset = new Float64Array(3);

/** F1, F2 of the displaced feature points of cells i, j in [from, to] around P's cell. */
export function sliceSearch2D(x, y, jitter, from, to) {
  x = f32(x);
  y = f32(y);
  jitter = f32(jitter);
  const pix = mod289(Math.floor(x));
  const piy = mod289(Math.floor(y));
  const pfx = fract(x);
  const pfy = fract(y);
  let f1 = Infinity;
  let f2 = Infinity;
  for (let i = from; i <= to; i++) {
    const hx = permute(f32(pix + i));
    const cx = f32(pfx - (i + 0.5));
    for (let j = from; j <= to; j++) {
      offset3D(permute(f32(f32(hx + piy) + j)), offset);
      const dx = f32(cx + f32(jitter * offset[0]));
      const dy = f32(f32(pfy - (j + 0.5)) + f32(jitter * offset[1]));
      const dz = f32(jitter * offset[2]);
      const d = f32(f32(f32(dx * dx) + f32(dy * dy)) + f32(dz * dz));
      if (d < f1) {
        f2 = f1;
        f1 = d;
      } else if (d < f2) f2 = d;
    }
  }
  return [f32(Math.sqrt(f1)), f32(Math.sqrt(f2))];
}
