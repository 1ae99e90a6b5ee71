// webgl-cellular: which cells of cellular2D's 3x3 block hold the nearest and second-nearest
// feature points, and where a given cell's feature point lies. Shared by cellular2DCell,
// cellular2DEdge and cellular2DGrad.
//
// The squared distances and F1, F2 come from cellular2D's own block and network, so they
// are cellular2D's, bit for bit; the cells are then found by their distances
// (cellular-first.glsl). Cells are offsets from P's cell, in [-1, 1]^2 here.
#include "cellular2D.glsl"
#include "cellular-point2D.glsl"
#include "cellular-first.glsl"
#ifndef CELLULAR_NEAREST_2D_GLSL
#define CELLULAR_NEAREST_2D_GLSL

// Folds the squared distance d of cell c's point into the nearest two: dist holds their
// squared distances, cells.xy the nearest cell and cells.zw the second.
void cellularKeepNearest(inout vec2 dist, inout vec4 cells, float d, vec2 c) {
  if (d < dist.x) {
    dist = vec2(d, dist.x);
    cells = vec4(c, cells.xy);
  } else if (d < dist.y) {
    dist.y = d;
    cells.zw = c;
  }
}

void cellularKeepNearest(inout vec2 dist, inout vec4 cells, vec3 column, float i) {
  cellularKeepNearest(dist, cells, column.x, vec2(i, -1.0));
  cellularKeepNearest(dist, cells, column.y, vec2(i, 0.0));
  cellularKeepNearest(dist, cells, column.z, vec2(i, 1.0));
}

// The cell offset of index n of cellular2D's block (n = 3 (x + 1) + y + 1).
vec2 cellular2DBlockCell(float n) {
  float x = floor((n + 0.5) * (1.0 / 3.0));
  return vec2(x, n - 3.0 * x) - 1.0;
}

// The index (3 (x + 1) + y + 1) of the first cell of the block, in the search's order, whose
// squared distance is d.
float cellular2DFirstOfBlock(vec3 left, vec3 middle, vec3 right, float d) {
  return cellularFirstLane(left, d, 0.0, cellularFirstLane(middle, d, 3.0, cellularFirstLane(right, d, 6.0, 9.0)));
}

// F1^2 and F2^2 of the block's squared distances left, middle, right (cellular2DBlock's),
// and in cells the offsets of the cells that give them: cellular2D's own network, then the
// cells found by their distances (cellular-first.glsl).
vec2 cellular2DNearestOfBlock(vec3 left, vec3 middle, vec3 right, out vec4 cells) {
  vec2 dist = cellular2DLowestTwo(left, middle, right);
  float first = cellular2DFirstOfBlock(left, middle, right, dist.x);
  vec2 atSecond = cellularFirstTwoLanes(left, dist.y, 0.0, cellularFirstTwoLanes(middle, dist.y, 3.0, cellularFirstTwoLanes(right, dist.y, 6.0, vec2(9.0))));
  float second = cellularSecondCell(dist, atSecond);
  cells = vec4(cellular2DBlockCell(first), cellular2DBlockCell(second));
  return dist;
}

// F1^2 and F2^2 of cellular2D, and in cells the offsets of the cells that give them.
vec2 cellular2DNearestCells(vec2 P, float jitter, out vec4 cells) {
  vec3 left;
  vec3 middle;
  vec3 right;
  cellular2DBlock(P, jitter, left, middle, right);
  return cellular2DNearestOfBlock(left, middle, right, cells);
}

#endif
