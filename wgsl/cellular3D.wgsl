// webgl-cellular: cellular3D, 3D cellular (Worley) noise over a 3x3x3 cell search (WGSL).
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   fn cellular3D(P: vec3f, jitter: f32) -> vec2f   jitter in [0, 1] (the GLSL default 1.0):
//                                                   0 is a cubic grid of points
//
// Returns vec2f(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cube. F1 lies in [0, 1.61); in practice F1 and F2 both stay
// below about 1.3.
// Cost: 27 feature points; the slowest, about a third of cellular2D, a third of cellular2x2x2.
// Accuracy: the twin of glsl/cellular3D.glsl, operation for operation. F1 is exact for
// jitter <= 0.839 (an exhaustive walk over the hash's whole 289^3 period; README, Accuracy);
// above it, in rare spots, a point two cubes away is nearer, as in the reference code.
// cellular3DCell, cellular3DEdge and cellular3DGrad are proven exact at every jitter. F2
// can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
#include "cellular-hash.wgsl"
#include "cellular-point3D.wgsl"
#include "cellular-sort.wgsl"

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k), whose hashes are h; the lanes are the x offsets.
fn cellular3DRowDistances(Pc: vec3f, h: vec3f, j: f32, k: f32, jitter: f32) -> vec3f {
  let o = cellular3DOffsetsv3(h);
  let ox = o[0];
  let oy = o[1];
  let oz = o[2];
  let dx = Pc.x - vec3f(-1.0, 0.0, 1.0) + jitter * ox;
  let dy = Pc.y - j + jitter * oy;
  let dz = Pc.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

// The same distances from the row's xy hash hxy, for the searches that visit one row at a time.
fn cellular3DRow(Pc: vec3f, hxy: vec3f, Piz: f32, j: f32, k: f32, jitter: f32) -> vec3f {
  return cellular3DRowDistances(Pc, cellularPermutev3(hxy + Piz + k), j, k, jitter);
}

// The squared distances of the 3x3x3 block: rows[3 (k + 1) + j + 1] holds the row of cubes
// at offsets (-1..1, j, k), its lanes the x offsets.
fn cellular3DBlock(P: vec3f, jitter: f32, rows: ptr<function, array<vec3f, 9>>) {
  let Pi = cellularMod289v3(floor(P));
  let Pc = fract(P) - 0.5;
  let hx = cellularPermutev3(Pi.x + vec3f(-1.0, 0.0, 1.0));
  let hxyBelow = cellularPermutev3(hx + Pi.y - 1.0);
  let hxyLevel = cellularPermutev3(hx + Pi.y);
  let hxyAbove = cellularPermutev3(hx + Pi.y + 1.0);
  // Every hash before any distance, as in the GLSL twin: the nine independent hash chains
  // side by side overlap (same values).
  let hBelowBack = cellularPermutev3(hxyBelow + Pi.z - 1.0);
  let hLevelBack = cellularPermutev3(hxyLevel + Pi.z - 1.0);
  let hAboveBack = cellularPermutev3(hxyAbove + Pi.z - 1.0);
  let hBelow = cellularPermutev3(hxyBelow + Pi.z + 0.0);
  let hLevel = cellularPermutev3(hxyLevel + Pi.z + 0.0);
  let hAbove = cellularPermutev3(hxyAbove + Pi.z + 0.0);
  let hBelowFront = cellularPermutev3(hxyBelow + Pi.z + 1.0);
  let hLevelFront = cellularPermutev3(hxyLevel + Pi.z + 1.0);
  let hAboveFront = cellularPermutev3(hxyAbove + Pi.z + 1.0);
  (*rows)[0] = cellular3DRowDistances(Pc, hBelowBack, -1.0, -1.0, jitter);
  (*rows)[1] = cellular3DRowDistances(Pc, hLevelBack, 0.0, -1.0, jitter);
  (*rows)[2] = cellular3DRowDistances(Pc, hAboveBack, 1.0, -1.0, jitter);
  (*rows)[3] = cellular3DRowDistances(Pc, hBelow, -1.0, 0.0, jitter);
  (*rows)[4] = cellular3DRowDistances(Pc, hLevel, 0.0, 0.0, jitter);
  (*rows)[5] = cellular3DRowDistances(Pc, hAbove, 1.0, 0.0, jitter);
  (*rows)[6] = cellular3DRowDistances(Pc, hBelowFront, -1.0, 1.0, jitter);
  (*rows)[7] = cellular3DRowDistances(Pc, hLevelFront, 0.0, 1.0, jitter);
  (*rows)[8] = cellular3DRowDistances(Pc, hAboveFront, 1.0, 1.0, jitter);
}

// The smallest and second-smallest of the block's squared distances.
fn cellular3DLowestTwo(rows: array<vec3f, 9>) -> vec2f {
  var lo = min(rows[0], rows[1]);
  var hi = max(rows[0], rows[1]);
  cellularKeepTwo(&lo, &hi, rows[2]);
  cellularKeepTwo(&lo, &hi, rows[3]);
  cellularKeepTwo(&lo, &hi, rows[4]);
  cellularKeepTwo(&lo, &hi, rows[5]);
  cellularKeepTwo(&lo, &hi, rows[6]);
  cellularKeepTwo(&lo, &hi, rows[7]);
  cellularKeepTwo(&lo, &hi, rows[8]);
  return cellularLowestTwoPairv3(lo, hi);
}

fn cellular3D(P: vec3f, jitter: f32) -> vec2f {
  var rows: array<vec3f, 9>;
  cellular3DBlock(P, jitter, &rows);
  return sqrt(cellular3DLowestTwo(rows));
}
