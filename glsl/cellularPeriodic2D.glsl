// webgl-cellular: cellularPeriodic2D, cellular2D that tiles, takes a seed and a metric.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellularPeriodic2D(vec2 P, vec2 period)
//   vec2 cellularPeriodic2D(vec2 P, vec2 period, float seed, float jitter)
//
// period: integers in [1, 289] per axis; the pattern at P and at P + period is the same,
// so a period.x by period.y square tiles with no seam. The wrap happens on the integer
// cell index, before hashing. 289, the plain hash's own repeat, is "untiled".
// seed: an integer in [0, 288]; each seed is an independent pattern, hashed like a third
// coordinate (the z of cellular3D), so every seed has the plain hash's distribution.
// jitter: in [0, 1], 1.0 by default.
// Metric: define CELLULAR_METRIC before this snippet (see cellular-metric.glsl);
// Euclidean by default.
//
// Returns vec2(F1, F2) under the metric, from a 3x3 cell search. Euclidean F1 lies in
// [0, about 1.3]; Manhattan distances are up to sqrt(2) times larger, Chebyshev smaller.
// Cost: cellular2D plus one permutation per cell (the seed) and the wraps of P's indices.
// Accuracy: Euclidean as cellular2D. Chebyshev F1 is exact: a point two cells away is more
// than 1 + 1/14 away on one axis, the point of P's own cell at most 13/14 on each.
// Manhattan F1 and every F2 can miss a point two cells away (README: how often).
#include "cellular-hash.glsl"
#include "cellular-sort.glsl"
#include "cellular-metric.glsl"
#include "cellular-wrap.glsl"
#ifndef CELLULAR_PERIODIC_2D_GLSL
#define CELLULAR_PERIODIC_2D_GLSL

// Compared distances from Pf to the feature points of the column of cells at x offset i
// (lanes: the y offsets -1, 0, 1). hx is the column's x hash, iy the wrapped y indices.
vec3 cellularPeriodic2DColumn(vec2 Pf, vec3 iy, float hx, float seed, float i, float jitter) {
  vec3 h = cellularPermute(cellularPermute(hx + iy) + seed);
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 dx = Pf.x - (i + 0.5) + jitter * ox;
  vec3 dy = Pf.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  return cellularMetric(dx, dy);
}

vec2 cellularPeriodic2D(vec2 P, vec2 period, float seed, float jitter) {
  vec2 Pi = floor(P);
  vec2 Pf = fract(P);
  float s = cellularWrap(seed, 289.0);
  vec3 hx = cellularPermute(cellularWrap(Pi.x + vec3(-1.0, 0.0, 1.0), period.x));
  vec3 iy = cellularWrap(Pi.y + vec3(-1.0, 0.0, 1.0), period.y);
  vec3 left = cellularPeriodic2DColumn(Pf, iy, hx.x, s, -1.0, jitter);
  vec3 middle = cellularPeriodic2DColumn(Pf, iy, hx.y, s, 0.0, jitter);
  vec3 right = cellularPeriodic2DColumn(Pf, iy, hx.z, s, 1.0, jitter);
  vec3 lo = min(left, middle);
  vec3 hi = max(left, middle);
  cellularKeepTwo(lo, hi, right);
  return cellularMetricDistance(cellularLowestTwo(lo, hi));
}

vec2 cellularPeriodic2D(vec2 P, vec2 period) { return cellularPeriodic2D(P, period, 0.0, 1.0); }

#endif
