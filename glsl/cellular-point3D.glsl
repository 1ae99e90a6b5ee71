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

// The feature point's offset from its cube centre, before jitter, for the hash h.
vec3 cellular3DOffset(float h) {
  return vec3(fract(h * (1.0 / 7.0)) - (3.0 / 7.0),
              cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0),
              floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0));
}

// P minus the feature point of the cube at offset c, with the operations of cellular3D.
vec3 cellular3DDelta(vec3 Pi, vec3 Pc, vec3 c, float jitter) {
  return Pc - c + jitter * cellular3DOffset(cellular3DHash(Pi, c));
}

#endif
