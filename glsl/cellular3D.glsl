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
#include "cellular-point3D.glsl"
#include "cellular-sort.glsl"
#ifndef CELLULAR_3D_GLSL
#define CELLULAR_3D_GLSL

// P minus the feature points of the row of cubes at offsets (-1..1, j, k), whose hashes are
// h (Pc is P relative to its cube's centre; the lanes are the x offsets): parts dx, dy, dz.
void cellular3DRowDeltas(vec3 Pc, vec3 h, float j, float k, float jitter, out vec3 dx, out vec3 dy, out vec3 dz) {
  vec3 ox;
  vec3 oy;
  vec3 oz;
  cellular3DOffsets(h, ox, oy, oz);
  dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  dy = Pc.y - j + jitter * oy;
  dz = Pc.z - k + jitter * oz;
}

// Their squared distances from Pc.
vec3 cellular3DRowDistances(vec3 Pc, vec3 h, float j, float k, float jitter) {
  vec3 dx;
  vec3 dy;
  vec3 dz;
  cellular3DRowDeltas(Pc, h, j, k, jitter, dx, dy, dz);
  return dx * dx + dy * dy + dz * dz;
}

// The same distances from the row's xy hash hxy, for the searches that visit one row at a time.
vec3 cellular3DRow(vec3 Pc, vec3 hxy, float Piz, float j, float k, float jitter) {
  return cellular3DRowDistances(Pc, cellularPermute(hxy + Piz + k), j, k, jitter);
}

// P minus the feature points of the 3x3x3 block: dx[r], dy[r], dz[r] with r = 3 (k + 1) + j + 1
// hold the row of cubes at offsets (-1..1, j, k), their lanes the x offsets.
void cellular3DBlockDeltas(vec3 P, float jitter, out vec3 dx[9], out vec3 dy[9], out vec3 dz[9]) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 hxyBelow = cellularPermute(hx + Pi.y - 1.0);
  vec3 hxyLevel = cellularPermute(hx + Pi.y);
  vec3 hxyAbove = cellularPermute(hx + Pi.y + 1.0);
  // Each stage for all 27 cubes before the next (hashes, offsets, then the deltas axis by
  // axis): the independent chains side by side overlap (llvmpipe: 1.3x the row-by-row
  // order, and 1.02x over offsets and deltas row by row; same values).
  vec3 hBelowBack = cellularPermute(hxyBelow + Pi.z - 1.0);
  vec3 hLevelBack = cellularPermute(hxyLevel + Pi.z - 1.0);
  vec3 hAboveBack = cellularPermute(hxyAbove + Pi.z - 1.0);
  vec3 hBelow = cellularPermute(hxyBelow + Pi.z + 0.0);
  vec3 hLevel = cellularPermute(hxyLevel + Pi.z + 0.0);
  vec3 hAbove = cellularPermute(hxyAbove + Pi.z + 0.0);
  vec3 hBelowFront = cellularPermute(hxyBelow + Pi.z + 1.0);
  vec3 hLevelFront = cellularPermute(hxyLevel + Pi.z + 1.0);
  vec3 hAboveFront = cellularPermute(hxyAbove + Pi.z + 1.0);
  // Named, not arrays: llvmpipe runs local arrays 3 % slower here (same values).
  vec3 ox0, ox1, ox2, ox3, ox4, ox5, ox6, ox7, ox8;
  vec3 oy0, oy1, oy2, oy3, oy4, oy5, oy6, oy7, oy8;
  vec3 oz0, oz1, oz2, oz3, oz4, oz5, oz6, oz7, oz8;
  cellular3DOffsets(hBelowBack, ox0, oy0, oz0);
  cellular3DOffsets(hLevelBack, ox1, oy1, oz1);
  cellular3DOffsets(hAboveBack, ox2, oy2, oz2);
  cellular3DOffsets(hBelow, ox3, oy3, oz3);
  cellular3DOffsets(hLevel, ox4, oy4, oz4);
  cellular3DOffsets(hAbove, ox5, oy5, oz5);
  cellular3DOffsets(hBelowFront, ox6, oy6, oz6);
  cellular3DOffsets(hLevelFront, ox7, oy7, oz7);
  cellular3DOffsets(hAboveFront, ox8, oy8, oz8);
  dx[0] = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox0;
  dx[1] = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox1;
  dx[2] = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox2;
  dx[3] = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox3;
  dx[4] = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox4;
  dx[5] = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox5;
  dx[6] = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox6;
  dx[7] = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox7;
  dx[8] = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox8;
  dy[0] = Pc.y + 1.0 + jitter * oy0;
  dy[1] = Pc.y + jitter * oy1;
  dy[2] = Pc.y - 1.0 + jitter * oy2;
  dy[3] = Pc.y + 1.0 + jitter * oy3;
  dy[4] = Pc.y + jitter * oy4;
  dy[5] = Pc.y - 1.0 + jitter * oy5;
  dy[6] = Pc.y + 1.0 + jitter * oy6;
  dy[7] = Pc.y + jitter * oy7;
  dy[8] = Pc.y - 1.0 + jitter * oy8;
  dz[0] = Pc.z + 1.0 + jitter * oz0;
  dz[1] = Pc.z + 1.0 + jitter * oz1;
  dz[2] = Pc.z + 1.0 + jitter * oz2;
  dz[3] = Pc.z + jitter * oz3;
  dz[4] = Pc.z + jitter * oz4;
  dz[5] = Pc.z + jitter * oz5;
  dz[6] = Pc.z - 1.0 + jitter * oz6;
  dz[7] = Pc.z - 1.0 + jitter * oz7;
  dz[8] = Pc.z - 1.0 + jitter * oz8;
}

// The squared lengths of cellular3DBlockDeltas' deltas, row by row.
void cellular3DBlockDistances(vec3 dx[9], vec3 dy[9], vec3 dz[9], out vec3 rows[9]) {
  for (int r = 0; r < 9; r++) rows[r] = dx[r] * dx[r] + dy[r] * dy[r] + dz[r] * dz[r];
}

// The squared distances of the 3x3x3 block: rows[3 (k + 1) + j + 1] holds the row of cubes
// at offsets (-1..1, j, k), its lanes the x offsets.
void cellular3DBlock(vec3 P, float jitter, out vec3 rows[9]) {
  vec3 dx[9];
  vec3 dy[9];
  vec3 dz[9];
  cellular3DBlockDeltas(P, jitter, dx, dy, dz);
  cellular3DBlockDistances(dx, dy, dz, rows);
}

// The smallest and second-smallest of the block's squared distances.
vec2 cellular3DLowestTwo(vec3 rows[9]) {
  vec3 lo = cellularNearer(rows[0], rows[1]);
  vec3 hi = cellularFarther(rows[0], rows[1]);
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
