// webgl-cellular: cellularPeriodic3DF3, cellular3DF3 that tiles, takes a seed and a metric.
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec3 cellularPeriodic3DF3(vec3 P, vec3 period)
//   vec3 cellularPeriodic3DF3(vec3 P, vec3 period, float seed, float jitter)
//
// period, seed, jitter and the metric (CELLULAR_METRIC, CELLULAR_MINKOWSKI_EXPONENT) as in
// cellularPeriodic3D: its points, its search, its shells.
//
// Returns vec3(F1, F2, F3) under the metric: the three least distances over the 3x3x3 cubes
// around P's cube, and the shells two and three cubes away where cellularPeriodic3D searches
// them. F1 and F2 equal cellularPeriodic3D(P, period, seed, jitter) bit for bit.
// Accuracy: F1 is proven exact under every metric, by cellularPeriodic3D's argument. F2 and
// F3 can miss a point two cubes away; how often and by how much, per metric: README, Accuracy.
// Cost: 27 points, each with its tiled, seeded hash (four permutations), and the three-value
// insertion per point; the shells' 98 (and 218) where they are searched.
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.glsl).
#include "cellularPeriodic3D.glsl"
#include "cellular-keep-three.glsl"
#ifndef CELLULAR_PERIODIC_3D_F3_GLSL
#define CELLULAR_PERIODIC_3D_F3_GLSL

vec3 cellularPeriodic3DF3(vec3 P, vec3 period, float seed, float jitter) {
  vec3 Pi = floor(P);
  vec3 Pc = fract(P) - 0.5;
  vec3 F = vec3(100.0); // above any compared value in the block (under 12)
  for (int n = 0; n < 27; n++) cellularKeepThree(F, cellularPeriodic3DPoint(Pi, Pc, cellularBlockCell3D(n, 3) - 1.0, period, seed, jitter));
  // Rare: a point of the shell two cubes away could be nearer than F1 (cellular-outside.glsl).
  bool ring = cellularMetricDistance(F.xy).x > cellularOutsideBlock(Pc, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(125, ring); n++) {
    vec3 c = cellularBlockCell3D(n, 5) - 2.0;
    if (ring && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 2.0) cellularKeepThree(F, cellularPeriodic3DPoint(Pi, Pc, c, period, seed, jitter));
  }
#if CELLULAR_METRIC == CELLULAR_MANHATTAN || CELLULAR_METRIC == CELLULAR_MINKOWSKI
  // Manhattan F1 can reach 2.79, Minkowski 13/14 * 3^(1/p): past the shell three cubes away.
  bool shell = ring && F.x > cellularOutsideBlock(Pc, 1.0, jitter);
  for (int n = 0; n < CELLULAR_RING(343, shell); n++) {
    vec3 c = cellularBlockCell3D(n, 7) - 3.0;
    if (shell && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 3.0) cellularKeepThree(F, cellularPeriodic3DPoint(Pi, Pc, c, period, seed, jitter));
  }
#endif
  return vec3(cellularMetricDistance(F.xy), cellularMetricDistance(F.zz).x);
}

vec3 cellularPeriodic3DF3(vec3 P, vec3 period) { return cellularPeriodic3DF3(P, period, 0.0, 1.0); }

#endif
