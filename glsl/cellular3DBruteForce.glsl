// webgl-cellular: cellular3DBruteForce, the true F1 and F2 of cellular3D's feature points.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT; the brute-force
// search is ours. Written anew here.
//
//   vec2 cellular3DBruteForce(vec3 P)                 jitter 1.0
//   vec2 cellular3DBruteForce(vec3 P, float jitter)   jitter in [0, 1]
//
// Returns vec2(F1, F2) over the same feature points as cellular3D, searching the 5x5x5
// cubes around P: a reference for cellular3D's rare F2 misses, and the cost of exactness.
// Why 5x5x5 is enough: F2 is at most about 1.93 (P's own point and one neighbour's), and
// every point three cubes away is more than 2.07 away. The search is plain on purpose.
// Cost: 125 feature points, unvectorised; several times slower than cellular3D.
#include "cellular-hash.glsl"
#ifndef CELLULAR_3D_BRUTE_FORCE_GLSL
#define CELLULAR_3D_BRUTE_FORCE_GLSL

vec2 cellular3DBruteForce(vec3 P, float jitter) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  float f1 = 1e9;
  float f2 = 1e9;
  for (int i = -2; i <= 2; i++) {
    float x = float(i);
    float hx = cellularPermute(Pi.x + x);
    for (int j = -2; j <= 2; j++) {
      float y = float(j);
      float hxy = cellularPermute(hx + Pi.y + y);
      for (int k = -2; k <= 2; k++) {
        float z = float(k);
        float h = cellularPermute(hxy + Pi.z + z);
        float ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
        float oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
        float oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
        float dx = Pc.x - x + jitter * ox;
        float dy = Pc.y - y + jitter * oy;
        float dz = Pc.z - z + jitter * oz;
        float d = dx * dx + dy * dy + dz * dz;
        f2 = min(f2, max(f1, d));
        f1 = min(f1, d);
      }
    }
  }
  return sqrt(vec2(f1, f2));
}

vec2 cellular3DBruteForce(vec3 P) { return cellular3DBruteForce(P, 1.0); }

#endif
