// webgl-cellular: cellular2x2x2, fast 3D cellular (Worley) noise over a 2x2x2 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular2x2x2(vec3 P)                 jitter 0.8
//   vec2 cellular2x2x2(vec3 P, float jitter)   jitter in [0, 1]
//
// Returns vec2(F1, F2): distances from P to the nearest and second-nearest feature point
// among the 8 cubes around P. F1 lies in [0, about 1.3].
// Cost: 8 feature points; about three times the speed of cellular3D, near cellular2D.
// Accuracy: F1 is almost always right, and proven exact for jitter <= 42/107: the points sit
// symmetrically about the 8 corners that surround P (the argument is in
// cellular2x2x2Exact.glsl); an exhaustive walk over the hash's period extends that to
// jitter <= 0.415, and finds a miss at 0.419 (README, Accuracy). F2 is wrong more often,
// less so at lower jitter.
// Feature points sit around each cube's lower corner, not its centre.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
#include "cellular-hash.glsl"
#include "cellular-point3D.glsl"
#include "cellular-sort.glsl"
#ifndef CELLULAR_2X2X2_GLSL
#define CELLULAR_2X2X2_GLSL

// P minus the feature points of the layer of cubes at z offset k, whose offsets are
// (ox, oy, oz); the lanes are the cubes (0,0), (1,0), (0,1), (1,1).
void cellular2x2x2Deltas(vec3 Pf, vec4 ox, vec4 oy, vec4 oz, float k, float jitter, out vec4 dx, out vec4 dy, out vec4 dz) {
  dx = Pf.x - vec4(0.0, 1.0, 0.0, 1.0) + jitter * ox;
  dy = Pf.y - vec4(0.0, 0.0, 1.0, 1.0) + jitter * oy;
  dz = Pf.z - k + jitter * oz;
}

vec2 cellular2x2x2(vec3 P, float jitter) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pf = fract(P);
  vec4 hxy = cellularPermute(Pi.x + vec4(0.0, 1.0, 0.0, 1.0));
  hxy = cellularPermute(hxy + Pi.y + vec4(0.0, 0.0, 1.0, 1.0));
  // Each stage for both layers before the next (hashes, offsets, deltas, distances): the
  // independent chains side by side overlap (llvmpipe: 1.1x layer by layer; same values).
  vec4 hNear = cellularPermute(hxy + Pi.z + 0.0);
  vec4 hFar = cellularPermute(hxy + Pi.z + 1.0);
  vec4 oxNear, oyNear, ozNear, oxFar, oyFar, ozFar;
  cellular3DOffsets(hNear, oxNear, oyNear, ozNear);
  cellular3DOffsets(hFar, oxFar, oyFar, ozFar);
  vec4 dxNear, dyNear, dzNear, dxFar, dyFar, dzFar;
  cellular2x2x2Deltas(Pf, oxNear, oyNear, ozNear, 0.0, jitter, dxNear, dyNear, dzNear);
  cellular2x2x2Deltas(Pf, oxFar, oyFar, ozFar, 1.0, jitter, dxFar, dyFar, dzFar);
  vec4 near = dxNear * dxNear + dyNear * dyNear + dzNear * dzNear;
  vec4 far = dxFar * dxFar + dyFar * dyFar + dzFar * dzFar;
  return sqrt(cellularLowestTwo(cellularNearer(near, far), cellularFarther(near, far)));
}

vec2 cellular2x2x2(vec3 P) { return cellular2x2x2(P, 0.8); }

#endif
