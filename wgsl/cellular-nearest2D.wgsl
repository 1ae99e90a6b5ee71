// webgl-cellular: which cells of cellular2D's 3x3 block hold the nearest and second-nearest
// feature points (WGSL). Shared by cellular2DCell, cellular2DEdge and cellular2DGrad; the
// twin of glsl/cellular-nearest2D.glsl. The squared distances and F1, F2 come from
// cellular2D's own block and network, so they are cellular2D's, bit for bit; the cells are
// then found by their distances (cellular-first.wgsl).
#include "cellular2D.wgsl"
#include "cellular-point2D.wgsl"
#include "cellular-first.wgsl"

// Folds the squared distance d of cell c's point into the nearest two: dist holds their
// squared distances, cells.xy the nearest cell and cells.zw the second.
fn cellularKeepNearest(dist: ptr<function, vec2f>, cells: ptr<function, vec4f>, d: f32, c: vec2f) {
  if (d < (*dist).x) {
    *dist = vec2f(d, (*dist).x);
    *cells = vec4f(c, (*cells).xy);
  } else if (d < (*dist).y) {
    (*dist).y = d;
    *cells = vec4f((*cells).xy, c);
  }
}

fn cellularKeepNearestColumn(dist: ptr<function, vec2f>, cells: ptr<function, vec4f>, column: vec3f, i: f32) {
  cellularKeepNearest(dist, cells, column.x, vec2f(i, -1.0));
  cellularKeepNearest(dist, cells, column.y, vec2f(i, 0.0));
  cellularKeepNearest(dist, cells, column.z, vec2f(i, 1.0));
}

// The cell offset of index n of cellular2D's block (n = 3 (x + 1) + y + 1).
fn cellular2DBlockCell(n: f32) -> vec2f {
  let x = floor((n + 0.5) * (1.0 / 3.0));
  return vec2f(x, n - 3.0 * x) - 1.0;
}

// F1^2 and F2^2 of cellular2D, and in cells the offsets of the cells that give them:
// cellular2D's own network, then the cells found by their distances.
fn cellular2DNearestCells(P: vec2f, jitter: f32, cells: ptr<function, vec4f>) -> vec2f {
  var left: vec3f;
  var middle: vec3f;
  var right: vec3f;
  cellular2DBlock(P, jitter, &left, &middle, &right);
  let dist = cellular2DLowestTwo(left, middle, right);
  let first = cellularFirstLane(left, dist.x, 0.0, cellularFirstLane(middle, dist.x, 3.0, cellularFirstLane(right, dist.x, 6.0, 9.0)));
  let atSecond = cellularFirstTwoLanes(left, dist.y, 0.0, cellularFirstTwoLanes(middle, dist.y, 3.0, cellularFirstTwoLanes(right, dist.y, 6.0, vec2f(9.0))));
  *cells = vec4f(cellular2DBlockCell(first), cellular2DBlockCell(cellularSecondCell(dist, atSecond)));
  return dist;
}
