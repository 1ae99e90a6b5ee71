// webgl-cellular: cellular2DBruteForce, the true F1 and F2 of cellular2D's feature points.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT; the brute-force
// search is ours. Written anew here.
//
//   vec2 cellular2DBruteForce(vec2 P)                 jitter 1.0
//   vec2 cellular2DBruteForce(vec2 P, float jitter)   jitter in [0, 1]
//
// Returns vec2(F1, F2) over the same feature points as cellular2D, searching the 5x5
// cells around P: a reference for cellular2D's rare F2 misses, and the cost of exactness.
// Why 5x5 is enough: F2 is at most about 1.71 (P's own point and one neighbour's), and
// every point three cells away is more than 2.07 away. The search is plain on purpose.
// Cost: 25 feature points, unvectorised; several times slower than cellular2D.
#include "cellular-hash.glsl"
#ifndef CELLULAR_2D_BRUTE_FORCE_GLSL
#define CELLULAR_2D_BRUTE_FORCE_GLSL

vec2 cellular2DBruteForce(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  float f1 = 1e9;
  float f2 = 1e9;
  for (int i = -2; i <= 2; i++) {
    float x = float(i);
    float hx = cellularPermute(Pi.x + x);
    for (int j = -2; j <= 2; j++) {
      float y = float(j);
      float h = cellularPermute(hx + Pi.y + y);
      float ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
      float oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
      float dx = Pf.x - (x + 0.5) + jitter * ox;
      float dy = Pf.y - (y + 0.5) + jitter * oy;
      float d = dx * dx + dy * dy;
      f2 = min(f2, max(f1, d));
      f1 = min(f1, d);
    }
  }
  return sqrt(vec2(f1, f2));
}

vec2 cellular2DBruteForce(vec2 P) { return cellular2DBruteForce(P, 1.0); }

#endif
