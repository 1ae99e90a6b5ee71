// webgl-cellular: which cells of cellular2D's 3x3 block hold the nearest and second-nearest
// feature points, and where a given cell's feature point lies. Shared by cellular2DCell,
// cellular2DEdge and cellular2DGrad.
//
// The squared distances come from cellular2D's own column helper, so the F1 and F2 found
// here are cellular2D's, bit for bit. Cells are offsets from P's cell, in [-1, 1]^2 here.
#include "cellular2D.glsl"
#include "cellular-point2D.glsl"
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

// F1^2 and F2^2 of cellular2D, and in cells the offsets of the cells that give them.
vec2 cellular2DNearestCells(vec2 P, float jitter, out vec4 cells) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec2 dist = vec2(100.0); // above any squared distance in the block (under 8)
  cells = vec4(0.0);
  cellularKeepNearest(dist, cells, cellular2DColumn(Pf, Pi.y, hx.x, -1.0, jitter), -1.0);
  cellularKeepNearest(dist, cells, cellular2DColumn(Pf, Pi.y, hx.y, 0.0, jitter), 0.0);
  cellularKeepNearest(dist, cells, cellular2DColumn(Pf, Pi.y, hx.z, 1.0, jitter), 1.0);
  return dist;
}

#endif
