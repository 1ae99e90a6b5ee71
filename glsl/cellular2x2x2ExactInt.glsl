// webgl-cellular: cellular2x2x2ExactInt, cellular2x2x2Exact with a 32-bit integer hash
// (WebGL2 only: uint). Points: cellular3DInt's; block choice and bound: see
// cellular2x2x2Exact.glsl. Written anew here.
//
//   vec2 cellular2x2x2ExactInt(ivec3 cell, vec3 f)                 jitter 42/107
//   vec2 cellular2x2x2ExactInt(ivec3 cell, vec3 f, float jitter)   f in [0, 1): P = cell + f
//   vec2 cellular2x2x2ExactInt(vec3 P)  and  cellular2x2x2ExactInt(vec3 P, float jitter)
//   vec2 cellular2x2x2ExactInt(ivec3 cell, vec3 f, float jitter, int seed)  and  (vec3 P, float jitter, int seed)
//   seed: any int32, as cellular3DInt's; 0 without one.
//
// Returns vec2(F1, F2) over the 8 cubes whose centres surround P. F1 is proven exact at every
// jitter (it equals cellular3DInt's): up to 42/107 the block alone holds it, since the
// offsets lie within jitter * (3/7, 3/7, 5/12) of each cube's centre and
// cellular2x2x2Exact's argument holds as it stands; above, the 56 cubes around the block
// are searched where F1 exceeds the bound of cellular-outside.glsl. F2 is approximate.
// Precision: as cellular2DInt, no repeat within +-2^31 cells.
#include "cellular-pcg.glsl"
#include "cellular-sort.glsl"
#include "cellular-pcg-point.glsl"
#include "cellular-outside.glsl"
#ifndef CELLULAR_2X2X2_EXACT_INT_GLSL
#define CELLULAR_2X2X2_EXACT_INT_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// layer of block cubes at z offset k; i, j are the lanes' x and y offsets.
vec4 cellular2x2x2ExactIntLayer(ivec3 cell, vec3 Pc, ivec4 i, ivec4 j, int k, float jitter, uint seed) {
  uvec4 x = uvec4(cell.x + i);
  uvec4 y = uvec4(cell.y + j);
  uvec4 z = uvec4(uint(cell.z + k));
  cellularPcg3D(x, y, z, seed);
  vec4 ox = cellularPcgUnit(x) * (6.0 / 7.0) - (3.0 / 7.0);
  vec4 oy = cellularPcgUnit(y) * (6.0 / 7.0) - (3.0 / 7.0);
  vec4 oz = cellularPcgUnit(z) * (5.0 / 6.0) - (5.0 / 12.0);
  vec4 dx = Pc.x - vec4(i) + jitter * ox;
  vec4 dy = Pc.y - vec4(j) + jitter * oy;
  vec4 dz = Pc.z - float(k) + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular2x2x2ExactInt(ivec3 cell, vec3 f, float jitter, int seed) {
  uint s = cellularPcgSeed(seed);
  vec3 Pc = f - 0.5;
  // The block starts one cube down on each axis where P is below its cube's centre.
  ivec3 first = ivec3(step(0.0, Pc)) - 1;
  ivec4 i = first.x + ivec4(0, 1, 0, 1);
  ivec4 j = first.y + ivec4(0, 0, 1, 1);
  vec4 near = cellular2x2x2ExactIntLayer(cell, Pc, i, j, first.z, jitter, s);
  vec4 far = cellular2x2x2ExactIntLayer(cell, Pc, i, j, first.z + 1, jitter, s);
  vec2 F = cellularLowestTwo(cellularNearer(near, far), cellularFarther(near, far));
  // Above 42/107, where a point of the shell around the block could be nearer than F1, search it.
  bool ring = jitter > 42.0 / 107.0 && sqrt(F.x) > cellularOutsideQuadrant(Pc, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(64, ring); n++) {
    ivec3 at = ivec3(cellularBlockCell3D(n, 4)) - 1; // -1..2: the block is 0..1
    if (min(min(at.x, at.y), at.z) < 0 || max(max(at.x, at.y), at.z) > 1) cellularKeepLowest(F, cellular3DIntPoint(cell, Pc, first + at, jitter, s));
  }
  return sqrt(F);
}

vec2 cellular2x2x2ExactInt(ivec3 cell, vec3 f, float jitter) { return cellular2x2x2ExactInt(cell, f, jitter, 0); }
vec2 cellular2x2x2ExactInt(ivec3 cell, vec3 f) { return cellular2x2x2ExactInt(cell, f, 42.0 / 107.0, 0); }
vec2 cellular2x2x2ExactInt(vec3 P, float jitter, int seed) { return cellular2x2x2ExactInt(ivec3(floor(P)), fract(P), jitter, seed); }
vec2 cellular2x2x2ExactInt(vec3 P, float jitter) { return cellular2x2x2ExactInt(P, jitter, 0); }
vec2 cellular2x2x2ExactInt(vec3 P) { return cellular2x2x2ExactInt(P, 42.0 / 107.0); }

#endif
