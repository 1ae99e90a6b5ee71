// webgl-cellular: cellularPeriodic3DSmooth, cellular3DSmooth that tiles, takes a seed and a metric.
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Smooth minimum:
// Inigo Quilez, "Smooth Voronoi" (2012); Blender's Voronoi "Smooth F1". Written anew here.
//
//   float cellularPeriodic3DSmooth(vec3 P, vec3 period, float smoothness)
//   float cellularPeriodic3DSmooth(vec3 P, vec3 period, float seed, float smoothness, float jitter)
//
// Arguments: P, then the configurable ones (period, seed), then smoothness, then jitter.
// period, seed, jitter and the metric (CELLULAR_METRIC, CELLULAR_MINKOWSKI_EXPONENT) as in
// cellularPeriodic3D: its tiled, seeded points. smoothness as in cellular3DSmooth.
//
// Returns -t ln(sum of exp(-d / t)) over the distances d under the metric from P to the
// feature points of the 5x5x5 cubes around P's cube, t = smoothness / 8, and under
// Manhattan and Minkowski also the shell three cubes away where the nearest distance of
// the 5x5x5 cubes exceeds cellular-outside.glsl's bound for it: there F1 (up to 2.79 under
// Manhattan) can lie past 2.07, the least distance of that shell. So smoothness 0 gives
// cellularPeriodic3D's F1 exactly under every metric (its proof: every metric is at least
// the distance along one axis).
// Range: in [F1 - t ln 125, F1] under the metric (F1 - t ln 343 where the shell is summed).
// Accuracy: the points beyond the cubes summed (m0 = 3 shells out, 4 where the shell is summed)
// would lower it by at most t * sum over shells m >= m0 of ((2m+1)^3 - (2m-1)^3)
// exp(-(m - max|fract(P) - 1/2| - 3/7 jitter - F1) / t), F1 the metric's (README, Accuracy:
// the error measured per metric against a 9x9x9 brute force).
// Cost: 125 points, each with its tiled, seeded hash (four permutations), a square root or
// the metric, and an exponential; one logarithm; the shell's 218 more where it is summed.
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.glsl).
#include "cellularPeriodic3D.glsl"
#include "cellular-smooth.glsl"
#ifndef CELLULAR_PERIODIC_3D_SMOOTH_GLSL
#define CELLULAR_PERIODIC_3D_SMOOTH_GLSL

float cellularPeriodic3DSmooth(vec3 P, vec3 period, float seed, float smoothness, float jitter) {
  vec3 Pi = floor(P);
  vec3 Pc = fract(P) - 0.5;
  float t = cellularSmoothTemperature(smoothness);
  float nearest = 100.0;
  float sum = 0.0;
  for (int n = 0; n < 125; n++) {
    vec3 c = cellularBlockCell3D(n, 5) - 2.0;
    float compared = cellularPeriodic3DPoint(Pi, Pc, c, period, seed, jitter);
    cellularSmoothFold(nearest, sum, cellularMetricDistance(vec2(compared)).x, t);
  }
#if CELLULAR_METRIC == CELLULAR_MANHATTAN || CELLULAR_METRIC == CELLULAR_MINKOWSKI
  // Manhattan F1 can reach 2.79, Minkowski 13/14 * 3^(1/p): past the shell three cubes away.
  bool shell = nearest > cellularOutsideBlock(Pc, 1.0, jitter);
  for (int n = 0; n < CELLULAR_RING(343, shell); n++) {
    vec3 c = cellularBlockCell3D(n, 7) - 3.0;
    if (shell && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 3.0) cellularSmoothFold(nearest, sum, cellularPeriodic3DPoint(Pi, Pc, c, period, seed, jitter), t);
  }
#endif
  return cellularSmoothResult(nearest, sum, smoothness, t);
}

float cellularPeriodic3DSmooth(vec3 P, vec3 period, float smoothness) { return cellularPeriodic3DSmooth(P, period, 0.0, smoothness, 1.0); }

#endif
