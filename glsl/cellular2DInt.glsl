// webgl-cellular: cellular2DInt, cellular2D with a 32-bit integer hash (WebGL2 only: uint).
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT; hash: pcg3d (see
// cellular-pcg.glsl). Written anew here.
//
//   vec2 cellular2DInt(ivec2 cell, vec2 f)                 jitter 1.0
//   vec2 cellular2DInt(ivec2 cell, vec2 f, float jitter)   f in [0, 1): P = cell + f
//   vec2 cellular2DInt(vec2 P)  and  cellular2DInt(vec2 P, float jitter)
//   vec2 cellular2DInt(ivec2 cell, vec2 f, float jitter, int seed)  and  (vec2 P, float jitter, int seed)
//
// Returns vec2(F1, F2) over a 3x3 cell search, as cellular2D: the feature points lie within
// jitter * 3/7 of their cell's centre, but at any of 2^24 positions per axis, not 7.
// Accuracy: F1 is proven exact at every jitter: where F1 exceeds the bound of cellular-outside.glsl
// (rare: README, Accuracy), the ring of cells two away is searched too. F2 can, rarely,
// miss a point two cells away.
// seed: any int32, mixed and hashed as pcg3d's third input (spare in 2D): each seed its own pattern,
// uncorrelated with every other (README); seed 0 is the pattern of the overloads without one.
// Precision: the pattern does not repeat within +-2^31 cells. Given as cell and fraction,
// P keeps full float32 precision inside its cell at any cell index; the plain vec2 entry
// point has fract(P)'s precision, and needs |P| < 2^31.
#include "cellular-pcg.glsl"
#include "cellular-sort.glsl"
#include "cellular-outside.glsl"
#include "cellular-pcg-point.glsl"
#ifndef CELLULAR_2D_INT_GLSL
#define CELLULAR_2D_INT_GLSL

// Squared distances from f to the feature points of the column of cells at x offset i
// (the lanes are the y offsets -1, 0, 1).
vec3 cellular2DIntColumn(ivec2 cell, vec2 f, int i, float jitter, uint seed) {
  uvec3 x = uvec3(uint(cell.x + i));
  uvec3 y = uvec3(cell.y + ivec3(-1, 0, 1));
  uvec3 z = uvec3(seed);
  cellularPcg3D(x, y, z);
  vec3 ox = cellularPcgUnit(x) * (6.0 / 7.0) - (3.0 / 7.0);
  vec3 oy = cellularPcgUnit(y) * (6.0 / 7.0) - (3.0 / 7.0);
  vec3 dx = f.x - (float(i) + 0.5) + jitter * ox;
  vec3 dy = f.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  return dx * dx + dy * dy;
}

vec2 cellular2DInt(ivec2 cell, vec2 f, float jitter, int seed) {
  uint s = cellularPcgSeed(seed);
  vec3 left = cellular2DIntColumn(cell, f, -1, jitter, s);
  vec3 middle = cellular2DIntColumn(cell, f, 0, jitter, s);
  vec3 right = cellular2DIntColumn(cell, f, 1, jitter, s);
  vec3 lo = cellularNearer(left, middle);
  vec3 hi = cellularFarther(left, middle);
  cellularKeepTwo(lo, hi, right);
  vec2 F = cellularLowestTwo(lo, hi);
  // Rare: a point of the ring two cells away could be nearer than F1.
  bool ring = sqrt(F.x) > cellularOutsideBlock(f - 0.5, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(25, ring); n++) {
    ivec2 c = ivec2(cellularBlockCell2D(n, 5)) - 2;
    if (max(abs(c.x), abs(c.y)) == 2) cellularKeepLowest(F, cellular2DIntPoint(cell, f, c, jitter, s));
  }
  return sqrt(F);
}

vec2 cellular2DInt(ivec2 cell, vec2 f, float jitter) { return cellular2DInt(cell, f, jitter, 0); }
vec2 cellular2DInt(ivec2 cell, vec2 f) { return cellular2DInt(cell, f, 1.0, 0); }
vec2 cellular2DInt(vec2 P, float jitter, int seed) { return cellular2DInt(ivec2(floor(P)), fract(P), jitter, seed); }
vec2 cellular2DInt(vec2 P, float jitter) { return cellular2DInt(P, jitter, 0); }
vec2 cellular2DInt(vec2 P) { return cellular2DInt(P, 1.0); }

#endif
