// webgl-cellular: cellularPeriodic4D, cellular4D that tiles, takes a seed and a metric.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT, extended to a fourth
// axis; the rings that make F1 exact are ours. Written anew here.
//
//   vec2 cellularPeriodic4D(vec4 P, vec4 period)
//   vec2 cellularPeriodic4D(vec4 P, vec4 period, float seed, float jitter)
//
// period: integers in [1, 289] per axis; the pattern at P and at P + period is the same,
// so a period in w loops an animation exactly (and (z, w) on a circle need not). The wrap
// happens on the integer cell index, before hashing; 289 is "untiled".
// seed: an integer in [0, 16], taken mod 17: 17 mutually uncorrelated patterns, as in
// cellularPeriodic3D. jitter: in [0, 1], 1.0 by default.
// Metric: define CELLULAR_METRIC before this snippet (see cellular-metric.glsl);
// Euclidean by default; for Minkowski also CELLULAR_MINKOWSKI_EXPONENT (p, 3.0 by default).
//
// Returns vec2(F1, F2) under the metric, from a 3x3x3x3 cell search over cellular4D's
// points (untiled and seed 0: not cellular4D's pattern, whose hash does not wrap).
// Euclidean F1 lies in [0, 13/7]; Manhattan up to 3.71, Chebyshev up to 13/14.
// Cost: cellular4D plus three permutations (the seed) and the wraps of P's indices;
// Minkowski five pow a point.
// Accuracy: F1 is proven exact under every metric at every jitter: where F1 exceeds the bound
// of cellular-outside.glsl, the shell of cells two away is searched too; under Manhattan,
// whose F1 reaches 3 * 13/14 + 11/12 = 3.70, and Minkowski (F1 up to 13/14 * 4^(1/p)), the
// shells three and four away where F1 still exceeds each bound (README, Accuracy: argument 1).
// F2 can miss a point two cells away. Under GLSL ES 1.00 (constant trip counts) the shell
// loops run every time, 625 cells and, under Manhattan or Minkowski, 2401 and 6561 more:
// slow there; ES 3.00 skips them where they are not taken.
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.glsl); fract(P) keeps
// fewer bits as |P| grows.
#include "cellular-hash.glsl"
#include "cellular-point3D.glsl"
#include "cellular-sort.glsl"
#include "cellular-metric.glsl"
#include "cellular-wrap.glsl"
#include "cellular-outside.glsl"
#include "cellular-point4D.glsl"
#ifndef CELLULAR_PERIODIC_4D_GLSL
#define CELLULAR_PERIODIC_4D_GLSL

// Compared distances from Pc (P relative to its cell's centre) to the feature points of the
// row of cells at offsets (-1..1, j, k, l); the lanes are the x offsets. hxyz is the row's
// hash before w, iw the wrapped w index of offset l.
vec3 cellularPeriodic4DRow(vec4 Pc, vec3 hxyz, float iw, float j, float k, float l, float jitter) {
  vec3 h = cellularPermute(hxyz + iw);
  vec3 ox;
  vec3 oy;
  vec3 oz;
  cellular3DOffsets(h, ox, oy, oz);
  vec3 ow = fract(cellularPermute(h) * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - j + jitter * oy;
  vec3 dz = Pc.z - k + jitter * oz;
  vec3 dw = Pc.w - l + jitter * ow;
  return cellularMetric(dx, dy, dz, dw);
}

// Folds the three rows at offsets (-1..1, j, k, -1..1) into the per-lane smallest pair;
// iz is the wrapped z index of offset k, iw the wrapped w indices.
void cellularPeriodic4DKeepColumn(inout vec3 lo, inout vec3 hi, vec4 Pc, vec3 hxy, float iz, vec3 iw, float j, float k, float jitter) {
  vec3 hxyz = cellularPermute(hxy + iz);
  cellularKeepTwo(lo, hi, cellularPeriodic4DRow(Pc, hxyz, iw.x, j, k, -1.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic4DRow(Pc, hxyz, iw.y, j, k, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic4DRow(Pc, hxyz, iw.z, j, k, 1.0, jitter));
}

// The compared distance from Pc to the feature point of the cell at offset c: for the rare
// shells beyond the block, with the operations of the rows above.
float cellularPeriodic4DPoint(vec4 Pi, vec4 Pc, vec4 c, vec4 period, float seed, float jitter) {
  float hx = cellularPermute(cellularPermute(cellularWrap(Pi.x + c.x, period.x)) + cellularWrap(seed, 17.0));
  float hxy = cellularPermute(hx + cellularWrap(Pi.y + c.y, period.y));
  float hxyz = cellularPermute(hxy + cellularWrap(Pi.z + c.z, period.z));
  vec4 d = Pc - c + jitter * cellular4DOffset(cellularPermute(hxyz + cellularWrap(Pi.w + c.w, period.w)));
  return cellularMetric(vec3(d.x), vec3(d.y), vec3(d.z), vec3(d.w)).x;
}

vec2 cellularPeriodic4D(vec4 P, vec4 period, float seed, float jitter) {
  vec4 Pi = floor(P);
  vec4 Pc = fract(P) - 0.5;
  vec3 ix = cellularWrap(Pi.x + vec3(-1.0, 0.0, 1.0), period.x);
  vec3 hx = cellularPermute(cellularPermute(ix) + cellularWrap(seed, 17.0));
  vec3 iy = cellularWrap(Pi.y + vec3(-1.0, 0.0, 1.0), period.y);
  vec3 iz = cellularWrap(Pi.z + vec3(-1.0, 0.0, 1.0), period.z);
  vec3 iw = cellularWrap(Pi.w + vec3(-1.0, 0.0, 1.0), period.w);
  vec3 hxyBelow = cellularPermute(hx + iy.x);
  vec3 hxyLevel = cellularPermute(hx + iy.y);
  vec3 hxyAbove = cellularPermute(hx + iy.z);
  // Every compared value of the block is below 16 (at most 4 axes of 1.93: 14.9 squared,
  // 7.7 Manhattan), so these start above all of them.
  vec3 lo = vec3(16.0);
  vec3 hi = vec3(16.0);
  cellularPeriodic4DKeepColumn(lo, hi, Pc, hxyBelow, iz.x, iw, -1.0, -1.0, jitter);
  cellularPeriodic4DKeepColumn(lo, hi, Pc, hxyLevel, iz.x, iw, 0.0, -1.0, jitter);
  cellularPeriodic4DKeepColumn(lo, hi, Pc, hxyAbove, iz.x, iw, 1.0, -1.0, jitter);
  cellularPeriodic4DKeepColumn(lo, hi, Pc, hxyBelow, iz.y, iw, -1.0, 0.0, jitter);
  cellularPeriodic4DKeepColumn(lo, hi, Pc, hxyLevel, iz.y, iw, 0.0, 0.0, jitter);
  cellularPeriodic4DKeepColumn(lo, hi, Pc, hxyAbove, iz.y, iw, 1.0, 0.0, jitter);
  cellularPeriodic4DKeepColumn(lo, hi, Pc, hxyBelow, iz.z, iw, -1.0, 1.0, jitter);
  cellularPeriodic4DKeepColumn(lo, hi, Pc, hxyLevel, iz.z, iw, 0.0, 1.0, jitter);
  cellularPeriodic4DKeepColumn(lo, hi, Pc, hxyAbove, iz.z, iw, 1.0, 1.0, jitter);
  vec2 compared = cellularLowestTwo(lo, hi);
  // Rare: a point of the shell two cells away could be nearer than F1 (cellular-outside.glsl).
  bool ring = cellularMetricDistance(compared).x > cellularOutsideBlock(Pc, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(625, ring); n++) {
    vec4 c = cellularBlockCell4D(n, 5) - 2.0;
    vec4 a = abs(c);
    if (ring && max(max(a.x, a.y), max(a.z, a.w)) == 2.0) cellularKeepLowest(compared, cellularPeriodic4DPoint(Pi, Pc, c, period, seed, jitter));
  }
#if CELLULAR_METRIC == CELLULAR_MANHATTAN || CELLULAR_METRIC == CELLULAR_MINKOWSKI
  // Manhattan F1 can reach 3.70, past the shells three (2.07) and four (3.07) cells away;
  // Minkowski F1 can reach 13/14 * 4^(1/p): past 2.07 only for p < 1.73, past 3.07 only for p < 1.16.
  bool shell3 = ring && compared.x > cellularOutsideBlock(Pc, 1.0, jitter);
  for (int n = 0; n < CELLULAR_RING(2401, shell3); n++) {
    vec4 c = cellularBlockCell4D(n, 7) - 3.0;
    vec4 a = abs(c);
    if (shell3 && max(max(a.x, a.y), max(a.z, a.w)) == 3.0) cellularKeepLowest(compared, cellularPeriodic4DPoint(Pi, Pc, c, period, seed, jitter));
  }
  bool shell4 = shell3 && compared.x > cellularOutsideBlock(Pc, 2.0, jitter);
  for (int n = 0; n < CELLULAR_RING(6561, shell4); n++) {
    vec4 c = cellularBlockCell4D(n, 9) - 4.0;
    vec4 a = abs(c);
    if (shell4 && max(max(a.x, a.y), max(a.z, a.w)) == 4.0) cellularKeepLowest(compared, cellularPeriodic4DPoint(Pi, Pc, c, period, seed, jitter));
  }
#endif
  return cellularMetricDistance(compared);
}

vec2 cellularPeriodic4D(vec4 P, vec4 period) { return cellularPeriodic4D(P, period, 0.0, 1.0); }

#endif
