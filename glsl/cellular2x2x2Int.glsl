// webgl-cellular: cellular2x2x2Int, cellular2x2x2 with a 32-bit integer hash (WebGL2 only:
// uint). Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT; hash: pcg3d
// (see cellular-pcg.glsl). Written anew here.
//
//   vec2 cellular2x2x2Int(ivec3 cell, vec3 f)                 jitter 0.8
//   vec2 cellular2x2x2Int(ivec3 cell, vec3 f, float jitter)   f in [0, 1): P = cell + f
//   vec2 cellular2x2x2Int(vec3 P)  and  cellular2x2x2Int(vec3 P, float jitter)
//   vec2 cellular2x2x2Int(ivec3 cell, vec3 f, float jitter, int seed)  and  (vec3 P, float jitter, int seed)
//   seed: any int32, as cellular3DInt's; 0 without one.
//
// Returns vec2(F1, F2) over the 8 cubes above P's cube's lower corner, with cellular2x2x2's
// layout: points around each cube's lower corner, offsets within jitter * (3/7, 3/7, 5/12).
// F1 almost always right and proven exact for jitter <= 42/107 (cellular2x2x2Exact.glsl's argument
// holds for any offsets so bounded); F2 wrong more often, as cellular2x2x2.
// Precision: as cellular2DInt, no repeat within +-2^31 cells.
#include "cellular-pcg.glsl"
#include "cellular-sort.glsl"
#ifndef CELLULAR_2X2X2_INT_GLSL
#define CELLULAR_2X2X2_INT_GLSL

// Squared distances from f to the feature points of the layer of cubes at z offset k; the
// lanes are the cubes (0,0), (1,0), (0,1), (1,1).
vec4 cellular2x2x2IntLayer(ivec3 cell, vec3 f, int k, float jitter, uint seed) {
  uvec4 x = uvec4(cell.x + ivec4(0, 1, 0, 1));
  uvec4 y = uvec4(cell.y + ivec4(0, 0, 1, 1));
  uvec4 z = uvec4(uint(cell.z + k));
  cellularPcg3D(x, y, z, seed);
  vec4 ox = cellularPcgUnit(x) * (6.0 / 7.0) - (3.0 / 7.0);
  vec4 oy = cellularPcgUnit(y) * (6.0 / 7.0) - (3.0 / 7.0);
  vec4 oz = cellularPcgUnit(z) * (5.0 / 6.0) - (5.0 / 12.0);
  vec4 dx = f.x - vec4(0.0, 1.0, 0.0, 1.0) + jitter * ox;
  vec4 dy = f.y - vec4(0.0, 0.0, 1.0, 1.0) + jitter * oy;
  vec4 dz = f.z - float(k) + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular2x2x2Int(ivec3 cell, vec3 f, float jitter, int seed) {
  uint s = cellularPcgSeed(seed);
  vec4 near = cellular2x2x2IntLayer(cell, f, 0, jitter, s);
  vec4 far = cellular2x2x2IntLayer(cell, f, 1, jitter, s);
  return sqrt(cellularLowestTwo(cellularNearer(near, far), cellularFarther(near, far)));
}

vec2 cellular2x2x2Int(ivec3 cell, vec3 f, float jitter) { return cellular2x2x2Int(cell, f, jitter, 0); }
vec2 cellular2x2x2Int(ivec3 cell, vec3 f) { return cellular2x2x2Int(cell, f, 0.8, 0); }
vec2 cellular2x2x2Int(vec3 P, float jitter, int seed) { return cellular2x2x2Int(ivec3(floor(P)), fract(P), jitter, seed); }
vec2 cellular2x2x2Int(vec3 P, float jitter) { return cellular2x2x2Int(P, jitter, 0); }
vec2 cellular2x2x2Int(vec3 P) { return cellular2x2x2Int(P, 0.8); }

#endif
