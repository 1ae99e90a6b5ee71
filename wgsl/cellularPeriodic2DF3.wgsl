// webgl-cellular: cellularPeriodic2DF3, cellular2DF3 that tiles, takes a seed and a metric (WGSL).
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
// The twin of glsl/cellularPeriodic2DF3.glsl, operation for operation, so its values are the same.
//
//   fn cellularPeriodic2DF3(P: vec2f, period: vec2f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> vec3f
//       (the GLSL defaults: seed 0.0, jitter 1.0, metric CELLULAR_EUCLIDEAN)
//
// period, seed, jitter, metric and minkowski as in cellularPeriodic2D: its points, its
// search, its ring.
//
// Returns vec3f(F1, F2, F3) under the metric: the three least distances over the 3x3 cells
// and the ring two cells away where cellularPeriodic2D searches it. F1 and F2 equal
// cellularPeriodic2D's bit for bit.
// Accuracy: F1 is proven exact under every metric, by cellularPeriodic2D's argument. F2 and
// F3 can miss a point two cells away; how often and by how much, per metric: README, Accuracy.
// Cost: 9 points, each with its tiled, seeded hash, and the three-value insertion per point;
// the ring's 16 where it is searched.
// Precision: the wrap is exact while |P| < 2^20.
#include "cellularPeriodic2D.wgsl"
#include "cellular-keep-three.wgsl"

fn cellularPeriodic2DF3(P: vec2f, period: vec2f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> vec3f {
  let Pi = floor(P);
  let Pf = fract(P);
  var F = vec3f(100.0); // above any compared value in the block (under 8)
  for (var n = 0; n < 9; n++) { cellularKeepThree(&F, cellularPeriodic2DPoint(Pi, Pf, cellularBlockCell2D(n, 3) - 1.0, period, seed, jitter, metric, minkowski)); }
  // Rare: a point of the ring two cells away could be nearer than F1 (cellular-outside.wgsl).
  let ring = cellularMetricDistance(F.xy, metric).x > cellularOutsideBlock2D(Pf - 0.5, 0.0, jitter);
  for (var n = 0; n < cellularRing(25, ring); n++) {
    let c = cellularBlockCell2D(n, 5) - 2.0;
    if (ring && max(abs(c.x), abs(c.y)) == 2.0) { cellularKeepThree(&F, cellularPeriodic2DPoint(Pi, Pf, c, period, seed, jitter, metric, minkowski)); }
  }
  return vec3f(cellularMetricDistance(F.xy, metric), cellularMetricDistance(F.zz, metric).x);
}
