// webgl-cellular: cellularPeriodic2DF3, cellular2DF3 that tiles, takes a seed and a metric.
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec3 cellularPeriodic2DF3(vec2 P, vec2 period)
//   vec3 cellularPeriodic2DF3(vec2 P, vec2 period, float seed, float jitter)
//
// period, seed, jitter and the metric (CELLULAR_METRIC, CELLULAR_MINKOWSKI_EXPONENT) as in
// cellularPeriodic2D: its points, its search, its ring.
//
// Returns vec3(F1, F2, F3) under the metric: the three least distances over the 3x3 cells
// around P's cell, and the ring two cells away where cellularPeriodic2D searches it. F1 and
// F2 equal cellularPeriodic2D(P, period, seed, jitter) bit for bit (the same values, the two
// least of them).
// Accuracy: F1 is proven exact under every metric, by cellularPeriodic2D's argument. F2 and
// F3 can miss a point two cells away; how often and by how much, per metric: README, Accuracy.
// Cost: 9 points, each with its tiled, seeded hash (three permutations), and the three-value
// insertion per point; the ring's 16 where it is searched.
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.glsl).
#include "cellularPeriodic2D.glsl"
#include "cellular-keep-three.glsl"
#ifndef CELLULAR_PERIODIC_2D_F3_GLSL
#define CELLULAR_PERIODIC_2D_F3_GLSL

vec3 cellularPeriodic2DF3(vec2 P, vec2 period, float seed, float jitter) {
  vec2 Pi = floor(P);
  vec2 Pf = fract(P);
  vec3 F = vec3(100.0); // above any compared value in the block (under 8)
  for (int n = 0; n < 9; n++) cellularKeepThree(F, cellularPeriodic2DPoint(Pi, Pf, cellularBlockCell2D(n, 3) - 1.0, period, seed, jitter));
  // Rare: a point of the ring two cells away could be nearer than F1 (cellular-outside.glsl).
  bool ring = cellularMetricDistance(F.xy).x > cellularOutsideBlock(Pf - 0.5, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(25, ring); n++) {
    vec2 c = cellularBlockCell2D(n, 5) - 2.0;
    if (ring && max(abs(c.x), abs(c.y)) == 2.0) cellularKeepThree(F, cellularPeriodic2DPoint(Pi, Pf, c, period, seed, jitter));
  }
  return vec3(cellularMetricDistance(F.xy), cellularMetricDistance(F.zz).x);
}

vec3 cellularPeriodic2DF3(vec2 P, vec2 period) { return cellularPeriodic2DF3(P, period, 0.0, 1.0); }

#endif
