// webgl-cellular: where cellular4D puts the feature point of one cell: its hash, its offset
// and P minus the point, with cellular4D's operations, so a distance computed from these is
// the one cellular4D's rows compute, bit for bit. Used for the ring of cells two away.
#include "cellular-hash.glsl"
#include "cellular-point3D.glsl"
#ifndef CELLULAR_POINT_4D_GLSL
#define CELLULAR_POINT_4D_GLSL

// The hash cellular4D gives the cell at offset c from the cell Pi = mod289(floor(P)): the
// permutation chain of cellular3D with a fourth link for w.
float cellular4DHash(vec4 Pi, vec4 c) {
  return cellularPermute(cellularPermute(cellularPermute(cellularPermute(Pi.x + c.x) + Pi.y + c.y) + Pi.z + c.z) + Pi.w + c.w);
}

// The feature point's offset from its cell centre, before jitter, for the hash h: x, y and z
// as in cellular3D (h is read off in base 7, 7, 6: every hash a distinct point), and w from
// the hash permuted once more, so that w is not tied to x, y or z.
vec4 cellular4DOffset(float h) {
  return vec4(cellular3DOffset(h), fract(cellularPermute(h) * (1.0 / 7.0)) - (3.0 / 7.0));
}

// The squared distance from P to the feature point of the cell at offset c.
float cellular4DPointDistance(vec4 Pi, vec4 Pc, vec4 c, float jitter) {
  vec4 d = Pc - c + jitter * cellular4DOffset(cellular4DHash(Pi, c));
  return d.x * d.x + d.y * d.y + d.z * d.z + d.w * d.w;
}

#endif
