// webgl-cellular: cellular3DInt, cellular3D with a 32-bit integer hash (WebGL2 only: uint).
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT; hash: pcg3d (see
// cellular-pcg.glsl). Written anew here.
//
//   vec2 cellular3DInt(ivec3 cell, vec3 f)                 jitter 1.0
//   vec2 cellular3DInt(ivec3 cell, vec3 f, float jitter)   f in [0, 1): P = cell + f
//   vec2 cellular3DInt(vec3 P)  and  cellular3DInt(vec3 P, float jitter)
//   vec2 cellular3DInt(ivec3 cell, vec3 f, float jitter, int seed)  and  (vec3 P, float jitter, int seed)
//
// Returns vec2(F1, F2) over a 3x3x3 cube search, as cellular3D: offsets from each cube's
// centre within jitter * (3/7, 3/7, 5/12), at 2^24 positions per axis.
// Accuracy: F1 is proven exact at every jitter: where F1 exceeds the bound of cellular-outside.glsl
// (rare: README, Accuracy), the shell of cubes two away is searched too. F2 can, rarely,
// miss a point two cubes away.
// seed: any int32, mixed and added inside pcg3d (see cellular-pcg.glsl): each seed its own
// pattern, uncorrelated with every other (README); seed 0 is the pattern without one.
// Precision: as cellular2DInt, no repeat within +-2^31 cells.
#include "cellular-pcg.glsl"
#include "cellular-sort.glsl"
#include "cellular-outside.glsl"
#include "cellular-pcg-point.glsl"
#ifndef CELLULAR_3D_INT_GLSL
#define CELLULAR_3D_INT_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k); the lanes are the x offsets.
vec3 cellular3DIntRow(ivec3 cell, vec3 Pc, int j, int k, float jitter, uint seed) {
  uvec3 x = uvec3(cell.x + ivec3(-1, 0, 1));
  uvec3 y = uvec3(uint(cell.y + j));
  uvec3 z = uvec3(uint(cell.z + k));
  cellularPcg3D(x, y, z, seed);
  vec3 ox = cellularPcgUnit(x) * (6.0 / 7.0) - (3.0 / 7.0);
  vec3 oy = cellularPcgUnit(y) * (6.0 / 7.0) - (3.0 / 7.0);
  vec3 oz = cellularPcgUnit(z) * (5.0 / 6.0) - (5.0 / 12.0);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - float(j) + jitter * oy;
  vec3 dz = Pc.z - float(k) + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular3DInt(ivec3 cell, vec3 f, float jitter, int seed) {
  uint s = cellularPcgSeed(seed);
  vec3 Pc = f - 0.5;
  vec3 d0 = cellular3DIntRow(cell, Pc, -1, -1, jitter, s);
  vec3 d1 = cellular3DIntRow(cell, Pc, 0, -1, jitter, s);
  vec3 lo = cellularNearer(d0, d1);
  vec3 hi = cellularFarther(d0, d1);
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, 1, -1, jitter, s));
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, -1, 0, jitter, s));
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, 0, 0, jitter, s));
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, 1, 0, jitter, s));
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, -1, 1, jitter, s));
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, 0, 1, jitter, s));
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, 1, 1, jitter, s));
  vec2 F = cellularLowestTwo(lo, hi);
  // Rare: a point of the shell two cubes away could be nearer than F1.
  bool ring = sqrt(F.x) > cellularOutsideBlock(Pc, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(125, ring); n++) {
    ivec3 c = ivec3(cellularBlockCell3D(n, 5)) - 2;
    if (max(max(abs(c.x), abs(c.y)), abs(c.z)) == 2) cellularKeepLowest(F, cellular3DIntPoint(cell, Pc, c, jitter, s));
  }
  return sqrt(F);
}

vec2 cellular3DInt(ivec3 cell, vec3 f, float jitter) { return cellular3DInt(cell, f, jitter, 0); }
vec2 cellular3DInt(ivec3 cell, vec3 f) { return cellular3DInt(cell, f, 1.0, 0); }
vec2 cellular3DInt(vec3 P, float jitter, int seed) { return cellular3DInt(ivec3(floor(P)), fract(P), jitter, seed); }
vec2 cellular3DInt(vec3 P, float jitter) { return cellular3DInt(P, jitter, 0); }
vec2 cellular3DInt(vec3 P) { return cellular3DInt(P, 1.0); }

#endif
