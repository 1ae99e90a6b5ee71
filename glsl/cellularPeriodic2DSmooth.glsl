// webgl-cellular: cellularPeriodic2DSmooth, cellular2DSmooth that tiles, takes a seed and a metric.
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Smooth minimum:
// Inigo Quilez, "Smooth Voronoi" (2012); Blender's Voronoi "Smooth F1". Written anew here.
//
//   float cellularPeriodic2DSmooth(vec2 P, vec2 period, float smoothness)
//   float cellularPeriodic2DSmooth(vec2 P, vec2 period, float seed, float smoothness, float jitter)
//
// Arguments: P, then the configurable ones (period, seed), then the function's own
// (smoothness), then jitter, as every configurable function orders them.
// period, seed, jitter and the metric (CELLULAR_METRIC, CELLULAR_MINKOWSKI_EXPONENT) as in
// cellularPeriodic2D: its tiled, seeded points. smoothness as in cellular2DSmooth.
//
// Returns -t ln(sum of exp(-d / t)) over the distances d under the metric from P to the
// feature points of the 5x5 cells around P's cell, t = smoothness / 8. smoothness 0 gives
// cellularPeriodic2D's F1 exactly under every metric: F1 <= 13/14 * 2^(1/p) <= 1.86 (p = 1,
// Manhattan), and a point three cells away is at least 2.07 from P along one axis, so at
// least that far under every metric.
// Range: in [F1 - t ln 25, F1] under the metric.
// Accuracy: every metric is at least the distance along one axis, so cellular2DSmooth's bound
// holds under each with F1 the metric's: the points beyond the 5x5 cells would lower it by at most
// t * sum over rings m >= 3 of 8m exp(-(m - max|fract(P) - 1/2| - 3/7 jitter - F1) / t)
// (README, Accuracy: the error measured per metric against a 9x9 brute force).
// Cost: 25 points, each with its tiled, seeded hash (three permutations), a square root or
// the metric, and an exponential; one logarithm.
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.glsl).
#include "cellularPeriodic2D.glsl"
#include "cellular-smooth.glsl"
#ifndef CELLULAR_PERIODIC_2D_SMOOTH_GLSL
#define CELLULAR_PERIODIC_2D_SMOOTH_GLSL

float cellularPeriodic2DSmooth(vec2 P, vec2 period, float seed, float smoothness, float jitter) {
  vec2 Pi = floor(P);
  vec2 Pf = fract(P);
  float t = cellularSmoothTemperature(smoothness);
  float nearest = 100.0;
  float sum = 0.0;
  for (int n = 0; n < 25; n++) {
    vec2 c = cellularBlockCell2D(n, 5) - 2.0;
    float compared = cellularPeriodic2DPoint(Pi, Pf, c, period, seed, jitter);
    cellularSmoothFold(nearest, sum, cellularMetricDistance(vec2(compared)).x, t);
  }
  return cellularSmoothResult(nearest, sum, smoothness, t);
}

float cellularPeriodic2DSmooth(vec2 P, vec2 period, float smoothness) { return cellularPeriodic2DSmooth(P, period, 0.0, smoothness, 1.0); }

#endif
