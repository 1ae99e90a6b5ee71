// webgl-cellular: cellular3DGrad, cellular3D with the analytic gradients of F1 and F2.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   cellular3DGradResult cellular3DGrad(vec3 P)                 jitter 1.0
//   cellular3DGradResult cellular3DGrad(vec3 P, float jitter)   jitter in [0, 1]
//
// Returns a cellular3DGradResult:
//   F       vec2(F1, F2), F1 proven exact at every jitter: equal to cellular3D(P, jitter)
//           bit for bit, except where F1 exceeds the bound of cellular-outside.glsl (rare:
//           README, Accuracy) and the shell of cubes two away is searched too; there
//           the nearest point can be one that cellular3D misses
//   gradF1  the gradient of F1 at P: the unit vector from the nearest point towards P
//   gradF2  the gradient of F2 at P, likewise from the second-nearest point
// F is the distance to a fixed point within a cell, so its gradient is (P - point) / F,
// of length 1; it jumps across cell borders, where F is not differentiable. At a feature
// point itself (F = 0) it is not defined; this returns a zero vector there.
// Use: normals of displaced surfaces, e.g. n - strength * (gradF1 - dot(gradF1, n) * n).
// Cost: cellular3D plus a scan for the two cubes by their distances, and two more points.
#include "cellular-nearest3D.glsl"
#ifndef CELLULAR_3D_GRAD_GLSL
#define CELLULAR_3D_GRAD_GLSL

struct cellular3DGradResult {
  vec2 F;
  vec3 gradF1;
  vec3 gradF2;
};

cellular3DGradResult cellular3DGrad(vec3 P, float jitter) {
  vec3 c1;
  vec3 c2;
  vec2 dist = cellular3DNearestCells(P, jitter, c1, c2);
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  cellular3DGradResult result;
  result.F = sqrt(dist);
  // The same deltas whose squared lengths are F1^2 and F2^2.
  vec3 d1 = cellular3DDelta(Pi, Pc, c1, jitter);
  vec3 d2 = cellular3DDelta(Pi, Pc, c2, jitter);
  result.gradF1 = result.F.x > 0.0 ? d1 / result.F.x : vec3(0.0);
  result.gradF2 = result.F.y > 0.0 ? d2 / result.F.y : vec3(0.0);
  return result;
}

cellular3DGradResult cellular3DGrad(vec3 P) { return cellular3DGrad(P, 1.0); }

#endif
