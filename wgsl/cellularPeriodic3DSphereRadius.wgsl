// webgl-cellular: cellularPeriodic3DSphereRadius, cellular3DSphereRadius that tiles and takes a seed (Euclidean only) (WGSL).
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. The output:
// Blender's Voronoi Texture node. Written anew here.
// The twin of glsl/cellularPeriodic3DSphereRadius.glsl, operation for operation, so its values are the same.
//
//   fn cellularPeriodic3DSphereRadius(P: vec3f, period: vec3f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> f32
//       (the GLSL defaults: seed 0.0, jitter 1.0)
//
// period, seed and jitter as in cellularPeriodic3D. metric and minkowski: taken for the
// configurable signature, and not read: the search is always Euclidean (see the GLSL).
//
// Returns half the distance from P's nearest feature point a to the feature point nearest a;
// it tiles with the period. Exact at every P and jitter, by cellular3DSphereRadius's argument.
// Cost: cellularPeriodic3D's search, then 26 more points, and 98 more where the bound asks.
#include "cellularPeriodic3DCell.wgsl"

// P minus the feature point of the cube at offset c, with the tiled, seeded hash.
fn cellularPeriodic3DDelta(Pi: vec3f, Pc: vec3f, c: vec3f, period: vec3f, seed: f32, jitter: f32) -> vec3f {
  return Pc - c + jitter * cellular3DOffset(cellularPeriodic3DHash(Pi, c, period, seed));
}

fn cellularPeriodic3DSphereRadius(P: vec3f, period: vec3f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> f32 {
  var A: vec3f;
  var second: vec3f;
  _ = cellularPeriodic3DNearestCells(P, period, seed, jitter, CELLULAR_EUCLIDEAN, minkowski, &A, &second);
  let Pi = floor(P);
  let Pc = fract(P) - 0.5;
  let a = cellularPeriodic3DDelta(Pi, Pc, A, period, seed, jitter);
  var d2 = 100.0; // above any squared distance to the neighbour
  for (var n = 0; n < 27; n++) {
    let c = cellularBlockCell3D(n, 3) - 1.0;
    let v = cellularPeriodic3DDelta(Pi, Pc, A + c, period, seed, jitter) - a;
    if (any(c != vec3f(0.0))) { d2 = min(d2, dot(v, v)); }
  }
  let ring = sqrt(d2) > cellularOutsideBlock3D(jitter * cellular3DOffset(cellularPeriodic3DHash(Pi, A, period, seed)), 0.0, jitter);
  for (var n = 0; n < cellularRing(125, ring); n++) {
    let c = cellularBlockCell3D(n, 5) - 2.0;
    let v = cellularPeriodic3DDelta(Pi, Pc, A + c, period, seed, jitter) - a;
    if (ring && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 2.0) { d2 = min(d2, dot(v, v)); }
  }
  return 0.5 * sqrt(d2);
}
