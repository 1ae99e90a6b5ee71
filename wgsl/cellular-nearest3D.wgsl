// webgl-cellular: which cubes hold cellular3D's nearest and second-nearest feature points
// (WGSL), searching the shell two cubes away where it could hold a nearer point, so F1 is
// exact at every jitter. Shared by cellular3DCell, cellular3DEdge and cellular3DGrad; the
// twin of glsl/cellular-nearest3D.glsl. Within the 3x3x3 block the squared distances and
// F1, F2 come from cellular3D's own block and network, so they are cellular3D's there, bit
// for bit; the cubes are then found by their distances (cellular-first.wgsl).
#include "cellular3D.wgsl"
#include "cellular-point3D.wgsl"
#include "cellular-outside.wgsl"
#include "cellular-first.wgsl"

// Folds the squared distance d of cube c's point into the nearest two: dist holds their
// squared distances, c1 the nearest cube and c2 the second.
fn cellularKeepNearest3D(dist: ptr<function, vec2f>, c1: ptr<function, vec3f>, c2: ptr<function, vec3f>, d: f32, c: vec3f) {
  if (d < (*dist).x) {
    *dist = vec2f(d, (*dist).x);
    *c2 = *c1;
    *c1 = c;
  } else if (d < (*dist).y) {
    (*dist).y = d;
    *c2 = c;
  }
}

fn cellularKeepNearestRow(dist: ptr<function, vec2f>, c1: ptr<function, vec3f>, c2: ptr<function, vec3f>, row: vec3f, j: f32, k: f32) {
  cellularKeepNearest3D(dist, c1, c2, row.x, vec3f(-1.0, j, k));
  cellularKeepNearest3D(dist, c1, c2, row.y, vec3f(0.0, j, k));
  cellularKeepNearest3D(dist, c1, c2, row.z, vec3f(1.0, j, k));
}

// F1^2 and F2^2 of cellular3D, and in c1, c2 the offsets of the cubes that give them.
// The cube offset of index n of cellular3D's block (n = 9 (z + 1) + 3 (y + 1) + x + 1).
fn cellular3DBlockCell(n: f32) -> vec3f {
  let z = floor((n + 0.5) * (1.0 / 9.0));
  let xy = n - 9.0 * z;
  let y = floor((xy + 0.5) * (1.0 / 3.0));
  return vec3f(xy - 3.0 * y, y, z) - 1.0;
}

fn cellular3DNearestCells(P: vec3f, jitter: f32, c1: ptr<function, vec3f>, c2: ptr<function, vec3f>) -> vec2f {
  var rows: array<vec3f, 9>;
  cellular3DBlock(P, jitter, &rows);
  var dist = cellular3DLowestTwo(rows);
  // The cubes found by their distances (cellular-first.wgsl), scanning the rows backwards.
  var first = 27.0; // none
  var atSecond = vec2f(27.0);
  for (var r = 8; r >= 0; r--) {
    first = cellularFirstLane(rows[r], dist.x, 3.0 * f32(r), first);
    atSecond = cellularFirstTwoLanes(rows[r], dist.y, 3.0 * f32(r), atSecond);
  }
  *c1 = cellular3DBlockCell(first);
  *c2 = cellular3DBlockCell(cellularSecondCell(dist, atSecond));
  let Pi = cellularMod289v3(floor(P));
  let Pc = fract(P) - 0.5;
  // Where a point of the shell two cubes away could be nearer than F1 (cellular3D misses it,
  // rarely, at jitter near 1), search that shell too, in the same z, y, x order.
  let ring = sqrt(dist.x) > cellularOutsideBlock3D(Pc, 0.0, jitter);
  for (var n = 0; n < cellularRing(125, ring); n++) {
    let c = cellularBlockCell3D(n, 5) - 2.0;
    if (ring && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 2.0) {
      let d = cellular3DDelta(Pi, Pc, c, jitter);
      cellularKeepNearest3D(&dist, c1, c2, d.x * d.x + d.y * d.y + d.z * d.z, c);
    }
  }
  return dist;
}
