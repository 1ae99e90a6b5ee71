// webgl-cellular: cellularPeriodic4D, cellular4D that tiles, takes a seed and a metric (WGSL).
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT, extended to a fourth
// axis; the rings that make F1 exact are ours. Written anew here.
// The twin of glsl/cellularPeriodic4D.glsl, operation for operation, so its values are the same.
//
//   fn cellularPeriodic4D(P: vec4f, period: vec4f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> vec2f
//       (the GLSL defaults: seed 0.0, jitter 1.0, metric CELLULAR_EUCLIDEAN, Minkowski exponent 3.0)
//
// period: integers in [1, 289] per axis; the pattern at P and at P + period is the same,
// so a period in w loops an animation exactly. The wrap happens on the integer cell index,
// before hashing; 289 is "untiled". seed: an integer in [0, 16], taken mod 17: 17 mutually
// uncorrelated patterns, as in cellularPeriodic3D. jitter: in [0, 1].
// metric: CELLULAR_EUCLIDEAN, CELLULAR_MANHATTAN, CELLULAR_CHEBYSHEV or CELLULAR_MINKOWSKI
// (cellular-metric.wgsl); minkowski: its exponent p in [1, 64], read only under CELLULAR_MINKOWSKI.
// Pass constants, so that the compiler drops the other metrics' code.
//
// Returns vec2f(F1, F2) under the metric, from a 3x3x3x3 cell search over cellular4D's points.
// Euclidean F1 lies in [0, 13/7]; Manhattan up to 3.71, Chebyshev up to 13/14.
// Cost: cellular4D plus three permutations (the seed) and the wraps of P's indices;
// Minkowski five pow a point.
// Accuracy: F1 is proven exact under every metric at every jitter: where F1 exceeds the bound
// of cellular-outside.wgsl, the shell of cells two away is searched too; under Manhattan,
// whose F1 reaches 3.70, and Minkowski (F1 up to 13/14 * 4^(1/p)), the shells three and four
// away where F1 still exceeds each bound (README, Accuracy: argument 1). F2 can miss a point
// two cells away.
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.wgsl); fract(P) keeps
// fewer bits as |P| grows.
#include "cellular-hash.wgsl"
#include "cellular-point3D.wgsl"
#include "cellular-sort.wgsl"
#include "cellular-metric.wgsl"
#include "cellular-wrap.wgsl"
#include "cellular-outside.wgsl"
#include "cellular-point4D.wgsl"

// Compared distances from Pc (P relative to its cell's centre) to the feature points of the
// row of cells at offsets (-1..1, j, k, l); the lanes are the x offsets. hxyz is the row's
// hash before w, iw the wrapped w index of offset l.
fn cellularPeriodic4DRow(Pc: vec4f, hxyz: vec3f, iw: f32, j: f32, k: f32, l: f32, jitter: f32, metric: u32, minkowski: f32) -> vec3f {
  let h = cellularPermutev3(hxyz + iw);
  let o = cellular3DOffsetsv3(h);
  let ox = o[0];
  let oy = o[1];
  let oz = o[2];
  let ow = fract(cellularPermutev3(h) * (1.0 / 7.0)) - (3.0 / 7.0);
  let dx = Pc.x - vec3f(-1.0, 0.0, 1.0) + jitter * ox;
  let dy = Pc.y - j + jitter * oy;
  let dz = Pc.z - k + jitter * oz;
  let dw = Pc.w - l + jitter * ow;
  return cellularMetric4D(dx, dy, dz, dw, metric, minkowski);
}

// Folds the three rows at offsets (-1..1, j, k, -1..1) into the per-lane smallest pair;
// iz is the wrapped z index of offset k, iw the wrapped w indices.
fn cellularPeriodic4DKeepColumn(lo: ptr<function, vec3f>, hi: ptr<function, vec3f>, Pc: vec4f, hxy: vec3f, iz: f32, iw: vec3f, j: f32, k: f32, jitter: f32, metric: u32, minkowski: f32) {
  let hxyz = cellularPermutev3(hxy + iz);
  cellularKeepTwo(lo, hi, cellularPeriodic4DRow(Pc, hxyz, iw.x, j, k, -1.0, jitter, metric, minkowski));
  cellularKeepTwo(lo, hi, cellularPeriodic4DRow(Pc, hxyz, iw.y, j, k, 0.0, jitter, metric, minkowski));
  cellularKeepTwo(lo, hi, cellularPeriodic4DRow(Pc, hxyz, iw.z, j, k, 1.0, jitter, metric, minkowski));
}

// The compared distance from Pc to the feature point of the cell at offset c: for the rare
// shells beyond the block, with the operations of the rows above.
fn cellularPeriodic4DPoint(Pi: vec4f, Pc: vec4f, c: vec4f, period: vec4f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> f32 {
  let hx = cellularPermute(cellularPermute(cellularWrap(Pi.x + c.x, period.x)) + cellularWrap(seed, 17.0));
  let hxy = cellularPermute(hx + cellularWrap(Pi.y + c.y, period.y));
  let hxyz = cellularPermute(hxy + cellularWrap(Pi.z + c.z, period.z));
  let d = Pc - c + jitter * cellular4DOffset(cellularPermute(hxyz + cellularWrap(Pi.w + c.w, period.w)));
  return cellularMetric4D(vec3f(d.x), vec3f(d.y), vec3f(d.z), vec3f(d.w), metric, minkowski).x;
}

// Adds the points of the shell of cells "shell" away (Chebyshev, in cells), from the
// (2 shell + 1)^4 block around P's cell, where "taken".
fn cellularPeriodic4DShell(compared: ptr<function, vec2f>, shell: i32, taken: bool, Pi: vec4f, Pc: vec4f, period: vec4f, seed: f32, jitter: f32, metric: u32, minkowski: f32) {
  let side = 2 * shell + 1;
  let far = f32(shell);
  for (var n = 0; n < cellularRing(side * side * side * side, taken); n++) {
    let c = cellularBlockCell4D(n, side) - far;
    let a = abs(c);
    if (taken && max(max(a.x, a.y), max(a.z, a.w)) == far) { cellularKeepLowest(compared, cellularPeriodic4DPoint(Pi, Pc, c, period, seed, jitter, metric, minkowski)); }
  }
}

fn cellularPeriodic4D(P: vec4f, period: vec4f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> vec2f {
  let Pi = floor(P);
  let Pc = fract(P) - 0.5;
  let ix = cellularWrapv3(Pi.x + vec3f(-1.0, 0.0, 1.0), period.x);
  let hx = cellularPermutev3(cellularPermutev3(ix) + cellularWrap(seed, 17.0));
  let iy = cellularWrapv3(Pi.y + vec3f(-1.0, 0.0, 1.0), period.y);
  let iz = cellularWrapv3(Pi.z + vec3f(-1.0, 0.0, 1.0), period.z);
  let iw = cellularWrapv3(Pi.w + vec3f(-1.0, 0.0, 1.0), period.w);
  let hxyBelow = cellularPermutev3(hx + iy.x);
  let hxyLevel = cellularPermutev3(hx + iy.y);
  let hxyAbove = cellularPermutev3(hx + iy.z);
  // Every compared value of the block is below 16 (at most 4 axes of 1.93: 14.9 squared,
  // 7.7 Manhattan), so these start above all of them.
  var lo = vec3f(16.0);
  var hi = vec3f(16.0);
  cellularPeriodic4DKeepColumn(&lo, &hi, Pc, hxyBelow, iz.x, iw, -1.0, -1.0, jitter, metric, minkowski);
  cellularPeriodic4DKeepColumn(&lo, &hi, Pc, hxyLevel, iz.x, iw, 0.0, -1.0, jitter, metric, minkowski);
  cellularPeriodic4DKeepColumn(&lo, &hi, Pc, hxyAbove, iz.x, iw, 1.0, -1.0, jitter, metric, minkowski);
  cellularPeriodic4DKeepColumn(&lo, &hi, Pc, hxyBelow, iz.y, iw, -1.0, 0.0, jitter, metric, minkowski);
  cellularPeriodic4DKeepColumn(&lo, &hi, Pc, hxyLevel, iz.y, iw, 0.0, 0.0, jitter, metric, minkowski);
  cellularPeriodic4DKeepColumn(&lo, &hi, Pc, hxyAbove, iz.y, iw, 1.0, 0.0, jitter, metric, minkowski);
  cellularPeriodic4DKeepColumn(&lo, &hi, Pc, hxyBelow, iz.z, iw, -1.0, 1.0, jitter, metric, minkowski);
  cellularPeriodic4DKeepColumn(&lo, &hi, Pc, hxyLevel, iz.z, iw, 0.0, 1.0, jitter, metric, minkowski);
  cellularPeriodic4DKeepColumn(&lo, &hi, Pc, hxyAbove, iz.z, iw, 1.0, 1.0, jitter, metric, minkowski);
  var compared = cellularLowestTwoPairv3(lo, hi);
  // Rare: a point of the shell two cells away could be nearer than F1 (cellular-outside.wgsl).
  let ring = cellularMetricDistance(compared, metric).x > cellularOutsideBlock4D(Pc, 0.0, jitter);
  cellularPeriodic4DShell(&compared, 2, ring, Pi, Pc, period, seed, jitter, metric, minkowski);
  // Manhattan F1 can reach 3.70, past the shells three (2.07) and four (3.07) cells away;
  // Minkowski F1 can reach 13/14 * 4^(1/p): past 2.07 only for p < 1.73, past 3.07 only for p < 1.16.
  let wide = metric == CELLULAR_MANHATTAN || metric == CELLULAR_MINKOWSKI;
  let shell3 = wide && ring && compared.x > cellularOutsideBlock4D(Pc, 1.0, jitter);
  cellularPeriodic4DShell(&compared, 3, shell3, Pi, Pc, period, seed, jitter, metric, minkowski);
  let shell4 = shell3 && compared.x > cellularOutsideBlock4D(Pc, 2.0, jitter);
  cellularPeriodic4DShell(&compared, 4, shell4, Pi, Pc, period, seed, jitter, metric, minkowski);
  return cellularMetricDistance(compared, metric);
}
