// webgl-cellular: cellular2x2, fast 2D cellular (Worley) noise over a 2x2 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular2x2(vec2 P)                 jitter 0.8
//   vec2 cellular2x2(vec2 P, float jitter)   jitter in [0, 1]
//
// Returns vec2(F1, F2): distances from P to the nearest and second-nearest feature point
// among the 4 cells around P. F1 lies in [0, about 1.2].
// Cost: 4 feature points; about twice the speed of cellular2D.
// Accuracy: F1 is mostly right and its errors are small and local; F2 is often wrong and
// has sharp discontinuities. Lower jitter gives fewer errors. The points lean toward one
// corner of their cell, so no jitter above 0 makes F1 exact (an exhaustive walk finds misses
// at every jitter; README, Accuracy).
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
#include "cellular-hash.glsl"
#include "cellular-sort.glsl"
#ifndef CELLULAR_2X2_GLSL
#define CELLULAR_2X2_GLSL

vec2 cellular2x2(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  // Lanes are the cells (0,0), (1,0), (0,1), (1,1).
  vec4 h = cellularPermute(Pi.x + vec4(0.0, 1.0, 0.0, 1.0));
  h = cellularPermute(h + Pi.y + vec4(0.0, 0.0, 1.0, 1.0));
  vec4 ox = cellularMod7(h) * (1.0 / 7.0) + (0.5 / 7.0);
  vec4 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) + (0.5 / 7.0);
  vec4 dx = Pf.x + vec4(-0.5, -1.5, -0.5, -1.5) + jitter * ox;
  vec4 dy = Pf.y + vec4(-0.5, -0.5, -1.5, -1.5) + jitter * oy;
  return sqrt(cellularLowestTwo(dx * dx + dy * dy));
}

vec2 cellular2x2(vec2 P) { return cellular2x2(P, 0.8); }

#endif
