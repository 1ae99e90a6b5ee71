// webgl-cellular: cellularPeriodic2D, cellular2D that tiles, takes a seed and a metric.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellularPeriodic2D(vec2 P, vec2 period)
//   vec2 cellularPeriodic2D(vec2 P, vec2 period, float seed, float jitter)
//
// period: integers in [1, 289] per axis; the pattern at P and at P + period is the same,
// so a period.x by period.y rectangle tiles with no seam. The wrap happens on the integer
// cell index, before hashing. 289, the plain hash's own repeat, is "untiled".
// seed: an integer in [0, 16], taken mod 17: 17 mutually uncorrelated patterns. It is
// hashed in right after the x index, so each column of cells moves by its own amount
// through the plain hash: the distribution is unchanged, and a seed is not a translation
// of the pattern (two seeds' tiles differ). Why 17: the polynomial is linear modulo 17
// (289 = 17^2), so seeds 17 apart would move every column by the same amount.
// jitter: in [0, 1], 1.0 by default.
// Metric: define CELLULAR_METRIC before this snippet (see cellular-metric.glsl);
// Euclidean by default; for Minkowski also CELLULAR_MINKOWSKI_EXPONENT (p, 3.0 by default).
//
// Returns vec2(F1, F2) under the metric, from a 3x3 cell search. Euclidean F1 lies in
// [0, about 1.3]; Manhattan distances are up to sqrt(2) times larger, Chebyshev smaller;
// Minkowski ones lie between Euclidean and Manhattan for p < 2, between Euclidean and Chebyshev above.
// Cost: cellular2D plus three permutations (the seed) and the wraps of P's indices
// (README: measured).
// Accuracy: F1 is proven exact under every metric at every jitter: where F1 exceeds the bound of
// cellular-outside.glsl (under Manhattan about 1 point in 170 at jitter 1, README), the ring
// of cells two away is searched too. F2 can miss a point two cells away (README: how often).
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.glsl); fract(P) keeps
// fewer bits as |P| grows.
#include "cellular-hash.glsl"
#include "cellular-sort.glsl"
#include "cellular-metric.glsl"
#include "cellular-wrap.glsl"
#include "cellular-outside.glsl"
#ifndef CELLULAR_PERIODIC_2D_GLSL
#define CELLULAR_PERIODIC_2D_GLSL

// Compared distances from Pf to the feature points of the column of cells at x offset i
// (lanes: the y offsets -1, 0, 1), whose hashes are h.
vec3 cellularPeriodic2DColumnDistances(vec2 Pf, vec3 h, float i, float jitter) {
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 dx = Pf.x - (i + 0.5) + jitter * ox;
  vec3 dy = Pf.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  return cellularMetric(dx, dy);
}

// The same from the column's seeded x hash hx and the wrapped y indices iy, for the searches
// that visit one column at a time.
vec3 cellularPeriodic2DColumn(vec2 Pf, vec3 iy, float hx, float i, float jitter) {
  return cellularPeriodic2DColumnDistances(Pf, cellularPermute(hx + iy), i, jitter);
}

// The compared distance from Pf to the feature point of the cell at offset c: for the rare
// ring beyond the block, with the operations of the columns above.
float cellularPeriodic2DPoint(vec2 Pi, vec2 Pf, vec2 c, vec2 period, float seed, float jitter) {
  float hx = cellularPermute(cellularPermute(cellularWrap(Pi.x + c.x, period.x)) + cellularWrap(seed, 17.0));
  float h = cellularPermute(hx + cellularWrap(Pi.y + c.y, period.y));
  float dx = Pf.x - (c.x + 0.5) + jitter * (fract(h * (1.0 / 7.0)) - (3.0 / 7.0));
  float dy = Pf.y - (c.y + 0.5) + jitter * (cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0));
  return cellularMetric(vec3(dx), vec3(dy)).x;
}

vec2 cellularPeriodic2D(vec2 P, vec2 period, float seed, float jitter) {
  vec2 Pi = floor(P);
  vec2 Pf = fract(P);
  vec3 ix = cellularWrap(Pi.x + vec3(-1.0, 0.0, 1.0), period.x);
  vec3 hx = cellularPermute(cellularPermute(ix) + cellularWrap(seed, 17.0));
  vec3 iy = cellularWrap(Pi.y + vec3(-1.0, 0.0, 1.0), period.y);
  // Every hash before any distance, as cellular2D: the chains side by side overlap
  // (llvmpipe: 1.10x column by column; same values).
  vec3 hLeft = cellularPermute(hx.x + iy);
  vec3 hMiddle = cellularPermute(hx.y + iy);
  vec3 hRight = cellularPermute(hx.z + iy);
  vec3 left = cellularPeriodic2DColumnDistances(Pf, hLeft, -1.0, jitter);
  vec3 middle = cellularPeriodic2DColumnDistances(Pf, hMiddle, 0.0, jitter);
  vec3 right = cellularPeriodic2DColumnDistances(Pf, hRight, 1.0, jitter);
  vec3 lo = cellularNearer(left, middle);
  vec3 hi = cellularFarther(left, middle);
  cellularKeepTwo(lo, hi, right);
  vec2 compared = cellularLowestTwo(lo, hi);
  // Rare: a point of the ring two cells away could be nearer than F1 (cellular-outside.glsl).
  bool ring = cellularMetricDistance(compared).x > cellularOutsideBlock(Pf - 0.5, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(25, ring); n++) {
    vec2 c = cellularBlockCell2D(n, 5) - 2.0;
    if (ring && max(abs(c.x), abs(c.y)) == 2.0) cellularKeepLowest(compared, cellularPeriodic2DPoint(Pi, Pf, c, period, seed, jitter));
  }
  return cellularMetricDistance(compared);
}

vec2 cellularPeriodic2D(vec2 P, vec2 period) { return cellularPeriodic2D(P, period, 0.0, 1.0); }

#endif
