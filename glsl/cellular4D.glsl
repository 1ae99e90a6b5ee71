// webgl-cellular: cellular4D, 4D cellular (Worley) noise over a 3x3x3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT, extended to a fourth
// axis here; the ring that makes F1 exact is ours. Written anew here.
//
//   vec2 cellular4D(vec4 P)                 jitter 1.0
//   vec2 cellular4D(vec4 P, float jitter)   jitter in [0, 1]: 0 is a 4D grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cell of 4D space, within jitter * 3/7 of the cell centre on x,
// y and w (5/12 on z). F1 lies in [0, 13/7]: the point of P's own cell is never farther.
// Uses: w moving round a circle, P = vec4(x, y, r cos t, r sin t), loops an animation of a
// 2D pattern; vec4(P3, time) is 3D noise that changes with time without moving.
// Cost: 81 feature points, each with one permutation more for w: about 4 times cellular3D's
// time and 13 times cellular2D's (llvmpipe, 16 evaluations a pixel; one run, noisy).
// Accuracy: F1 is proven exact at every jitter: where F1 exceeds the bound of
// cellular-outside.glsl (rare: README, Accuracy), the ring of cells two away is searched
// too, and no point farther can be nearer (F1 <= 13/7 < 2.07). F2 can, rarely, miss a point
// two cells away.
// Precision: the hash repeats every 289 cells on each axis (289^4 cells), and fract(P)
// keeps fewer bits as |P| grows.
#include "cellular-hash.glsl"
#include "cellular-point3D.glsl"
#include "cellular-sort.glsl"
#include "cellular-outside.glsl"
#include "cellular-point4D.glsl"
#ifndef CELLULAR_4D_GLSL
#define CELLULAR_4D_GLSL

// Squared distances from Pc (P relative to its cell's centre) to the feature points of the
// row of cells at offsets (-1..1, j, k, l); the lanes are the x offsets. hxyz is the row's
// hash before w.
vec3 cellular4DRow(vec4 Pc, vec3 hxyz, float Piw, float j, float k, float l, float jitter) {
  vec3 h = cellularPermute(hxyz + Piw + l);
  vec3 ox;
  vec3 oy;
  vec3 oz;
  cellular3DOffsets(h, ox, oy, oz);
  vec3 ow = fract(cellularPermute(h) * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - j + jitter * oy;
  vec3 dz = Pc.z - k + jitter * oz;
  vec3 dw = Pc.w - l + jitter * ow;
  return dx * dx + dy * dy + dz * dz + dw * dw;
}

// Folds the three rows at offsets (-1..1, j, k, -1..1) into the per-lane smallest pair.
void cellular4DKeepColumn(inout vec3 lo, inout vec3 hi, vec4 Pi, vec4 Pc, vec3 hxy, float j, float k, float jitter) {
  vec3 hxyz = cellularPermute(hxy + Pi.z + k);
  cellularKeepTwo(lo, hi, cellular4DRow(Pc, hxyz, Pi.w, j, k, -1.0, jitter));
  cellularKeepTwo(lo, hi, cellular4DRow(Pc, hxyz, Pi.w, j, k, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular4DRow(Pc, hxyz, Pi.w, j, k, 1.0, jitter));
}

vec2 cellular4D(vec4 P, float jitter) {
  vec4 Pi = cellularMod289(floor(P));
  vec4 Pc = fract(P) - 0.5;
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 hxyBelow = cellularPermute(hx + Pi.y - 1.0);
  vec3 hxyLevel = cellularPermute(hx + Pi.y);
  vec3 hxyAbove = cellularPermute(hx + Pi.y + 1.0);
  // Every squared distance of the block is below 16, so these start above all of them.
  vec3 lo = vec3(16.0);
  vec3 hi = vec3(16.0);
  cellular4DKeepColumn(lo, hi, Pi, Pc, hxyBelow, -1.0, -1.0, jitter);
  cellular4DKeepColumn(lo, hi, Pi, Pc, hxyLevel, 0.0, -1.0, jitter);
  cellular4DKeepColumn(lo, hi, Pi, Pc, hxyAbove, 1.0, -1.0, jitter);
  cellular4DKeepColumn(lo, hi, Pi, Pc, hxyBelow, -1.0, 0.0, jitter);
  cellular4DKeepColumn(lo, hi, Pi, Pc, hxyLevel, 0.0, 0.0, jitter);
  cellular4DKeepColumn(lo, hi, Pi, Pc, hxyAbove, 1.0, 0.0, jitter);
  cellular4DKeepColumn(lo, hi, Pi, Pc, hxyBelow, -1.0, 1.0, jitter);
  cellular4DKeepColumn(lo, hi, Pi, Pc, hxyLevel, 0.0, 1.0, jitter);
  cellular4DKeepColumn(lo, hi, Pi, Pc, hxyAbove, 1.0, 1.0, jitter);
  vec2 F = cellularLowestTwo(lo, hi);
  // Rare: a point of the ring two cells away could be nearer than F1 (cellular-outside.glsl).
  bool ring = sqrt(F.x) > cellularOutsideBlock(Pc, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(625, ring); n++) {
    vec4 c = cellularBlockCell4D(n, 5) - 2.0;
    vec4 a = abs(c);
    if (ring && max(max(a.x, a.y), max(a.z, a.w)) == 2.0) cellularKeepLowest(F, cellular4DPointDistance(Pi, Pc, c, jitter));
  }
  return sqrt(F);
}

vec2 cellular4D(vec4 P) { return cellular4D(P, 1.0); }

#endif
