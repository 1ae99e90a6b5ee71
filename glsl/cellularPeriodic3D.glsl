// webgl-cellular: cellularPeriodic3D, cellular3D that tiles, takes a seed and a metric.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellularPeriodic3D(vec3 P, vec3 period)
//   vec2 cellularPeriodic3D(vec3 P, vec3 period, float seed, float jitter)
//
// period: integers in [1, 289] per axis; the pattern at P and at P + period is the same,
// so a box of period.x by period.y by period.z tiles with no seam (a period in z loops an
// animation). The wrap happens on the integer cell index, before hashing; 289 is "untiled".
// seed: an integer in [0, 16], taken mod 17: 17 mutually uncorrelated patterns; each column
// of cubes moves by its own amount through the plain hash (see cellularPeriodic2D).
// jitter: in [0, 1], 1.0 by default.
// Metric: define CELLULAR_METRIC before this snippet (see cellular-metric.glsl);
// Euclidean by default; for Minkowski also CELLULAR_MINKOWSKI_EXPONENT (p, 3.0 by default).
//
// Returns vec2(F1, F2) under the metric, from a 3x3x3 cell search. Euclidean F1 lies in
// [0, about 1.5]; Manhattan distances are up to sqrt(3) times larger, Chebyshev smaller;
// Minkowski ones lie between Euclidean and Manhattan for p < 2, between Euclidean and Chebyshev above.
// Cost: cellular3D plus three permutations (the seed) and the wraps of P's indices.
// Accuracy: F1 is proven exact under every metric at every jitter: where F1 exceeds the bound of
// cellular-outside.glsl (under Manhattan about 1 point in 17 at jitter 1, README), the shell
// of cubes two away is searched too, and under Manhattan, whose F1 reaches 2.79, and
// Minkowski with p < 1.37 (F1 up to 13/14 * 3^(1/p)), the shell three away where F1 still
// exceeds the bound. F2 can miss a point two cells away.
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.glsl); fract(P) keeps
// fewer bits as |P| grows.
#include "cellular-hash.glsl"
#include "cellular-point3D.glsl"
#include "cellular-sort.glsl"
#include "cellular-metric.glsl"
#include "cellular-wrap.glsl"
#include "cellular-outside.glsl"
#ifndef CELLULAR_PERIODIC_3D_GLSL
#define CELLULAR_PERIODIC_3D_GLSL

// Compared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k), whose hashes are h; the lanes are the x offsets.
vec3 cellularPeriodic3DRowDistances(vec3 Pc, vec3 h, float j, float k, float jitter) {
  vec3 ox;
  vec3 oy;
  vec3 oz;
  cellular3DOffsets(h, ox, oy, oz);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - j + jitter * oy;
  vec3 dz = Pc.z - k + jitter * oz;
  return cellularMetric(dx, dy, dz);
}

// The same from the row's hash hxy and iz, the wrapped z index of layer k, for the searches
// that visit one row at a time.
vec3 cellularPeriodic3DRow(vec3 Pc, vec3 hxy, float iz, float j, float k, float jitter) {
  return cellularPeriodic3DRowDistances(Pc, cellularPermute(hxy + iz), j, k, jitter);
}

// The compared distance from Pc to the feature point of the cube at offset c: for the rare
// shells beyond the block, with the operations of the rows above.
float cellularPeriodic3DPoint(vec3 Pi, vec3 Pc, vec3 c, vec3 period, float seed, float jitter) {
  float hx = cellularPermute(cellularPermute(cellularWrap(Pi.x + c.x, period.x)) + cellularWrap(seed, 17.0));
  float hxy = cellularPermute(hx + cellularWrap(Pi.y + c.y, period.y));
  float h = cellularPermute(hxy + cellularWrap(Pi.z + c.z, period.z));
  vec3 d = Pc - c + jitter * cellular3DOffset(h);
  return cellularMetric(vec3(d.x), vec3(d.y), vec3(d.z)).x;
}

vec2 cellularPeriodic3D(vec3 P, vec3 period, float seed, float jitter) {
  vec3 Pi = floor(P);
  vec3 Pc = fract(P) - 0.5;
  vec3 ix = cellularWrap(Pi.x + vec3(-1.0, 0.0, 1.0), period.x);
  vec3 hx = cellularPermute(cellularPermute(ix) + cellularWrap(seed, 17.0));
  vec3 iy = cellularWrap(Pi.y + vec3(-1.0, 0.0, 1.0), period.y);
  vec3 iz = cellularWrap(Pi.z + vec3(-1.0, 0.0, 1.0), period.z);
  vec3 hxyBelow = cellularPermute(hx + iy.x);
  vec3 hxyLevel = cellularPermute(hx + iy.y);
  vec3 hxyAbove = cellularPermute(hx + iy.z);
  // Every hash before any distance, as cellular3D: the nine chains side by side overlap
  // (llvmpipe: 1.12x row by row; same values).
  vec3 hBelowBack = cellularPermute(hxyBelow + iz.x);
  vec3 hLevelBack = cellularPermute(hxyLevel + iz.x);
  vec3 hAboveBack = cellularPermute(hxyAbove + iz.x);
  vec3 hBelow = cellularPermute(hxyBelow + iz.y);
  vec3 hLevel = cellularPermute(hxyLevel + iz.y);
  vec3 hAbove = cellularPermute(hxyAbove + iz.y);
  vec3 hBelowFront = cellularPermute(hxyBelow + iz.z);
  vec3 hLevelFront = cellularPermute(hxyLevel + iz.z);
  vec3 hAboveFront = cellularPermute(hxyAbove + iz.z);
  vec3 d0 = cellularPeriodic3DRowDistances(Pc, hBelowBack, -1.0, -1.0, jitter);
  vec3 d1 = cellularPeriodic3DRowDistances(Pc, hLevelBack, 0.0, -1.0, jitter);
  vec3 lo = cellularNearer(d0, d1);
  vec3 hi = cellularFarther(d0, d1);
  cellularKeepTwo(lo, hi, cellularPeriodic3DRowDistances(Pc, hAboveBack, 1.0, -1.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic3DRowDistances(Pc, hBelow, -1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic3DRowDistances(Pc, hLevel, 0.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic3DRowDistances(Pc, hAbove, 1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic3DRowDistances(Pc, hBelowFront, -1.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic3DRowDistances(Pc, hLevelFront, 0.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic3DRowDistances(Pc, hAboveFront, 1.0, 1.0, jitter));
  vec2 compared = cellularLowestTwo(lo, hi);
  // Rare: a point of the shell two cubes away could be nearer than F1 (cellular-outside.glsl).
  bool ring = cellularMetricDistance(compared).x > cellularOutsideBlock(Pc, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(125, ring); n++) {
    vec3 c = cellularBlockCell3D(n, 5) - 2.0;
    if (ring && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 2.0) cellularKeepLowest(compared, cellularPeriodic3DPoint(Pi, Pc, c, period, seed, jitter));
  }
#if CELLULAR_METRIC == CELLULAR_MANHATTAN || CELLULAR_METRIC == CELLULAR_MINKOWSKI
  // Manhattan F1 can reach 3 * 13/14 = 2.79, past the shell three cubes away (2.07);
  // Minkowski F1 can reach 13/14 * 3^(1/p), past it for p < 1.37.
  bool shell = ring && compared.x > cellularOutsideBlock(Pc, 1.0, jitter);
  for (int n = 0; n < CELLULAR_RING(343, shell); n++) {
    vec3 c = cellularBlockCell3D(n, 7) - 3.0;
    if (shell && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 3.0) cellularKeepLowest(compared, cellularPeriodic3DPoint(Pi, Pc, c, period, seed, jitter));
  }
#endif
  return cellularMetricDistance(compared);
}

vec2 cellularPeriodic3D(vec3 P, vec3 period) { return cellularPeriodic3D(P, period, 0.0, 1.0); }

#endif
