// webgl-cellular: cellular4D, 4D cellular (Worley) noise over a 3x3x3x3 cell search (WGSL).
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT, extended to a fourth
// axis; the ring that makes F1 exact is ours. Written anew here.
//
//   fn cellular4D(P: vec4f, jitter: f32) -> vec2f   jitter in [0, 1] (the GLSL default 1.0)
//
// Returns vec2f(F1, F2), one point per unit cell of 4D space, within jitter * 3/7 of the
// centre on x, y and w (5/12 on z). F1 lies in [0, 13/7]. Uses: (z, w) round a circle loops
// an animation; vec4f(P3, time) is 3D noise that changes in place.
// Cost: 81 feature points, each with one permutation more for w.
// Accuracy: the twin of glsl/cellular4D.glsl, operation for operation. F1 is proven exact at
// every jitter (the ring two cells away where F1 exceeds the bound of cellular-outside.wgsl);
// F2 can, rarely, miss a point two cells away.
// Precision: the hash repeats every 289 cells on each axis, and fract(P) keeps fewer bits as |P| grows.
#include "cellular-hash.wgsl"
#include "cellular-point3D.wgsl"
#include "cellular-sort.wgsl"
#include "cellular-outside.wgsl"
#include "cellular-point4D.wgsl"

// Squared distances from Pc (P relative to its cell's centre) to the feature points of the
// row of cells at offsets (-1..1, j, k, l); the lanes are the x offsets. hxyz is the row's
// hash before w.
fn cellular4DRow(Pc: vec4f, hxyz: vec3f, Piw: f32, j: f32, k: f32, l: f32, jitter: f32) -> vec3f {
  let h = cellularPermutev3(hxyz + Piw + l);
  let o = cellular3DOffsetsv3(h);
  let ox = o[0];
  let oy = o[1];
  let oz = o[2];
  let ow = fract(cellularPermutev3(h) * (1.0 / 7.0)) - (3.0 / 7.0);
  let dx = Pc.x - vec3f(-1.0, 0.0, 1.0) + jitter * ox;
  let dy = Pc.y - j + jitter * oy;
  let dz = Pc.z - k + jitter * oz;
  let dw = Pc.w - l + jitter * ow;
  return dx * dx + dy * dy + dz * dz + dw * dw;
}

// Folds the three rows at offsets (-1..1, j, k, -1..1) into the per-lane smallest pair.
fn cellular4DKeepColumn(lo: ptr<function, vec3f>, hi: ptr<function, vec3f>, Pi: vec4f, Pc: vec4f, hxy: vec3f, j: f32, k: f32, jitter: f32) {
  let hxyz = cellularPermutev3(hxy + Pi.z + k);
  cellularKeepTwo(lo, hi, cellular4DRow(Pc, hxyz, Pi.w, j, k, -1.0, jitter));
  cellularKeepTwo(lo, hi, cellular4DRow(Pc, hxyz, Pi.w, j, k, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular4DRow(Pc, hxyz, Pi.w, j, k, 1.0, jitter));
}

fn cellular4D(P: vec4f, jitter: f32) -> vec2f {
  let Pi = cellularMod289v4(floor(P));
  let Pc = fract(P) - 0.5;
  let hx = cellularPermutev3(Pi.x + vec3f(-1.0, 0.0, 1.0));
  let hxyBelow = cellularPermutev3(hx + Pi.y - 1.0);
  let hxyLevel = cellularPermutev3(hx + Pi.y);
  let hxyAbove = cellularPermutev3(hx + Pi.y + 1.0);
  // Every squared distance of the block is below 16, so these start above all of them.
  var lo = vec3f(16.0);
  var hi = vec3f(16.0);
  cellular4DKeepColumn(&lo, &hi, Pi, Pc, hxyBelow, -1.0, -1.0, jitter);
  cellular4DKeepColumn(&lo, &hi, Pi, Pc, hxyLevel, 0.0, -1.0, jitter);
  cellular4DKeepColumn(&lo, &hi, Pi, Pc, hxyAbove, 1.0, -1.0, jitter);
  cellular4DKeepColumn(&lo, &hi, Pi, Pc, hxyBelow, -1.0, 0.0, jitter);
  cellular4DKeepColumn(&lo, &hi, Pi, Pc, hxyLevel, 0.0, 0.0, jitter);
  cellular4DKeepColumn(&lo, &hi, Pi, Pc, hxyAbove, 1.0, 0.0, jitter);
  cellular4DKeepColumn(&lo, &hi, Pi, Pc, hxyBelow, -1.0, 1.0, jitter);
  cellular4DKeepColumn(&lo, &hi, Pi, Pc, hxyLevel, 0.0, 1.0, jitter);
  cellular4DKeepColumn(&lo, &hi, Pi, Pc, hxyAbove, 1.0, 1.0, jitter);
  var F = cellularLowestTwoPairv3(lo, hi);
  // Rare: a point of the ring two cells away could be nearer than F1 (cellular-outside.wgsl).
  let ring = sqrt(F.x) > cellularOutsideBlock4D(Pc, 0.0, jitter);
  for (var n = 0; n < cellularRing(625, ring); n++) {
    let c = cellularBlockCell4D(n, 5) - 2.0;
    let a = abs(c);
    if (max(max(a.x, a.y), max(a.z, a.w)) == 2.0) { cellularKeepLowest(&F, cellular4DPointDistance(Pi, Pc, c, jitter)); }
  }
  return sqrt(F);
}
