// webgl-cellular: cellular3D, 3D cellular (Worley) noise over a 3x3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular3D(vec3 P)                 jitter 1.0
//   vec2 cellular3D(vec3 P, float jitter)   jitter in [0, 1]: 0 is a cubic grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cube. F1 lies in [0, 1.61): the point of P's own cube is never
// farther; in practice F1 and F2 both stay below about 1.3.
// Cost: 27 feature points; the slowest, about a third of cellular2D, a third of cellular2x2x2.
// Accuracy: F1 is exact for jitter <= 0.839, as an exhaustive walk over the hash's whole
// 289^3 period proves (bench/period-walk.js; README, Accuracy). Above it, in rare spots, a
// point two cubes away is nearer (P = (56.0198, 66.1186, 99.8539), jitter 1: F1 1.10191,
// true 1.10038; the first miss found is at jitter 0.846), as in the reference code, whose
// values this keeps. cellular3DCell, cellular3DEdge and cellular3DGrad are proven exact at every
// jitter. F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
#include "cellular-hash.glsl"
#include "cellular-sort.glsl"
#ifndef CELLULAR_3D_GLSL
#define CELLULAR_3D_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k), whose hashes are h; the lanes are the x offsets.
vec3 cellular3DRowDistances(vec3 Pc, vec3 h, float j, float k, float jitter) {
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - j + jitter * oy;
  vec3 dz = Pc.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

// The same distances from the row's xy hash hxy, for the searches that visit one row at a time.
vec3 cellular3DRow(vec3 Pc, vec3 hxy, float Piz, float j, float k, float jitter) {
  return cellular3DRowDistances(Pc, cellularPermute(hxy + Piz + k), j, k, jitter);
}

// The squared distances of the 3x3x3 block: rows[3 (k + 1) + j + 1] holds the row of cubes
// at offsets (-1..1, j, k), its lanes the x offsets.
void cellular3DBlock(vec3 P, float jitter, out vec3 rows[9]) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 hxyBelow = cellularPermute(hx + Pi.y - 1.0);
  vec3 hxyLevel = cellularPermute(hx + Pi.y);
  vec3 hxyAbove = cellularPermute(hx + Pi.y + 1.0);
  // Every hash before any distance: the nine hash chains are independent, and side by
  // side they overlap (llvmpipe: 1.3x the row-by-row order; same values).
  vec3 hBelowBack = cellularPermute(hxyBelow + Pi.z - 1.0);
  vec3 hLevelBack = cellularPermute(hxyLevel + Pi.z - 1.0);
  vec3 hAboveBack = cellularPermute(hxyAbove + Pi.z - 1.0);
  vec3 hBelow = cellularPermute(hxyBelow + Pi.z + 0.0);
  vec3 hLevel = cellularPermute(hxyLevel + Pi.z + 0.0);
  vec3 hAbove = cellularPermute(hxyAbove + Pi.z + 0.0);
  vec3 hBelowFront = cellularPermute(hxyBelow + Pi.z + 1.0);
  vec3 hLevelFront = cellularPermute(hxyLevel + Pi.z + 1.0);
  vec3 hAboveFront = cellularPermute(hxyAbove + Pi.z + 1.0);
  rows[0] = cellular3DRowDistances(Pc, hBelowBack, -1.0, -1.0, jitter);
  rows[1] = cellular3DRowDistances(Pc, hLevelBack, 0.0, -1.0, jitter);
  rows[2] = cellular3DRowDistances(Pc, hAboveBack, 1.0, -1.0, jitter);
  rows[3] = cellular3DRowDistances(Pc, hBelow, -1.0, 0.0, jitter);
  rows[4] = cellular3DRowDistances(Pc, hLevel, 0.0, 0.0, jitter);
  rows[5] = cellular3DRowDistances(Pc, hAbove, 1.0, 0.0, jitter);
  rows[6] = cellular3DRowDistances(Pc, hBelowFront, -1.0, 1.0, jitter);
  rows[7] = cellular3DRowDistances(Pc, hLevelFront, 0.0, 1.0, jitter);
  rows[8] = cellular3DRowDistances(Pc, hAboveFront, 1.0, 1.0, jitter);
}

// The smallest and second-smallest of the block's squared distances.
vec2 cellular3DLowestTwo(vec3 rows[9]) {
  vec3 lo = min(rows[0], rows[1]);
  vec3 hi = max(rows[0], rows[1]);
  cellularKeepTwo(lo, hi, rows[2]);
  cellularKeepTwo(lo, hi, rows[3]);
  cellularKeepTwo(lo, hi, rows[4]);
  cellularKeepTwo(lo, hi, rows[5]);
  cellularKeepTwo(lo, hi, rows[6]);
  cellularKeepTwo(lo, hi, rows[7]);
  cellularKeepTwo(lo, hi, rows[8]);
  return cellularLowestTwo(lo, hi);
}

vec2 cellular3D(vec3 P, float jitter) {
  vec3 rows[9];
  cellular3DBlock(P, jitter, rows);
  return sqrt(cellular3DLowestTwo(rows));
}

vec2 cellular3D(vec3 P) { return cellular3D(P, 1.0); }

#endif
