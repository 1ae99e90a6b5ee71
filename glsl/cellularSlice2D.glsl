// webgl-cellular: cellularSlice2D, 2D cellular noise that looks like a slice of 3D noise.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): "with the addition of a z
// displacement for each feature point", a 2D search can mimic a planar slice of the 3D
// field without the cost of a 3D search. MIT. Written anew here.
//
//   vec2 cellularSlice2D(vec2 P)                 jitter 1.0
//   vec2 cellularSlice2D(vec2 P, float jitter)   jitter in [0, 1]
//
// Each feature point of cellular2D's 3x3 search also sits jitter * oz off the plane of P,
// oz in {+-1/12, +-3/12, +-5/12} taken from the cell's hash as cellular3D takes its z offset
// (so never in the plane). Returns vec2(F1, F2), 3D distances from P to the nearest and
// second-nearest of those points: no cell reaches F1 = 0 at its centre, and cells differ
// in how dark their centres are, as in a slice through cellular3D.
// F1 lies in [jitter / 12, about 1.2], F2 in [F1, about 1.5] (the largest over 400,000
// random points: 1.16 and 1.43).
// Cost: 9 feature points, cellular2D plus one multiply-add per point; against cellular3D's
// 27 (README: measured speed).
// Accuracy: F1 is exact at every jitter: an exhaustive walk over the hash's whole period
// finds no P at which a point outside the 3x3 block is nearer (README, Accuracy). F2 can
// miss a point two cells away, rarely (README: how often).
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
#include "cellular-hash.glsl"
#include "cellular-point3D.glsl"
#include "cellular-sort.glsl"
#ifndef CELLULAR_SLICE_2D_GLSL
#define CELLULAR_SLICE_2D_GLSL

// Squared 3D distances from (Pf, 0) to the feature points of the column of cells at x
// offset i (lanes: the y offsets -1, 0, 1). hx is the column's x hash.
vec3 cellularSlice2DColumn(vec2 Pf, float Piy, float hx, float i, float jitter) {
  vec3 h = cellularPermute(hx + Piy + vec3(-1.0, 0.0, 1.0));
  vec3 ox;
  vec3 oy;
  vec3 oz;
  cellular3DOffsets(h, ox, oy, oz);
  vec3 dx = Pf.x - (i + 0.5) + jitter * ox;
  vec3 dy = Pf.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  vec3 dz = jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellularSlice2D(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 left = cellularSlice2DColumn(Pf, Pi.y, hx.x, -1.0, jitter);
  vec3 middle = cellularSlice2DColumn(Pf, Pi.y, hx.y, 0.0, jitter);
  vec3 right = cellularSlice2DColumn(Pf, Pi.y, hx.z, 1.0, jitter);
  vec3 lo = cellularNearer(left, middle);
  vec3 hi = cellularFarther(left, middle);
  cellularKeepTwo(lo, hi, right);
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellularSlice2D(vec2 P) { return cellularSlice2D(P, 1.0); }

#endif
