// webgl-cellular: cellularPeriodic3DSmooth, cellular3DSmooth that tiles, takes a seed and a metric (WGSL).
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Smooth minimum:
// Inigo Quilez, "Smooth Voronoi" (2012); Blender's Voronoi "Smooth F1". Written anew here.
// The twin of glsl/cellularPeriodic3DSmooth.glsl, operation for operation, so its values are the same.
//
//   fn cellularPeriodic3DSmooth(P: vec3f, period: vec3f, seed: f32, smoothness: f32, jitter: f32, metric: u32, minkowski: f32) -> f32
//       (the GLSL defaults: seed 0.0, jitter 1.0, metric CELLULAR_EUCLIDEAN)
//
// Arguments: P, then the configurable ones (period, seed), then smoothness, then jitter, then
// the metric and its exponent. As in cellularPeriodic3D and cellular3DSmooth.
//
// Returns -t ln(sum of exp(-d / t)) over the distances d under the metric from P to the
// feature points of the 5x5x5 cubes around P's cube, t = smoothness / 8, and under
// Manhattan and Minkowski also the shell three cubes away where the 5x5x5 cubes' nearest
// distance exceeds cellular-outside.wgsl's bound for it. smoothness 0 gives
// cellularPeriodic3D's F1 exactly under every metric.
// Range: in [F1 - t ln 125, F1] under the metric (F1 - t ln 343 where the shell is summed).
// Accuracy: the points beyond the cubes summed (m0 = 3, or 4 where the shell is summed) would
// lower it by at most t * sum over shells m >= m0 of ((2m+1)^3 - (2m-1)^3)
// exp(-(m - max|fract(P) - 1/2| - 3/7 jitter - F1) / t), F1 the metric's (README, Accuracy).
// Cost: 125 points, each with its tiled, seeded hash, a square root or the metric, and an
// exponential; one logarithm; the shell's 218 more where it is summed.
// Precision: the wrap is exact while |P| < 2^20.
#include "cellularPeriodic3D.wgsl"
#include "cellular-smooth.wgsl"

fn cellularPeriodic3DSmooth(P: vec3f, period: vec3f, seed: f32, smoothness: f32, jitter: f32, metric: u32, minkowski: f32) -> f32 {
  let Pi = floor(P);
  let Pc = fract(P) - 0.5;
  let t = cellularSmoothTemperature(smoothness);
  var nearest = 100.0;
  var sum = 0.0;
  for (var n = 0; n < 125; n++) {
    let c = cellularBlockCell3D(n, 5) - 2.0;
    let compared = cellularPeriodic3DPoint(Pi, Pc, c, period, seed, jitter, metric, minkowski);
    cellularSmoothFold(&nearest, &sum, cellularMetricDistance(vec2f(compared), metric).x, t);
  }
  // Manhattan F1 can reach 2.79, Minkowski 13/14 * 3^(1/p): past the shell three cubes away.
  let shell = (metric == CELLULAR_MANHATTAN || metric == CELLULAR_MINKOWSKI) && nearest > cellularOutsideBlock3D(Pc, 1.0, jitter);
  for (var n = 0; n < cellularRing(343, shell); n++) {
    let c = cellularBlockCell3D(n, 7) - 3.0;
    if (shell && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 3.0) { cellularSmoothFold(&nearest, &sum, cellularPeriodic3DPoint(Pi, Pc, c, period, seed, jitter, metric, minkowski), t); }
  }
  return cellularSmoothResult(nearest, sum, smoothness, t);
}
