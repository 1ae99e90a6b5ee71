// webgl-cellular: cellularPeriodic3DF3, cellular3DF3 that tiles, takes a seed and a metric (WGSL).
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
// The twin of glsl/cellularPeriodic3DF3.glsl, operation for operation, so its values are the same.
//
//   fn cellularPeriodic3DF3(P: vec3f, period: vec3f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> vec3f
//       (the GLSL defaults: seed 0.0, jitter 1.0, metric CELLULAR_EUCLIDEAN)
//
// period, seed, jitter, metric and minkowski as in cellularPeriodic3D: its points, its
// search, its shells.
//
// Returns vec3f(F1, F2, F3) under the metric: the three least distances over the 3x3x3 cubes
// and the shells two and three cubes away where cellularPeriodic3D searches them. F1 and F2
// equal cellularPeriodic3D's bit for bit.
// Accuracy: F1 is proven exact under every metric, by cellularPeriodic3D's argument. F2 and
// F3 can miss a point two cubes away; how often and by how much, per metric: README, Accuracy.
// Cost: 27 points, each with its tiled, seeded hash, and the three-value insertion per point;
// the shells' 98 (and 218) where they are searched.
// Precision: the wrap is exact while |P| < 2^20.
#include "cellularPeriodic3D.wgsl"
#include "cellular-keep-three.wgsl"

fn cellularPeriodic3DF3(P: vec3f, period: vec3f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> vec3f {
  let Pi = floor(P);
  let Pc = fract(P) - 0.5;
  var F = vec3f(100.0); // above any compared value in the block (under 12)
  for (var n = 0; n < 27; n++) { cellularKeepThree(&F, cellularPeriodic3DPoint(Pi, Pc, cellularBlockCell3D(n, 3) - 1.0, period, seed, jitter, metric, minkowski)); }
  // Rare: a point of the shell two cubes away could be nearer than F1 (cellular-outside.wgsl).
  let ring = cellularMetricDistance(F.xy, metric).x > cellularOutsideBlock3D(Pc, 0.0, jitter);
  for (var n = 0; n < cellularRing(125, ring); n++) {
    let c = cellularBlockCell3D(n, 5) - 2.0;
    if (ring && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 2.0) { cellularKeepThree(&F, cellularPeriodic3DPoint(Pi, Pc, c, period, seed, jitter, metric, minkowski)); }
  }
  // Manhattan F1 can reach 2.79, Minkowski 13/14 * 3^(1/p): past the shell three cubes away.
  let shell = (metric == CELLULAR_MANHATTAN || metric == CELLULAR_MINKOWSKI) && ring && F.x > cellularOutsideBlock3D(Pc, 1.0, jitter);
  for (var n = 0; n < cellularRing(343, shell); n++) {
    let c = cellularBlockCell3D(n, 7) - 3.0;
    if (shell && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 3.0) { cellularKeepThree(&F, cellularPeriodic3DPoint(Pi, Pc, c, period, seed, jitter, metric, minkowski)); }
  }
  return vec3f(cellularMetricDistance(F.xy, metric), cellularMetricDistance(F.zz, metric).x);
}
