// webgl-cellular: cellularPeriodicSlice2D, cellularSlice2D that tiles and takes a seed (Euclidean only).
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): a z displacement per feature point
// lets a 2D search mimic a planar slice of the 3D field. MIT. Written anew here.
//
//   vec2 cellularPeriodicSlice2D(vec2 P, vec2 period)
//   vec2 cellularPeriodicSlice2D(vec2 P, vec2 period, float seed, float jitter)
//
// period, seed and jitter as in cellularPeriodic2D: its tiled, seeded hash per cell; each point
// also sits jitter * oz off the plane, oz from the hash as cellularSlice2D takes it.
// Metric: Euclidean only. Under Manhattan the lifted F1 could reach 13/14 * 2 + 5/12 = 2.27,
// past the ring two cells away (2.07), which this search does not search; so this file refuses
// another CELLULAR_METRIC at compile time and the helpers refuse the option with a CellularError.
//
// Returns vec2(F1, F2), 3D distances from P (in the plane) to the nearest two of those points;
// it tiles with the period.
// Accuracy: F1 is proven exact at every jitter: every point outside the 3x3 block is at least
// the bound of cellular-outside.glsl away in the plane, so at least that far, and where F1
// exceeds it the ring two cells away is searched too; no point beyond that ring is nearer, as
// F1 <= sqrt((13/14)^2 * 2 + (5/12)^2) = 1.38 < 2.07 (the point of P's own cell, lifted: within
// 1/2 + 3/7 per axis in the plane, 5/12 off it). F2 can miss a point two cells away.
// Cost: cellularSlice2D plus three permutations (the seed) and the wraps of P's indices; the
// ring's 16 points where F1 exceeds the bound.
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.glsl).
#include "cellularPeriodic2DCell.glsl"
#include "cellular-point3D.glsl"
#ifndef CELLULAR_PERIODIC_SLICE_2D_GLSL
#define CELLULAR_PERIODIC_SLICE_2D_GLSL
#if CELLULAR_METRIC != CELLULAR_EUCLIDEAN
#error cellularPeriodicSlice2D holds for the Euclidean metric only: leave CELLULAR_METRIC undefined or CELLULAR_EUCLIDEAN
#endif

// The squared distance from (Pf, 0) to the lifted feature point of the cell at offset c.
float cellularPeriodicSlice2DPoint(vec2 Pi, vec2 Pf, vec2 c, vec2 period, float seed, float jitter) {
  float h = cellularPeriodic2DHash(Pi, c, period, seed);
  vec2 d = Pf - (c + 0.5) + jitter * cellular2DOffset(h);
  float dz = jitter * cellular3DOffset(h).z;
  return d.x * d.x + d.y * d.y + dz * dz;
}

vec2 cellularPeriodicSlice2D(vec2 P, vec2 period, float seed, float jitter) {
  vec2 Pi = floor(P);
  vec2 Pf = fract(P);
  vec2 compared = vec2(100.0); // above any squared distance in the block
  for (int n = 0; n < 9; n++) cellularKeepLowest(compared, cellularPeriodicSlice2DPoint(Pi, Pf, cellularBlockCell2D(n, 3) - 1.0, period, seed, jitter));
  // Rare: a point of the ring two cells away could be nearer than F1 (cellular-outside.glsl).
  bool ring = sqrt(compared.x) > cellularOutsideBlock(Pf - 0.5, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(25, ring); n++) {
    vec2 c = cellularBlockCell2D(n, 5) - 2.0;
    if (ring && max(abs(c.x), abs(c.y)) == 2.0) cellularKeepLowest(compared, cellularPeriodicSlice2DPoint(Pi, Pf, c, period, seed, jitter));
  }
  return sqrt(compared);
}

vec2 cellularPeriodicSlice2D(vec2 P, vec2 period) { return cellularPeriodicSlice2D(P, period, 0.0, 1.0); }

#endif
