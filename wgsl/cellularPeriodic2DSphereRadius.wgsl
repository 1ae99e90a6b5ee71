// webgl-cellular: cellularPeriodic2DSphereRadius, cellular2DSphereRadius that tiles and takes a seed (Euclidean only) (WGSL).
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. The output:
// Blender's Voronoi Texture node. Written anew here.
// The twin of glsl/cellularPeriodic2DSphereRadius.glsl, operation for operation, so its values are the same.
//
//   fn cellularPeriodic2DSphereRadius(P: vec2f, period: vec2f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> f32
//       (the GLSL defaults: seed 0.0, jitter 1.0)
//
// period, seed and jitter as in cellularPeriodic2D. metric and minkowski: taken for the
// configurable signature, and not read: the proof of exactness bounds Euclidean distances, so
// the search is always Euclidean, and the helpers refuse another metric with a CellularError.
//
// Returns half the distance from P's nearest feature point a to the feature point nearest a;
// it tiles with the period. Exact at every P and jitter, by cellular2DSphereRadius's argument
// (it depends on where points can lie, not on the hash).
// Cost: cellularPeriodic2D's search, then 8 more points, and 16 more where the bound asks.
#include "cellularPeriodic2DCell.wgsl"

// P minus the feature point of the cell at offset c, with the tiled, seeded hash.
fn cellularPeriodic2DDelta(Pi: vec2f, Pf: vec2f, c: vec2f, period: vec2f, seed: f32, jitter: f32) -> vec2f {
  return Pf - (c + 0.5) + jitter * cellular2DOffset(cellularPeriodic2DHash(Pi, c, period, seed));
}

fn cellularPeriodic2DSphereRadius(P: vec2f, period: vec2f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> f32 {
  var cells: vec4f;
  _ = cellularPeriodic2DNearestCells(P, period, seed, jitter, CELLULAR_EUCLIDEAN, minkowski, &cells);
  let Pi = floor(P);
  let Pf = fract(P);
  let A = cells.xy;
  let a = cellularPeriodic2DDelta(Pi, Pf, A, period, seed, jitter);
  var d2 = 100.0; // above any squared distance to the neighbour
  for (var n = 0; n < 9; n++) {
    let c = cellularBlockCell2D(n, 3) - 1.0;
    let v = cellularPeriodic2DDelta(Pi, Pf, A + c, period, seed, jitter) - a;
    if (any(c != vec2f(0.0))) { d2 = min(d2, dot(v, v)); }
  }
  // a, relative to its cell's centre, is where the bound's "P" sits.
  let ring = sqrt(d2) > cellularOutsideBlock2D(jitter * cellular2DOffset(cellularPeriodic2DHash(Pi, A, period, seed)), 0.0, jitter);
  for (var n = 0; n < cellularRing(25, ring); n++) {
    let c = cellularBlockCell2D(n, 5) - 2.0;
    let v = cellularPeriodic2DDelta(Pi, Pf, A + c, period, seed, jitter) - a;
    if (ring && max(abs(c.x), abs(c.y)) == 2.0) { d2 = min(d2, dot(v, v)); }
  }
  return 0.5 * sqrt(d2);
}
