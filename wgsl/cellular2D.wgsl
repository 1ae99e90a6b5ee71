// webgl-cellular: cellular2D, 2D cellular (Worley) noise over a 3x3 cell search (WGSL).
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   fn cellular2D(P: vec2f, jitter: f32) -> vec2f   jitter in [0, 1] (the GLSL default 1.0):
//                                                   0 is a square grid of points
//
// Returns vec2f(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cell. F1 lies in [0, 1.32): the point of P's own cell is never
// farther. F2 rarely exceeds 1.4.
// Cost: 9 feature points; about half the speed of cellular2x2, three times cellular3D.
// Accuracy: the twin of glsl/cellular2D.glsl, operation for operation, so it returns the
// same values: F1 is exact at every jitter in [0, 1] (an exhaustive walk over the hash's
// whole 289 x 289 period; README, Accuracy). F2 can, rarely, miss a point two cells away at
// jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
#include "cellular-hash.wgsl"
#include "cellular-sort.wgsl"

// The hashes of the column of cells whose x hash is hx; the lanes are the y offsets -1, 0, 1.
fn cellular2DColumnHash(hx: f32, Piy: f32) -> vec3f {
  return cellularPermutev3(hx + Piy + vec3f(-1.0, 0.0, 1.0));
}

// Squared distances from Pf to the feature points of the column of cells at x offset i
// (i in -1, 0, 1; the lanes are the y offsets -1, 0, 1), whose hashes are h.
fn cellular2DColumnDistances(Pf: vec2f, h: vec3f, i: f32, jitter: f32) -> vec3f {
  let ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  let oy = cellularMod7v3(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  let dx = Pf.x - (i + 0.5) + jitter * ox;
  let dy = Pf.y - vec3f(-0.5, 0.5, 1.5) + jitter * oy;
  return dx * dx + dy * dy;
}

// The same distances from the column's x hash hx, for the searches that visit one column at a time.
fn cellular2DColumn(Pf: vec2f, Piy: f32, hx: f32, i: f32, jitter: f32) -> vec3f {
  return cellular2DColumnDistances(Pf, cellular2DColumnHash(hx, Piy), i, jitter);
}

// The squared distances of the 3x3 block: left, middle and right are the columns at x
// offsets -1, 0, 1, their lanes the y offsets -1, 0, 1.
fn cellular2DBlock(P: vec2f, jitter: f32, left: ptr<function, vec3f>, middle: ptr<function, vec3f>, right: ptr<function, vec3f>) {
  let Pi = cellularMod289v2(floor(P));
  let Pf = fract(P);
  let hx = cellularPermutev3(Pi.x + vec3f(-1.0, 0.0, 1.0));
  // Every hash before any distance, as in the GLSL twin: the independent hash chains side
  // by side overlap (same values).
  let hLeft = cellular2DColumnHash(hx.x, Pi.y);
  let hMiddle = cellular2DColumnHash(hx.y, Pi.y);
  let hRight = cellular2DColumnHash(hx.z, Pi.y);
  *left = cellular2DColumnDistances(Pf, hLeft, -1.0, jitter);
  *middle = cellular2DColumnDistances(Pf, hMiddle, 0.0, jitter);
  *right = cellular2DColumnDistances(Pf, hRight, 1.0, jitter);
}

// The smallest and second-smallest of the block's squared distances.
fn cellular2DLowestTwo(left: vec3f, middle: vec3f, right: vec3f) -> vec2f {
  var lo = min(left, middle);
  var hi = max(left, middle);
  cellularKeepTwo(&lo, &hi, right);
  return cellularLowestTwoPairv3(lo, hi);
}

fn cellular2D(P: vec2f, jitter: f32) -> vec2f {
  var left: vec3f;
  var middle: vec3f;
  var right: vec3f;
  cellular2DBlock(P, jitter, &left, &middle, &right);
  return sqrt(cellular2DLowestTwo(left, middle, right));
}
