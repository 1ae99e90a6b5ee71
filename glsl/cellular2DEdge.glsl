// webgl-cellular: cellular2DEdge, the distance from P to the edge of its Voronoi cell.
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Two-pass edge
// distance: Inigo Quilez, "Voronoi edges" (2012). Written anew here.
//
//   float cellular2DEdge(vec2 P)                 jitter 1.0
//   float cellular2DEdge(vec2 P, float jitter)   jitter in [0, 1]
//
// Returns the Euclidean distance from P to the nearest point of the border of the cell of
// cellular2D's nearest feature point a: the minimum, over the other points b, of P's
// distance to the perpendicular bisector of a and b. 0 on the border, and below
// 13 sqrt(2) / 14 = 1.31 (the farthest any point is from its nearest feature point).
// Unlike F2 - F1 (a lower bound: edge >= (F2 - F1) / 2), it is a true distance, so a
// threshold on it draws borders of even width.
// Exact at every P and jitter: cellular2D's nearest point is the true one (an exhaustive
// walk proves it; see its Accuracy line), and b's bisector is at least (|b - P| - F1) / 2
// from P, so cells whose points are all at least r from P can lower the edge only where
// F1 + 2 edge > r. The 3x3 block around P is searched always, from the first pass's own
// deltas. The ring 2 cells away is searched side by side (4 cells a side, one corner each),
// nearest side first, as far as the last side whose bound F1 + 2 edge exceeds: a side's
// points are all at least its bound of cellular-outside.glsl (cellularOutsideBelow/Above,
// along its axis alone) from P. That bound gives up 1/1024, far more than the rounding of
// F1, edge and a bisector distance (below 1e-5 each), so where the test fails each of the
// side's bisector distances is above edge in float32 too, and min would have left edge as
// it was, bit for bit; edge is tested after the block and only falls after, so this holds
// for the final edge. A point 3 cells away is at least 2.5 - 3/7 jitter from P, so once
// F1 + 2 edge is below that the 5x5 cells around P hold the answer. Otherwise (rare:
// test/edge.test.js prints how near its points come) the ring 3 cells away is searched
// too; 4 away (3.07 from P) never counts, as F1 + 2 edge <= 2R - F1 < 2.63 with R = 1.31
// the farthest P is from its point. That test is made after the 3x3 block, where the CPU
// reference makes it after the 5x5 (either edge is at least the final one): this searches
// the ring 3 away wherever the CPU does, and where it alone does, each of that ring's
// bisector distances is at least the CPU's edge less rounding, so the two agree to rounding.
// Cost: cellular2D's 9 points and 8 bisectors from them, each with a normalize; then one
// pass of a loop's body (a SIMD renderer runs it once even where no pixel of a group enters
// it), and 4 more points and bisectors a side of the ring 2 away where a side can count.
#include "cellular-nearest2D.glsl"
#include "cellular-outside.glsl"
#ifndef CELLULAR_2D_EDGE_GLSL
#define CELLULAR_2D_EDGE_GLSL

// P's distance to the bisector of a and b, each P minus its point: dot(midpoint - P, unit
// vector a to b).
float cellular2DBisector(vec2 a, vec2 b) {
  return dot(0.5 * (a + b), normalize(b - a));
}

// Lowers edge to P's distance to the bisector of a and the point of cell c.
void cellular2DEdgeFold(inout float edge, vec2 a, vec2 Pi, vec2 Pf, vec2 c, float jitter) {
  edge = min(edge, cellular2DBisector(a, cellular2DDelta(Pi, Pf, c, jitter)));
}

// The cell at t (0 to 2 r - 1) along side "side" of the ring r cells around P's cell: side
// 0 runs x up along y = -r from x = -r, 1 y up along x = r, 2 x down along y = r, 3 y down
// along x = -r; each holds one corner, and the four hold the ring once.
vec2 cellular2DRingCell(float side, float t, float r) {
  float u = t - r;
  vec2 c = vec2(u, -r);
  c = side == 1.0 ? vec2(r, u) : c;
  c = side == 2.0 ? vec2(-u, r) : c;
  return side == 3.0 ? vec2(-r, -u) : c;
}

// The sides of the ring 2 cells around P's cell, nearest P first (order), and how many of
// its cells, side by side in that order, hold every side whose points can count (4 a side).
// A side's points are at least its bound from P along its axis; the nearer face of each
// axis comes first, the axis P leans farther along before the other.
int cellular2DRing2Sides(vec2 Pc, float reach, float jitter, out vec4 order) {
  vec2 below = cellularOutsideBelow(Pc, jitter);
  vec2 above = cellularOutsideAbove(Pc, jitter);
  vec2 nearSide = vec2(Pc.x > 0.0 ? 1.0 : 3.0, Pc.y > 0.0 ? 2.0 : 0.0);
  vec2 nearBound = min(below, above);
  vec2 farBound = max(below, above);
  bool xFirst = nearBound.x <= nearBound.y;
  order = xFirst ? vec4(nearSide.x, nearSide.y, 2.0 - nearSide.y, 4.0 - nearSide.x)
                 : vec4(nearSide.y, nearSide.x, 4.0 - nearSide.x, 2.0 - nearSide.y);
  vec4 bound = xFirst ? vec4(nearBound.x, nearBound.y, farBound.y, farBound.x)
                      : vec4(nearBound.y, nearBound.x, farBound.x, farBound.y);
  // Up to the last side needed, so every needed side is in, sorted or not.
  return reach > bound.w ? 16 : reach > bound.z ? 12 : reach > bound.y ? 8 : reach > bound.x ? 4 : 0;
}

float cellular2DEdge(vec2 P, float jitter) {
  vec3 dx[3];
  vec3 dy[3];
  cellular2DBlockDeltas(P, jitter, dx, dy);
  vec3 left;
  vec3 middle;
  vec3 right;
  cellular2DBlockDistances(dx, dy, left, middle, right);
  float F1Squared = cellular2DLowestTwo(left, middle, right).x;
  float F1 = sqrt(F1Squared);
  // The nearest point a is the block's first at F1 (cellular-first.glsl), as in
  // cellular2DNearestCells. The block's deltas are cellular2DDelta's operations, so the
  // same values; a's own cell (0 / 0 there) is passed over.
  float first = cellular2DFirstOfBlock(left, middle, right, F1Squared);
  vec2 a = vec2(0.0);
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) a = float(3 * i + j) == first ? vec2(dx[i][j], dy[i][j]) : a;
  }
  float edge = 100.0; // above any distance to a bisector
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) {
      float d = cellular2DBisector(a, vec2(dx[i][j], dy[i][j]));
      edge = float(3 * i + j) == first ? edge : min(edge, d);
    }
  }
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  // The rings 2 and 3 cells away, each only where it can count (see the header), in one
  // loop: on a SIMD renderer a loop costs one masked pass of its body even where no pixel of
  // a group enters it. Its run-time trip count takes the ring 2 away side by side, nearest
  // first, as far as the last side that can count, and all of it and the ring 3 away
  // (24 cells more) where that can count.
  vec4 order;
  int count = cellular2DRing2Sides(Pf - 0.5, F1 + 2.0 * edge, jitter, order);
  bool ring3 = F1 + 2.0 * edge > 2.5 - (3.0 / 7.0) * jitter;
  count = ring3 ? 40 : count;
  for (int n = 0; n < CELLULAR_TRIPS(40, count); n++) {
    float m = float(n);
    float k = floor(m * 0.25);
    float side = k == 0.0 ? order.x : k == 1.0 ? order.y : k == 2.0 ? order.z : order.w;
    float k3 = floor((m - 15.5) * (1.0 / 6.0)); // ring 3's side, 6 cells to a side
    vec2 c = m < 16.0 ? cellular2DRingCell(side, m - 4.0 * k, 2.0) : cellular2DRingCell(k3, m - 16.0 - 6.0 * k3, 3.0);
    if (n < count) cellular2DEdgeFold(edge, a, Pi, Pf, c, jitter);
  }
  // Each bisector distance is >= 0 for the true nearest point; this takes off rounding's -1e-8 on a border.
  return max(edge, 0.0);
}

float cellular2DEdge(vec2 P) { return cellular2DEdge(P, 1.0); }

#endif
