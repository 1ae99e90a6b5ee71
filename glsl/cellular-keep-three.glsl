// webgl-cellular: the three smallest values of a stream, for the F3 functions.
#include "cellular-nearer.glsl"
#ifndef CELLULAR_KEEP_THREE_GLSL
#define CELLULAR_KEEP_THREE_GLSL

// Inserts d into F, kept sorted (F.x <= F.y <= F.z): a min/max network, no branch.
void cellularKeepThree(inout vec3 F, float d) {
  F.z = cellularNearer(F.z, cellularFarther(F.y, d));
  F.y = cellularNearer(F.y, cellularFarther(F.x, d));
  F.x = cellularNearer(F.x, d);
}

#endif
