// The bake command's CPU path: the float32 reference at the same points as the GPU, through
// the same fractal sum and colour stage.
import * as cpu from '../cpu/index.js';
import { catalogue } from '../catalogue.js';
import { rampColor, tone } from '../color.js';

const f32 = Math.fround;

/**
 * The value at a point: the function (or its configurable form) through the output, or a fractal sum of that.
 * @param {{ variant: string, output: string, jitter: number, intSeed?: number, configurable: object | null, smoothness?: number | null, fractal: { type: string, octaves: number, lacunarity: number, gain: number } | null }} options
 * @returns {(point: number[]) => number}
 */
function valueAt({ variant, output, jitter, intSeed, configurable, smoothness = null, fractal }) {
  const reference = cpu[configurable && catalogue[variant].role !== 'configurable' ? catalogue[variant].configurable : variant];
  // A configurable function takes its settings after the point and the jitter; so do an int seed and smooth F1's smoothness.
  const smooth = smoothness !== null ? { smoothness } : null;
  const settings = configurable ? { ...configurable, ...smooth } : intSeed !== undefined ? { seed: intSeed } : smooth;
  const basis = settings ? (p) => cpu.outputValue(output, reference(p, jitter, settings)) : (p) => cpu.outputValue(output, reference(p, jitter));
  if (!fractal) return basis;
  const { type, ...octaves } = fractal;
  const sum = type === 'ridged' ? cpu.cellularRidged : cpu.cellularFbm;
  return (p) => sum(basis, p, octaves);
}

/**
 * @param {{ variant: string, output: string, width: number, scale: number, jitter: number, z: number, w?: number, intSeed?: number, configurable: object | null,
 *   fractal: object | null, ramp: import('../ramps.js').CellularRamp | null, contrast?: number, invert?: boolean }} options
 *   configurable: the seed, period and metric of the function's configurable form, or null for the plain one
 */
export function createCpuBackend(options) {
  const { variant, width, scale, z, w = 0, ramp, contrast, invert } = options;
  const { dimension } = catalogue[variant];
  const value = valueAt(options);
  const channels = ramp ? 3 : 1;
  const step = f32(scale);
  return {
    name: 'the CPU reference',
    renderStrip({ rows, offset }) {
      const [ox, oy] = [f32(offset[0]), f32(offset[1])];
      const values = new Float32Array(width * rows * channels);
      for (let j = 0; j < rows; j++) {
        const y = f32(f32((j + 0.5) * step) + oy);
        for (let i = 0; i < width; i++) {
          const x = f32(f32((i + 0.5) * step) + ox);
          const v = value([x, y, z, w].slice(0, dimension));
          if (ramp) values.set(rampColor(ramp, tone(v, contrast, invert)), (j * width + i) * 3);
          else values[j * width + i] = v;
        }
      }
      return values;
    },
    dispose() {},
  };
}
