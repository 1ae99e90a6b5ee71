// webgl-cellular: cellular2DEdge, the exact distance from P to the edge of its Voronoi cell.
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
// Cost: cellular2D's 9 points, then 24 more points and bisectors around a's cell, each
// with its own hash and a normalize: several times cellular2D (the bench measures it).
// Accuracy: the bisector that gives the edge comes from a Voronoi neighbour of a, and the
// 5x5 block around a's cell holds every neighbour: proven for jitter below 0.76, and
// checked over the whole 289x289 period at jitters 0.8 and 1 (test/edge.test.js).
#include "cellular-nearest2D.glsl"
#ifndef CELLULAR_2D_EDGE_GLSL
#define CELLULAR_2D_EDGE_GLSL

float cellular2DEdge(vec2 P, float jitter) {
  vec4 cells;
  cellular2DNearestCells(P, jitter, cells);
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec2 a = cellular2DDelta(Pi, Pf, cells.xy, jitter);
  float edge = 100.0; // above any distance to a bisector in the block
  for (int i = -2; i <= 2; i++) {
    for (int j = -2; j <= 2; j++) {
      if (i == 0 && j == 0) continue;
      vec2 b = cellular2DDelta(Pi, Pf, cells.xy + vec2(float(i), float(j)), jitter);
      // With a and b as P minus each point: dot(midpoint - P, unit vector from a to b).
      edge = min(edge, dot(0.5 * (a + b), normalize(b - a)));
    }
  }
  return edge;
}

float cellular2DEdge(vec2 P) { return cellular2DEdge(P, 1.0); }

#endif
