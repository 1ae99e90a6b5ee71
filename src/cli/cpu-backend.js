// The bake command's CPU path: the float32 reference, at the same points as the GPU.
import * as cpu from '../cpu/index.js';
import { catalogue } from '../catalogue.js';

const f32 = Math.fround;

/**
 * @param {{ variant: string, output: string, width: number, scale: number, jitter: number, z: number, configurable: object | null }} options
 *   configurable: the seed and period of the function's configurable form, or null for the plain one
 */
export function createCpuBackend({ variant, output, width, scale, jitter, z, configurable }) {
  const reference = cpu[configurable ? catalogue[variant].configurable : variant];
  // The configurable form takes its settings after the point and the jitter.
  const cellular = configurable ? (...point) => reference(...point, configurable) : reference;
  const map = cpu.outputs[output];
  if (typeof reference !== 'function' || !map) throw new Error(`the CPU reference has no ${variant} ${output} yet; run it through headless-gl`);
  const is3D = catalogue[variant].dimension === 3;
  const step = f32(scale);
  return {
    name: 'the CPU reference',
    renderStrip({ rows, offset }) {
      const [ox, oy] = [f32(offset[0]), f32(offset[1])];
      const values = new Float32Array(width * rows);
      for (let j = 0; j < rows; j++) {
        const y = f32(f32((j + 0.5) * step) + oy);
        for (let i = 0; i < width; i++) {
          const x = f32(f32((i + 0.5) * step) + ox);
          values[j * width + i] = map(is3D ? cellular(x, y, z, jitter) : cellular(x, y, jitter));
        }
      }
      return values;
    },
    dispose() {},
  };
}
