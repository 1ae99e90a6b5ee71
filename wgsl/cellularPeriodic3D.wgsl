// webgl-cellular: cellularPeriodic3D, cellular3D that tiles, takes a seed and a metric (WGSL).
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
// The twin of glsl/cellularPeriodic3D.glsl, operation for operation, so its values are the same.
//
//   fn cellularPeriodic3D(P: vec3f, period: vec3f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> vec2f
//       (the GLSL defaults: seed 0.0, jitter 1.0, metric CELLULAR_EUCLIDEAN, Minkowski exponent 3.0)
//
// period: integers in [1, 289] per axis; the pattern at P and at P + period is the same,
// so a box of period.x by period.y by period.z tiles with no seam (a period in z loops an
// animation). The wrap happens on the integer cell index, before hashing; 289 is "untiled".
// seed: an integer in [0, 16], taken mod 17: 17 mutually uncorrelated patterns; each column
// of cubes moves by its own amount through the plain hash (see cellularPeriodic2D).
// jitter: in [0, 1].
// metric: CELLULAR_EUCLIDEAN, CELLULAR_MANHATTAN, CELLULAR_CHEBYSHEV or CELLULAR_MINKOWSKI
// (cellular-metric.wgsl); minkowski: its exponent p in [1, 64], read only under CELLULAR_MINKOWSKI.
// Pass constants, so that the compiler drops the other metrics' code.
//
// Returns vec2f(F1, F2) under the metric, from a 3x3x3 cell search. Euclidean F1 lies in
// [0, about 1.5]; Manhattan distances are up to sqrt(3) times larger, Chebyshev smaller;
// Minkowski ones lie between Euclidean and Manhattan for p < 2, between Euclidean and Chebyshev above.
// Cost: cellular3D plus three permutations (the seed) and the wraps of P's indices.
// Accuracy: F1 is proven exact under every metric at every jitter: where F1 exceeds the bound of
// cellular-outside.wgsl (under Manhattan about 1 point in 17 at jitter 1, README), the shell
// of cubes two away is searched too, and under Manhattan, whose F1 reaches 2.79, and
// Minkowski with p < 1.37 (F1 up to 13/14 * 3^(1/p)), the shell three away where F1 still
// exceeds the bound. F2 can miss a point two cells away.
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.wgsl); fract(P) keeps
// fewer bits as |P| grows.
#include "cellular-hash.wgsl"
#include "cellular-point3D.wgsl"
#include "cellular-sort.wgsl"
#include "cellular-metric.wgsl"
#include "cellular-wrap.wgsl"
#include "cellular-outside.wgsl"

// Compared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k), whose hashes are h; the lanes are the x offsets.
fn cellularPeriodic3DRowDistances(Pc: vec3f, h: vec3f, j: f32, k: f32, jitter: f32, metric: u32, minkowski: f32) -> vec3f {
  let o = cellular3DOffsetsv3(h);
  let ox = o[0];
  let oy = o[1];
  let oz = o[2];
  let dx = Pc.x - vec3f(-1.0, 0.0, 1.0) + jitter * ox;
  let dy = Pc.y - j + jitter * oy;
  let dz = Pc.z - k + jitter * oz;
  return cellularMetric3D(dx, dy, dz, metric, minkowski);
}

// The same from the row's hash hxy and iz, the wrapped z index of layer k, for the searches
// that visit one row at a time.
fn cellularPeriodic3DRow(Pc: vec3f, hxy: vec3f, iz: f32, j: f32, k: f32, jitter: f32, metric: u32, minkowski: f32) -> vec3f {
  return cellularPeriodic3DRowDistances(Pc, cellularPermutev3(hxy + iz), j, k, jitter, metric, minkowski);
}

// The compared distance from Pc to the feature point of the cube at offset c: for the rare
// shells beyond the block, with the operations of the rows above.
fn cellularPeriodic3DPoint(Pi: vec3f, Pc: vec3f, c: vec3f, period: vec3f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> f32 {
  let hx = cellularPermute(cellularPermute(cellularWrap(Pi.x + c.x, period.x)) + cellularWrap(seed, 17.0));
  let hxy = cellularPermute(hx + cellularWrap(Pi.y + c.y, period.y));
  let h = cellularPermute(hxy + cellularWrap(Pi.z + c.z, period.z));
  let d = Pc - c + jitter * cellular3DOffset(h);
  return cellularMetric3D(vec3f(d.x), vec3f(d.y), vec3f(d.z), metric, minkowski).x;
}

fn cellularPeriodic3D(P: vec3f, period: vec3f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> vec2f {
  let Pi = floor(P);
  let Pc = fract(P) - 0.5;
  let ix = cellularWrapv3(Pi.x + vec3f(-1.0, 0.0, 1.0), period.x);
  let hx = cellularPermutev3(cellularPermutev3(ix) + cellularWrap(seed, 17.0));
  let iy = cellularWrapv3(Pi.y + vec3f(-1.0, 0.0, 1.0), period.y);
  let iz = cellularWrapv3(Pi.z + vec3f(-1.0, 0.0, 1.0), period.z);
  let hxyBelow = cellularPermutev3(hx + iy.x);
  let hxyLevel = cellularPermutev3(hx + iy.y);
  let hxyAbove = cellularPermutev3(hx + iy.z);
  // Every hash before any distance, as the GLSL twin (same values).
  let hBelowBack = cellularPermutev3(hxyBelow + iz.x);
  let hLevelBack = cellularPermutev3(hxyLevel + iz.x);
  let hAboveBack = cellularPermutev3(hxyAbove + iz.x);
  let hBelow = cellularPermutev3(hxyBelow + iz.y);
  let hLevel = cellularPermutev3(hxyLevel + iz.y);
  let hAbove = cellularPermutev3(hxyAbove + iz.y);
  let hBelowFront = cellularPermutev3(hxyBelow + iz.z);
  let hLevelFront = cellularPermutev3(hxyLevel + iz.z);
  let hAboveFront = cellularPermutev3(hxyAbove + iz.z);
  let d0 = cellularPeriodic3DRowDistances(Pc, hBelowBack, -1.0, -1.0, jitter, metric, minkowski);
  let d1 = cellularPeriodic3DRowDistances(Pc, hLevelBack, 0.0, -1.0, jitter, metric, minkowski);
  var lo = min(d0, d1);
  var hi = max(d0, d1);
  cellularKeepTwo(&lo, &hi, cellularPeriodic3DRowDistances(Pc, hAboveBack, 1.0, -1.0, jitter, metric, minkowski));
  cellularKeepTwo(&lo, &hi, cellularPeriodic3DRowDistances(Pc, hBelow, -1.0, 0.0, jitter, metric, minkowski));
  cellularKeepTwo(&lo, &hi, cellularPeriodic3DRowDistances(Pc, hLevel, 0.0, 0.0, jitter, metric, minkowski));
  cellularKeepTwo(&lo, &hi, cellularPeriodic3DRowDistances(Pc, hAbove, 1.0, 0.0, jitter, metric, minkowski));
  cellularKeepTwo(&lo, &hi, cellularPeriodic3DRowDistances(Pc, hBelowFront, -1.0, 1.0, jitter, metric, minkowski));
  cellularKeepTwo(&lo, &hi, cellularPeriodic3DRowDistances(Pc, hLevelFront, 0.0, 1.0, jitter, metric, minkowski));
  cellularKeepTwo(&lo, &hi, cellularPeriodic3DRowDistances(Pc, hAboveFront, 1.0, 1.0, jitter, metric, minkowski));
  var compared = cellularLowestTwoPairv3(lo, hi);
  // Rare: a point of the shell two cubes away could be nearer than F1 (cellular-outside.wgsl).
  let ring = cellularMetricDistance(compared, metric).x > cellularOutsideBlock3D(Pc, 0.0, jitter);
  for (var n = 0; n < cellularRing(125, ring); n++) {
    let c = cellularBlockCell3D(n, 5) - 2.0;
    if (ring && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 2.0) { cellularKeepLowest(&compared, cellularPeriodic3DPoint(Pi, Pc, c, period, seed, jitter, metric, minkowski)); }
  }
  // Manhattan F1 can reach 3 * 13/14 = 2.79, past the shell three cubes away (2.07);
  // Minkowski F1 can reach 13/14 * 3^(1/p), past it for p < 1.37.
  let shell = (metric == CELLULAR_MANHATTAN || metric == CELLULAR_MINKOWSKI) && ring && compared.x > cellularOutsideBlock3D(Pc, 1.0, jitter);
  for (var n = 0; n < cellularRing(343, shell); n++) {
    let c = cellularBlockCell3D(n, 7) - 3.0;
    if (shell && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 3.0) { cellularKeepLowest(&compared, cellularPeriodic3DPoint(Pi, Pc, c, period, seed, jitter, metric, minkowski)); }
  }
  return cellularMetricDistance(compared, metric);
}
