// webgl-cellular: cellularSlice2D, 2D cellular noise that looks like a slice of 3D noise.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): "with the addition of a z
// displacement for each feature point", a 2D search can mimic a planar slice of the 3D
// field without the cost of a 3D search. MIT. Written anew here.
// The twin of glsl/cellularSlice2D.glsl, operation for operation, so its values are the same.
//
//   fn cellularSlice2D(P: vec2f, jitter: f32) -> vec2f   jitter in [0, 1] (the GLSL default 1.0)
//
// Each feature point of cellular2D's 3x3 search also sits jitter * oz off the plane of P,
// oz in {+-1/12, +-3/12, +-5/12} taken from the cell's hash as cellular3D takes its z offset
// (so never in the plane). Returns vec2f(F1, F2), 3D distances from P to the nearest and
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
#include "cellular-hash.wgsl"
#include "cellular-point3D.wgsl"
#include "cellular-sort.wgsl"

// Squared 3D distances from (Pf, 0) to the feature points of the column of cells at x
// offset i (lanes: the y offsets -1, 0, 1). hx is the column's x hash.
fn cellularSlice2DColumn(Pf: vec2f, Piy: f32, hx: f32, i: f32, jitter: f32) -> vec3f {
  let h = cellularPermutev3(hx + Piy + vec3f(-1.0, 0.0, 1.0));
  let o = cellular3DOffsetsv3(h);
  let ox = o[0];
  let oy = o[1];
  let oz = o[2];
  let dx = Pf.x - (i + 0.5) + jitter * ox;
  let dy = Pf.y - vec3f(-0.5, 0.5, 1.5) + jitter * oy;
  let dz = jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

fn cellularSlice2D(P: vec2f, jitter: f32) -> vec2f {
  let Pi = cellularMod289v2(floor(P));
  let Pf = fract(P);
  let hx = cellularPermutev3(Pi.x + vec3f(-1.0, 0.0, 1.0));
  let left = cellularSlice2DColumn(Pf, Pi.y, hx.x, -1.0, jitter);
  let middle = cellularSlice2DColumn(Pf, Pi.y, hx.y, 0.0, jitter);
  let right = cellularSlice2DColumn(Pf, Pi.y, hx.z, 1.0, jitter);
  var lo = min(left, middle);
  var hi = max(left, middle);
  cellularKeepTwo(&lo, &hi, right);
  return sqrt(cellularLowestTwoPairv3(lo, hi));
}
