// webgl-cellular: cellularPeriodic2D, cellular2D that tiles, takes a seed and a metric (WGSL).
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
// The twin of glsl/cellularPeriodic2D.glsl, operation for operation, so its values are the same.
//
//   fn cellularPeriodic2D(P: vec2f, period: vec2f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> vec2f
//       (the GLSL defaults: seed 0.0, jitter 1.0, metric CELLULAR_EUCLIDEAN, Minkowski exponent 3.0)
//
// period: integers in [1, 289] per axis; the pattern at P and at P + period is the same,
// so a period.x by period.y rectangle tiles with no seam. The wrap happens on the integer
// cell index, before hashing. 289, the plain hash's own repeat, is "untiled".
// seed: an integer in [0, 16], taken mod 17: 17 mutually uncorrelated patterns. It is
// hashed in right after the x index, so each column of cells moves by its own amount
// through the plain hash: the distribution is unchanged, and a seed is not a translation
// of the pattern (two seeds' tiles differ). Why 17: the polynomial is linear modulo 17
// (289 = 17^2), so seeds 17 apart would move every column by the same amount.
// jitter: in [0, 1].
// metric: CELLULAR_EUCLIDEAN, CELLULAR_MANHATTAN, CELLULAR_CHEBYSHEV or CELLULAR_MINKOWSKI
// (cellular-metric.wgsl); minkowski: its exponent p in [1, 64], read only under CELLULAR_MINKOWSKI.
// Pass constants, so that the compiler drops the other metrics' code.
//
// Returns vec2f(F1, F2) under the metric, from a 3x3 cell search. Euclidean F1 lies in
// [0, about 1.3]; Manhattan distances are up to sqrt(2) times larger, Chebyshev smaller;
// Minkowski ones lie between Euclidean and Manhattan for p < 2, between Euclidean and Chebyshev above.
// Cost: cellular2D plus three permutations (the seed) and the wraps of P's indices
// (README: measured).
// Accuracy: F1 is proven exact under every metric at every jitter: where F1 exceeds the bound of
// cellular-outside.wgsl (under Manhattan about 1 point in 170 at jitter 1, README), the ring
// of cells two away is searched too. F2 can miss a point two cells away (README: how often).
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.wgsl); fract(P) keeps
// fewer bits as |P| grows.
#include "cellular-hash.wgsl"
#include "cellular-sort.wgsl"
#include "cellular-metric.wgsl"
#include "cellular-wrap.wgsl"
#include "cellular-outside.wgsl"

// Compared distances from Pf to the feature points of the column of cells at x offset i
// (lanes: the y offsets -1, 0, 1), whose hashes are h.
fn cellularPeriodic2DColumnDistances(Pf: vec2f, h: vec3f, i: f32, jitter: f32, metric: u32, minkowski: f32) -> vec3f {
  let ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  let oy = cellularMod7v3(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  let dx = Pf.x - (i + 0.5) + jitter * ox;
  let dy = Pf.y - vec3f(-0.5, 0.5, 1.5) + jitter * oy;
  return cellularMetric2D(dx, dy, metric, minkowski);
}

// The same from the column's seeded x hash hx and the wrapped y indices iy, for the searches
// that visit one column at a time.
fn cellularPeriodic2DColumn(Pf: vec2f, iy: vec3f, hx: f32, i: f32, jitter: f32, metric: u32, minkowski: f32) -> vec3f {
  return cellularPeriodic2DColumnDistances(Pf, cellularPermutev3(hx + iy), i, jitter, metric, minkowski);
}

// The compared distance from Pf to the feature point of the cell at offset c: for the rare
// ring beyond the block, with the operations of the columns above.
fn cellularPeriodic2DPoint(Pi: vec2f, Pf: vec2f, c: vec2f, period: vec2f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> f32 {
  let hx = cellularPermute(cellularPermute(cellularWrap(Pi.x + c.x, period.x)) + cellularWrap(seed, 17.0));
  let h = cellularPermute(hx + cellularWrap(Pi.y + c.y, period.y));
  let dx = Pf.x - (c.x + 0.5) + jitter * (fract(h * (1.0 / 7.0)) - (3.0 / 7.0));
  let dy = Pf.y - (c.y + 0.5) + jitter * (cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0));
  return cellularMetric2D(vec3f(dx), vec3f(dy), metric, minkowski).x;
}

fn cellularPeriodic2D(P: vec2f, period: vec2f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> vec2f {
  let Pi = floor(P);
  let Pf = fract(P);
  let ix = cellularWrapv3(Pi.x + vec3f(-1.0, 0.0, 1.0), period.x);
  let hx = cellularPermutev3(cellularPermutev3(ix) + cellularWrap(seed, 17.0));
  let iy = cellularWrapv3(Pi.y + vec3f(-1.0, 0.0, 1.0), period.y);
  // Every hash before any distance, as the GLSL twin (same values).
  let hLeft = cellularPermutev3(hx.x + iy);
  let hMiddle = cellularPermutev3(hx.y + iy);
  let hRight = cellularPermutev3(hx.z + iy);
  let left = cellularPeriodic2DColumnDistances(Pf, hLeft, -1.0, jitter, metric, minkowski);
  let middle = cellularPeriodic2DColumnDistances(Pf, hMiddle, 0.0, jitter, metric, minkowski);
  let right = cellularPeriodic2DColumnDistances(Pf, hRight, 1.0, jitter, metric, minkowski);
  var lo = min(left, middle);
  var hi = max(left, middle);
  cellularKeepTwo(&lo, &hi, right);
  var compared = cellularLowestTwoPairv3(lo, hi);
  // Rare: a point of the ring two cells away could be nearer than F1 (cellular-outside.wgsl).
  let ring = cellularMetricDistance(compared, metric).x > cellularOutsideBlock2D(Pf - 0.5, 0.0, jitter);
  for (var n = 0; n < cellularRing(25, ring); n++) {
    let c = cellularBlockCell2D(n, 5) - 2.0;
    if (ring && max(abs(c.x), abs(c.y)) == 2.0) { cellularKeepLowest(&compared, cellularPeriodic2DPoint(Pi, Pf, c, period, seed, jitter, metric, minkowski)); }
  }
  return cellularMetricDistance(compared, metric);
}
