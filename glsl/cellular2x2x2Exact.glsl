// webgl-cellular: cellular2x2x2Exact, 3D cellular noise over a 2x2x2 search whose F1 is proven exact.
// Points and hash: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Block choice and
// bound: webgl-cellular. Written anew here.
//
//   vec2 cellular2x2x2Exact(vec3 P)                 jitter 42/107, the largest the 2x2x2 block alone holds F1 at
//   vec2 cellular2x2x2Exact(vec3 P, float jitter)   jitter in [0, 1]
//
// Returns vec2(F1, F2) over the 8 cubes whose centres surround P: cellular3D's feature points
// (offsets within jitter * (3/7, 3/7, 5/12) of each cube's centre), searched in the 2x2x2
// block picked by the octant of its cube that P lies in. Cost: 8 feature points, as
// cellular2x2x2.
// Accuracy: F1 is proven exact at every jitter; F2 is approximate. Up to 42/107 (about 0.39) the
// block alone holds F1; above, where F1 exceeds the bound of cellular-outside.glsl, the 56
// cubes around the block are searched too (README, Accuracy: how often). Why the block
// holds F1 up to 42/107: let the offsets be bounded by rx, ry, rz per axis and put the block's
// centres at 0 and 1 on each axis. A cube outside the block lies beyond it on some axis,
// say x <= -1; compare it with the block cube at x = 0 nearest P on y and z. Its squared
// distance exceeds that cube's by at least 1 - 2rx along x and falls short by at most 2ry
// along y and 2rz along z (as in cellular2x2Exact). So the block holds F1 when
// rx + ry + rz <= 1/2: jitter * (3/7 + 3/7 + 5/12) <= 1/2, jitter <= 42/107. Tight, as in 2D.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
#include "cellular-hash.glsl"
#include "cellular-sort.glsl"
#include "cellular-point3D.glsl"
#include "cellular-outside.glsl"
#ifndef CELLULAR_2X2X2_EXACT_GLSL
#define CELLULAR_2X2X2_EXACT_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// layer of block cubes at z offset k; i, j are the lanes' x and y offsets, hxy their hash.
vec4 cellular2x2x2ExactLayer(vec3 Pc, vec4 hxy, vec4 i, vec4 j, float Piz, float k, float jitter) {
  vec4 h = cellularPermute(hxy + Piz + k);
  vec4 ox;
  vec4 oy;
  vec4 oz;
  cellular3DOffsets(h, ox, oy, oz);
  vec4 dx = Pc.x - i + jitter * ox;
  vec4 dy = Pc.y - j + jitter * oy;
  vec4 dz = Pc.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular2x2x2Exact(vec3 P, float jitter) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  // The block starts one cube down on each axis where P is below its cube's centre.
  vec3 first = step(0.0, Pc) - 1.0;
  vec4 i = first.x + vec4(0.0, 1.0, 0.0, 1.0);
  vec4 j = first.y + vec4(0.0, 0.0, 1.0, 1.0);
  vec4 hxy = cellularPermute(cellularPermute(Pi.x + i) + Pi.y + j);
  vec4 near = cellular2x2x2ExactLayer(Pc, hxy, i, j, Pi.z, first.z, jitter);
  vec4 far = cellular2x2x2ExactLayer(Pc, hxy, i, j, Pi.z, first.z + 1.0, jitter);
  vec2 F = cellularLowestTwo(cellularNearer(near, far), cellularFarther(near, far));
  // Above 42/107, where a point of the shell around the block could be nearer than F1, search it.
  bool ring = jitter > 42.0 / 107.0 && sqrt(F.x) > cellularOutsideQuadrant(Pc, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(64, ring); n++) {
    vec3 at = cellularBlockCell3D(n, 4) - 1.0; // -1..2: the block is 0..1
    if (ring && (min(min(at.x, at.y), at.z) < 0.0 || max(max(at.x, at.y), at.z) > 1.0)) {
      vec3 d = cellular3DDelta(Pi, Pc, first + at, jitter);
      cellularKeepLowest(F, d.x * d.x + d.y * d.y + d.z * d.z);
    }
  }
  return sqrt(F);
}

vec2 cellular2x2x2Exact(vec3 P) { return cellular2x2x2Exact(P, 42.0 / 107.0); }

#endif
