// webgl-cellular: cellular2D, 2D cellular (Worley) noise over a 3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular2D(vec2 P)                 jitter 1.0
//   vec2 cellular2D(vec2 P, float jitter)   jitter in [0, 1]: 0 is a square grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cell. F1 lies in [0, 1.32): the point of P's own cell is never
// farther. F2 rarely exceeds 1.4.
// Cost: 9 feature points; about half the speed of cellular2x2, three times cellular3D.
// Accuracy: F1 is exact at every jitter in [0, 1]: an exhaustive walk over the hash's whole
// 289 x 289 period finds no P and no jitter at which a point outside the 3x3 block is
// nearer (bench/period-walk.js; README, Accuracy). F2 can, rarely, miss a point two cells
// away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
#include "cellular-hash.glsl"
#include "cellular-sort.glsl"
#ifndef CELLULAR_2D_GLSL
#define CELLULAR_2D_GLSL

// The hashes of the column of cells at x offset i, whose x hash is hx; the lanes are the
// y offsets -1, 0, 1.
vec3 cellular2DColumnHash(float hx, float Piy) {
  return cellularPermute(hx + Piy + vec3(-1.0, 0.0, 1.0));
}

// P minus the feature points of the column of cells at x offset i (i in -1, 0, 1; the
// lanes are the y offsets -1, 0, 1), whose hashes are h: x parts in dx, y parts in dy.
void cellular2DColumnDeltas(vec2 Pf, vec3 h, float i, float jitter, out vec3 dx, out vec3 dy) {
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  dx = Pf.x - (i + 0.5) + jitter * ox;
  dy = Pf.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
}

// Their squared distances from Pf.
vec3 cellular2DColumnDistances(vec2 Pf, vec3 h, float i, float jitter) {
  vec3 dx;
  vec3 dy;
  cellular2DColumnDeltas(Pf, h, i, jitter, dx, dy);
  return dx * dx + dy * dy;
}

// The same distances from the column's x hash hx, for the searches that visit one column at a time.
vec3 cellular2DColumn(vec2 Pf, float Piy, float hx, float i, float jitter) {
  return cellular2DColumnDistances(Pf, cellular2DColumnHash(hx, Piy), i, jitter);
}

// P minus the feature points of the 3x3 block: dx[i + 1] and dy[i + 1] hold the column
// of cells at x offset i, their lanes the y offsets -1, 0, 1.
void cellular2DBlockDeltas(vec2 P, float jitter, out vec3 dx[3], out vec3 dy[3]) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  // Every hash before any distance: the three hash chains are independent, and side by
  // side they overlap (llvmpipe: 1.1x the column-by-column order; same values).
  vec3 hLeft = cellular2DColumnHash(hx.x, Pi.y);
  vec3 hMiddle = cellular2DColumnHash(hx.y, Pi.y);
  vec3 hRight = cellular2DColumnHash(hx.z, Pi.y);
  cellular2DColumnDeltas(Pf, hLeft, -1.0, jitter, dx[0], dy[0]);
  cellular2DColumnDeltas(Pf, hMiddle, 0.0, jitter, dx[1], dy[1]);
  cellular2DColumnDeltas(Pf, hRight, 1.0, jitter, dx[2], dy[2]);
}

// The squared lengths of cellular2DBlockDeltas' deltas, column by column.
void cellular2DBlockDistances(vec3 dx[3], vec3 dy[3], out vec3 left, out vec3 middle, out vec3 right) {
  left = dx[0] * dx[0] + dy[0] * dy[0];
  middle = dx[1] * dx[1] + dy[1] * dy[1];
  right = dx[2] * dx[2] + dy[2] * dy[2];
}

// The squared distances of the 3x3 block: left, middle and right are the columns at x
// offsets -1, 0, 1, their lanes the y offsets -1, 0, 1.
void cellular2DBlock(vec2 P, float jitter, out vec3 left, out vec3 middle, out vec3 right) {
  vec3 dx[3];
  vec3 dy[3];
  cellular2DBlockDeltas(P, jitter, dx, dy);
  cellular2DBlockDistances(dx, dy, left, middle, right);
}

// The smallest and second-smallest of the block's squared distances.
vec2 cellular2DLowestTwo(vec3 left, vec3 middle, vec3 right) {
  vec3 lo = cellularNearer(left, middle);
  vec3 hi = cellularFarther(left, middle);
  cellularKeepTwo(lo, hi, right);
  return cellularLowestTwo(lo, hi);
}

vec2 cellular2D(vec2 P, float jitter) {
  vec3 left;
  vec3 middle;
  vec3 right;
  cellular2DBlock(P, jitter, left, middle, right);
  return sqrt(cellular2DLowestTwo(left, middle, right));
}

vec2 cellular2D(vec2 P) { return cellular2D(P, 1.0); }

#endif
