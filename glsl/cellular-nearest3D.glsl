// webgl-cellular: which cubes of cellular3D's 3x3x3 block hold the nearest and
// second-nearest feature points, and where a given cube's feature point lies. Shared by
// cellular3DCell, cellular3DEdge and cellular3DGrad.
//
// The squared distances come from cellular3D's own row helper, so the F1 and F2 found
// here are cellular3D's, bit for bit, wherever F1 is within the bound of
// cellular-outside.glsl; elsewhere the shell of cubes two away is searched too, so F1 is
// proven exact at every jitter. Cells are offsets from P's cube, in [-2, 2]^3.
#include "cellular3D.glsl"
#include "cellular-point3D.glsl"
#include "cellular-outside.glsl"
#ifndef CELLULAR_NEAREST_3D_GLSL
#define CELLULAR_NEAREST_3D_GLSL

// Folds the squared distance d of cube c's point into the nearest two: dist holds their
// squared distances, c1 the nearest cube and c2 the second.
void cellularKeepNearest(inout vec2 dist, inout vec3 c1, inout vec3 c2, float d, vec3 c) {
  if (d < dist.x) {
    dist = vec2(d, dist.x);
    c2 = c1;
    c1 = c;
  } else if (d < dist.y) {
    dist.y = d;
    c2 = c;
  }
}

void cellularKeepNearest(inout vec2 dist, inout vec3 c1, inout vec3 c2, vec3 row, float j, float k) {
  cellularKeepNearest(dist, c1, c2, row.x, vec3(-1.0, j, k));
  cellularKeepNearest(dist, c1, c2, row.y, vec3(0.0, j, k));
  cellularKeepNearest(dist, c1, c2, row.z, vec3(1.0, j, k));
}

// F1^2 and F2^2 of cellular3D, and in c1, c2 the offsets of the cubes that give them.
vec2 cellular3DNearestCells(vec3 P, float jitter, out vec3 c1, out vec3 c2) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 hxyBelow = cellularPermute(hx + Pi.y - 1.0);
  vec3 hxyLevel = cellularPermute(hx + Pi.y);
  vec3 hxyAbove = cellularPermute(hx + Pi.y + 1.0);
  vec2 dist = vec2(100.0); // above any squared distance in the block (under 12)
  c1 = vec3(0.0);
  c2 = vec3(0.0);
  // The rows in cellular3D's order, z layer by z layer.
  cellularKeepNearest(dist, c1, c2, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, -1.0, jitter), -1.0, -1.0);
  cellularKeepNearest(dist, c1, c2, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, -1.0, jitter), 0.0, -1.0);
  cellularKeepNearest(dist, c1, c2, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, -1.0, jitter), 1.0, -1.0);
  cellularKeepNearest(dist, c1, c2, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 0.0, jitter), -1.0, 0.0);
  cellularKeepNearest(dist, c1, c2, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 0.0, jitter), 0.0, 0.0);
  cellularKeepNearest(dist, c1, c2, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 0.0, jitter), 1.0, 0.0);
  cellularKeepNearest(dist, c1, c2, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 1.0, jitter), -1.0, 1.0);
  cellularKeepNearest(dist, c1, c2, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 1.0, jitter), 0.0, 1.0);
  cellularKeepNearest(dist, c1, c2, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 1.0, jitter), 1.0, 1.0);
  // Where a point of the shell two cubes away could be nearer than F1 (cellular3D misses it,
  // rarely, at jitter near 1), search that shell too, in the same z, y, x order.
  bool ring = sqrt(dist.x) > cellularOutsideBlock(Pc, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(125, ring); n++) {
    vec3 c = cellularBlockCell3D(n, 5) - 2.0;
    if (ring && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 2.0) {
      vec3 d = cellular3DDelta(Pi, Pc, c, jitter);
      cellularKeepNearest(dist, c1, c2, d.x * d.x + d.y * d.y + d.z * d.z, c);
    }
  }
  return dist;
}

#endif
