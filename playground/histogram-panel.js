// The value-range readout: what the analysis measured (lowest, highest, mean; for A − B
// how many samples differ and by how much) and a histogram over the levels, the range the
// ramp spans, with a mark where values fall off either end.
import { BINS, differences, histogram, statistics } from './analysis.js';

const number = (v) => (Math.abs(v) >= 1000 ? v.toExponential(2) : v.toFixed(3));
const share = (part, whole) => `${((100 * part) / whole).toFixed(part === 0 || part === whole ? 0 : 2)}%`;

/**
 * The analysis summary of a view: the values it shows and their text.
 * @param {Float32Array[]} values one array per noise drawn (A, then B)
 * @param {string} mode
 * @returns {{ shown: Float32Array[], range: { low: number, high: number }, lines: string[], logScale: boolean }}
 *   shown: the values whose histograms are drawn; range: of all values shown
 */
export function summarise(values, mode) {
  const describe = (name, v) => {
    const s = statistics(v);
    return `${name}: lowest ${number(s.low)} · highest ${number(s.high)} · mean ${number(s.mean)}`;
  };
  if (mode === 'difference') {
    const { values: d, differing, largest } = differences(values[0], values[1]);
    const s = statistics(d);
    return {
      shown: [d],
      range: { low: s.low, high: s.high },
      logScale: true,
      lines: [`A − B: differs at ${differing.toLocaleString('en')} of ${d.length.toLocaleString('en')} samples (${share(differing, d.length)}) · largest |A − B| ${number(largest)}`, describe('A − B', d)],
    };
  }
  const stats = values.map(statistics);
  return {
    shown: values,
    logScale: false,
    range: { low: Math.min(...stats.map((s) => s.low)), high: Math.max(...stats.map((s) => s.high)) },
    lines: values.map((v, n) => describe(values.length > 1 ? 'AB'[n] : 'values', v)),
  };
}

/**
 * @param {HTMLCanvasElement} canvas the histogram
 * @param {HTMLElement} text the lines beside it
 */
export function createHistogramPanel(canvas, text) {
  const context = canvas.getContext('2d');
  const COLOURS = ['rgb(230 230 230 / 0.85)', 'rgb(255 170 60 / 0.9)'];

  return {
    /**
     * Shows `summary` (from summarise) with histograms over `levels`, `samples` per grid.
     * @param {ReturnType<typeof summarise>} summary
     * @param {{ low: number, high: number }} levels
     * @returns {ReturnType<typeof histogram>[]} the histograms drawn, one per value set
     */
    show(summary, levels) {
      const histograms = summary.shown.map((v) => histogram(v, levels.low, levels.high, BINS));
      const outside = histograms.map((h, n) => {
        const count = summary.shown[n].length;
        const name = summary.shown.length > 1 ? `${'AB'[n]}: ` : '';
        return h.below || h.above ? `${name}${share(h.below, count)} below and ${share(h.above, count)} above the ramp's ends` : '';
      });
      const ratio = devicePixelRatio;
      const width = Math.round(canvas.clientWidth * ratio);
      const height = Math.round(canvas.clientHeight * ratio);
      if (canvas.width !== width || canvas.height !== height) Object.assign(canvas, { width, height });
      context.clearRect(0, 0, width, height);
      // A − B is mostly 0: a log scale keeps its rare differences visible beside that peak.
      const scale = summary.logScale ? (count) => Math.log1p(count) : (count) => count;
      const tallest = Math.max(1, ...histograms.flatMap((h) => h.counts.map(scale)));
      histograms.forEach((h, n) => {
        const bar = width / BINS;
        context.fillStyle = COLOURS[n];
        context.strokeStyle = COLOURS[n];
        h.counts.forEach((count, bin) => {
          const tall = (scale(count) / tallest) * (height - 2);
          // A is filled, B outlined over it, so both stay readable.
          if (n === 0) context.fillRect(bin * bar, height - tall, Math.max(1, bar - 1), tall);
          else context.strokeRect(bin * bar + 0.5, height - tall + 0.5, Math.max(1, bar - 2), tall);
        });
      });
      text.textContent = [...summary.lines, `histogram over the ramp, ${number(levels.low)} to ${number(levels.high)}${summary.logScale ? ', log scale' : ''}`, ...outside.filter(Boolean)].join('\n');
      return histograms;
    },
  };
}
