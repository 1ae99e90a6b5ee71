// webgl-cellular: where cellular2D puts the feature point of one cell: its hash, its offset
// and P minus the point, with cellular2D's operations, so a distance computed from these is
// the one cellular2D computes, bit for bit. Shared by the functions that visit cells one by
// one (the nearest-cell search, edges, gradients, and the rings of the searches proven exact).
#include "cellular-hash.glsl"
#ifndef CELLULAR_POINT_2D_GLSL
#define CELLULAR_POINT_2D_GLSL

// The hash cellular2D gives the cell at offset c from the cell Pi = mod289(floor(P)).
float cellular2DHash(vec2 Pi, vec2 c) {
  return cellularPermute(cellularPermute(Pi.x + c.x) + Pi.y + c.y);
}

// The feature point's offset from its cell centre, before jitter, for the hash h.
vec2 cellular2DOffset(float h) {
  return vec2(fract(h * (1.0 / 7.0)) - (3.0 / 7.0),
              cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0));
}

// P minus the feature point of the cell at offset c, with the operations of cellular2D.
vec2 cellular2DDelta(vec2 Pi, vec2 Pf, vec2 c, float jitter) {
  return Pf - (c + 0.5) + jitter * cellular2DOffset(cellular2DHash(Pi, c));
}

#endif
