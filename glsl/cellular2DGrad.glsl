// webgl-cellular: cellular2DGrad, cellular2D with the analytic gradients of F1 and F2.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   cellular2DGradResult cellular2DGrad(vec2 P)                 jitter 1.0
//   cellular2DGradResult cellular2DGrad(vec2 P, float jitter)   jitter in [0, 1]
//
// Returns a cellular2DGradResult:
//   F       vec2(F1, F2), equal to cellular2D(P, jitter) bit for bit
//   gradF1  the gradient of F1 at P: the unit vector from the nearest point towards P
//   gradF2  the gradient of F2 at P, likewise from the second-nearest point
// F is the distance to a fixed point within a cell, so its gradient is (P - point) / F,
// of length 1; it jumps across cell borders, where F is not differentiable. At a feature
// point itself (F = 0) it is not defined; this returns a zero vector there.
// Use: bump mapping and normals, e.g. normalize(vec3(-strength * gradF1, 1.0)).
// Cost: cellular2D plus a scan for the two cells by their distances, and two more points.
#include "cellular-nearest2D.glsl"
#ifndef CELLULAR_2D_GRAD_GLSL
#define CELLULAR_2D_GRAD_GLSL

struct cellular2DGradResult {
  vec2 F;
  vec2 gradF1;
  vec2 gradF2;
};

cellular2DGradResult cellular2DGrad(vec2 P, float jitter) {
  vec4 cells;
  vec2 dist = cellular2DNearestCells(P, jitter, cells);
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  cellular2DGradResult result;
  result.F = sqrt(dist);
  // The same deltas whose squared lengths are F1^2 and F2^2.
  vec2 d1 = cellular2DDelta(Pi, Pf, cells.xy, jitter);
  vec2 d2 = cellular2DDelta(Pi, Pf, cells.zw, jitter);
  result.gradF1 = result.F.x > 0.0 ? d1 / result.F.x : vec2(0.0);
  result.gradF2 = result.F.y > 0.0 ? d2 / result.F.y : vec2(0.0);
  return result;
}

cellular2DGradResult cellular2DGrad(vec2 P) { return cellular2DGrad(P, 1.0); }

#endif
