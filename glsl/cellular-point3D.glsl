// webgl-cellular: where cellular3D puts the feature point of one cube: its hash, its offset
// and P minus the point, with cellular3D's operations, so a distance computed from these is
// the one cellular3D computes, bit for bit. Shared by the functions that visit cubes one by
// one (the nearest-cube search, edges, gradients, and the shells of the searches proven exact).
#include "cellular-hash.glsl"
#ifndef CELLULAR_POINT_3D_GLSL
#define CELLULAR_POINT_3D_GLSL

// The hash cellular3D gives the cube at offset c from the cube Pi = mod289(floor(P)).
float cellular3DHash(vec3 Pi, vec3 c) {
  return cellularPermute(cellularPermute(cellularPermute(Pi.x + c.x) + Pi.y + c.y) + Pi.z + c.z);
}

// The feature points' offsets from their cube centres, before jitter, for the hashes h, lane
// by lane: x from fract(h / 7), y from floor(h / 7) mod 7, z from floor(h / 49), as the
// reference code lays them out. floor(h / 49) is taken as floor(q / 7) from the q = floor(h / 7)
// that y needs anyway: a floor and a multiplication fewer a cube than the reference's
// floor(h * (1/49)), with the same float32 value for every hash: the two agree for every
// integer in -48..12582953 and every hash is in -1..288 (test/hash-layer.test.js checks
// both exhaustively, the second for every hash input up to 702 in magnitude). fract(hk)
// stays fract: written out as hk - q it is no longer the reference's on llvmpipe.
void cellular3DOffsets(vec3 h, out vec3 ox, out vec3 oy, out vec3 oz) {
  vec3 hk = h * (1.0 / 7.0);
  vec3 q = floor(hk);
  ox = fract(hk) - (3.0 / 7.0);
  vec3 layer = floor(q * (1.0 / 7.0));
  oy = (q - layer * 7.0) * (1.0 / 7.0) - (3.0 / 7.0);
  oz = layer * (1.0 / 6.0) - (5.0 / 12.0);
}

void cellular3DOffsets(vec4 h, out vec4 ox, out vec4 oy, out vec4 oz) {
  vec4 hk = h * (1.0 / 7.0);
  vec4 q = floor(hk);
  ox = fract(hk) - (3.0 / 7.0);
  vec4 layer = floor(q * (1.0 / 7.0));
  oy = (q - layer * 7.0) * (1.0 / 7.0) - (3.0 / 7.0);
  oz = layer * (1.0 / 6.0) - (5.0 / 12.0);
}

// The same for one hash.
vec3 cellular3DOffset(float h) {
  float hk = h * (1.0 / 7.0);
  float q = floor(hk);
  float layer = floor(q * (1.0 / 7.0));
  return vec3(fract(hk) - (3.0 / 7.0), (q - layer * 7.0) * (1.0 / 7.0) - (3.0 / 7.0), layer * (1.0 / 6.0) - (5.0 / 12.0));
}

// P minus the feature point of the cube at offset c, with the operations of cellular3D.
vec3 cellular3DDelta(vec3 Pi, vec3 Pc, vec3 c, float jitter) {
  return Pc - c + jitter * cellular3DOffset(cellular3DHash(Pi, c));
}

#endif
