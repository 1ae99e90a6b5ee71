// The bake command's CPU path: the float32 reference, at the same points as the GPU.
import * as cpu from '../cpu/index.js';
import { catalogue } from '../catalogue.js';

const f32 = Math.fround;

/**
 * @param {{ variant: string, output: string, width: number, scale: number, jitter: number, z: number, configurable: object | null }} options
 *   configurable: the seed and period of the function's configurable form, or null for the plain one
 */
export function createCpuBackend({ variant, output, width, scale, jitter, z, configurable }) {
  const { dimension, configurable: configurableName } = catalogue[variant];
  const reference = cpu[configurable ? configurableName : variant];
  // The configurable form takes its settings after the point and the jitter.
  const cellular = configurable ? (point) => reference(point, jitter, configurable) : (point) => reference(point, jitter);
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
          values[j * width + i] = cpu.outputValue(output, cellular(dimension === 3 ? [x, y, z] : [x, y]));
        }
      }
      return values;
    },
    dispose() {},
  };
}
