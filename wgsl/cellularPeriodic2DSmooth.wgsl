// webgl-cellular: cellularPeriodic2DSmooth, cellular2DSmooth that tiles, takes a seed and a metric (WGSL).
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Smooth minimum:
// Inigo Quilez, "Smooth Voronoi" (2012); Blender's Voronoi "Smooth F1". Written anew here.
// The twin of glsl/cellularPeriodic2DSmooth.glsl, operation for operation, so its values are the same.
//
//   fn cellularPeriodic2DSmooth(P: vec2f, period: vec2f, seed: f32, smoothness: f32, jitter: f32, metric: u32, minkowski: f32) -> f32
//       (the GLSL defaults: seed 0.0, jitter 1.0, metric CELLULAR_EUCLIDEAN)
//
// Arguments: P, then the configurable ones (period, seed), then smoothness, then jitter, then
// the metric and its exponent. As in cellularPeriodic2D and cellular2DSmooth.
//
// Returns -t ln(sum of exp(-d / t)) over the distances d under the metric from P to the
// feature points of the 5x5 cells around P's cell, t = smoothness / 8. smoothness 0 gives
// cellularPeriodic2D's F1 exactly under every metric (F1 <= 1.86; a point three cells away
// is at least 2.07 from P along one axis).
// Range: in [F1 - t ln 25, F1] under the metric.
// Accuracy: the points beyond the 5x5 cells would lower it by at most
// t * sum over rings m >= 3 of 8m exp(-(m - max|fract(P) - 1/2| - 3/7 jitter - F1) / t),
// F1 the metric's (README, Accuracy: the error measured per metric).
// Cost: 25 points, each with its tiled, seeded hash, a square root or the metric, and an
// exponential; one logarithm.
// Precision: the wrap is exact while |P| < 2^20.
#include "cellularPeriodic2D.wgsl"
#include "cellular-smooth.wgsl"

fn cellularPeriodic2DSmooth(P: vec2f, period: vec2f, seed: f32, smoothness: f32, jitter: f32, metric: u32, minkowski: f32) -> f32 {
  let Pi = floor(P);
  let Pf = fract(P);
  let t = cellularSmoothTemperature(smoothness);
  var nearest = 100.0;
  var sum = 0.0;
  for (var n = 0; n < 25; n++) {
    let c = cellularBlockCell2D(n, 5) - 2.0;
    let compared = cellularPeriodic2DPoint(Pi, Pf, c, period, seed, jitter, metric, minkowski);
    cellularSmoothFold(&nearest, &sum, cellularMetricDistance(vec2f(compared), metric).x, t);
  }
  return cellularSmoothResult(nearest, sum, smoothness, t);
}
