// webgl-cellular: cellularPeriodicSlice2D, cellularSlice2D that tiles and takes a seed (Euclidean only) (WGSL).
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): a z displacement per feature point
// lets a 2D search mimic a planar slice of the 3D field. MIT. Written anew here.
// The twin of glsl/cellularPeriodicSlice2D.glsl, operation for operation, so its values are the same.
//
//   fn cellularPeriodicSlice2D(P: vec2f, period: vec2f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> vec2f
//       (the GLSL defaults: seed 0.0, jitter 1.0)
//
// period, seed and jitter as in cellularPeriodic2D; each point also sits jitter * oz off the
// plane. metric and minkowski: taken for the configurable signature, and not read: the search
// is Euclidean (see the GLSL), and the helpers refuse another metric with a CellularError.
//
// Returns vec2f(F1, F2), 3D distances from P to the nearest two lifted points; it tiles with
// the period. F1 is proven exact at every jitter (the GLSL's argument); F2 can miss a point two
// cells away.
#include "cellularPeriodic2DCell.wgsl"
#include "cellular-point3D.wgsl"

// The squared distance from (Pf, 0) to the lifted feature point of the cell at offset c.
fn cellularPeriodicSlice2DPoint(Pi: vec2f, Pf: vec2f, c: vec2f, period: vec2f, seed: f32, jitter: f32) -> f32 {
  let h = cellularPeriodic2DHash(Pi, c, period, seed);
  let d = Pf - (c + 0.5) + jitter * cellular2DOffset(h);
  let dz = jitter * cellular3DOffset(h).z;
  return d.x * d.x + d.y * d.y + dz * dz;
}

fn cellularPeriodicSlice2D(P: vec2f, period: vec2f, seed: f32, jitter: f32, metric: u32, minkowski: f32) -> vec2f {
  let Pi = floor(P);
  let Pf = fract(P);
  var compared = vec2f(100.0); // above any squared distance in the block
  for (var n = 0; n < 9; n++) { cellularKeepLowest(&compared, cellularPeriodicSlice2DPoint(Pi, Pf, cellularBlockCell2D(n, 3) - 1.0, period, seed, jitter)); }
  // Rare: a point of the ring two cells away could be nearer than F1 (cellular-outside.wgsl).
  let ring = sqrt(compared.x) > cellularOutsideBlock2D(Pf - 0.5, 0.0, jitter);
  for (var n = 0; n < cellularRing(25, ring); n++) {
    let c = cellularBlockCell2D(n, 5) - 2.0;
    if (ring && max(abs(c.x), abs(c.y)) == 2.0) { cellularKeepLowest(&compared, cellularPeriodicSlice2DPoint(Pi, Pf, c, period, seed, jitter)); }
  }
  return sqrt(compared);
}
