// webgl-cellular: which cubes of cellular3D's 3x3x3 block hold the nearest and
// second-nearest feature points, and where a given cube's feature point lies. Shared by
// cellular3DCell, cellular3DEdge and cellular3DGrad.
//
// The squared distances and F1, F2 come from cellular3D's own block and network, the cubes
// then found by their distances (cellular-first.glsl), so F1 and F2 are cellular3D's, bit
// for bit, wherever F1 is within the bound of cellular-outside.glsl; elsewhere the shell
// of cubes two away is searched too, so F1 is proven exact at every jitter. Cells are offsets from P's cube, in [-2, 2]^3.
#include "cellular3D.glsl"
#include "cellular-point3D.glsl"
#include "cellular-outside.glsl"
#include "cellular-first.glsl"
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

// The cube offset of index n of cellular3D's block (n = 9 (z + 1) + 3 (y + 1) + x + 1).
vec3 cellular3DBlockCell(float n) {
  float z = floor((n + 0.5) * (1.0 / 9.0));
  float xy = n - 9.0 * z;
  float y = floor((xy + 0.5) * (1.0 / 3.0));
  return vec3(xy - 3.0 * y, y, z) - 1.0;
}

// The index in cellular3D's block of the first cube, in the search's order, whose squared
// distance is d, and of the earliest two (cellular-first.glsl).
float cellular3DFirstCell(vec3 rows[9], float d) {
  float found = 27.0; // none
  for (int r = 8; r >= 0; r--) found = cellularFirstLane(rows[r], d, 3.0 * float(r), found);
  return found;
}

vec2 cellular3DFirstTwoCells(vec3 rows[9], float d) {
  vec2 found = vec2(27.0); // none
  for (int r = 8; r >= 0; r--) found = cellularFirstTwoLanes(rows[r], d, 3.0 * float(r), found);
  return found;
}

// F1^2 and F2^2 of cellular3D from its block's squared distances rows (cellular3DBlock's),
// and in c1, c2 the offsets of the cubes that give them: cellular3D's own network, then the
// cubes found by their distances.
vec2 cellular3DNearestOfBlock(vec3 P, float jitter, vec3 rows[9], out vec3 c1, out vec3 c2) {
  vec2 dist = cellular3DLowestTwo(rows);
  c1 = cellular3DBlockCell(cellular3DFirstCell(rows, dist.x));
  c2 = cellular3DBlockCell(cellularSecondCell(dist, cellular3DFirstTwoCells(rows, dist.y)));
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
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

// The same from P.
vec2 cellular3DNearestCells(vec3 P, float jitter, out vec3 c1, out vec3 c2) {
  vec3 rows[9];
  cellular3DBlock(P, jitter, rows);
  return cellular3DNearestOfBlock(P, jitter, rows, c1, c2);
}

#endif
