// webgl-cellular: cellular3DEdge, the distance from P to the face of its Voronoi cell.
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Two-pass edge
// distance: Inigo Quilez, "Voronoi edges" (2012). Written anew here.
//
//   float cellular3DEdge(vec3 P)                 jitter 1.0
//   float cellular3DEdge(vec3 P, float jitter)   jitter in [0, 1]
//
// Returns the Euclidean distance from P to the nearest point of the border of the cell of
// cellular3D's nearest feature point a: the minimum, over the other points b, of P's
// distance to the bisecting plane of a and b. 0 on the border, below 1.6 (the farthest
// any point is from its nearest feature point).
// Unlike F2 - F1 (a lower bound: edge >= (F2 - F1) / 2), it is a true distance, so a
// threshold on it draws walls of even thickness.
// Proven exact at every P and jitter: the nearest point a is the true one (the search adds the
// shell of cubes two away where a point there could be nearer, cellular-outside.glsl), and
// b's plane is at least (|b - P| - F1) / 2 from P, so a shell of cubes whose points are all
// at least r from P can lower the edge only where F1 + 2 edge > r. The 3x3x3 block around
// P is searched always. The shell 2 cubes away is searched where F1 + 2 edge exceeds the
// bound of cellular-outside.glsl for points outside the block; that bound gives up 1/1024,
// far more than the rounding of F1, edge and a plane distance (below 1e-5 each), so where
// the test fails each of the shell's plane distances is above edge in float32 too, and min
// would have left edge as it was, bit for bit. A point 3 cubes away is at least
// 2.5 - 3/7 jitter from P, so once F1 + 2 edge is below that the 5x5x5 cubes around P
// hold the answer. Otherwise (rare: test/edge.test.js prints how near its points come) the
// shell 3 cubes away is searched too; 4 away (3.07 from P) never counts:
// F1 + 2 edge is at most 2R - F1 (R = 1.60, the farthest P is from its point) and at most
// 3 F1 + 2.21 (the point of a cube beside a's is within 2.21 of a), the lesser <= 2.96.
// Cost: cellular3D's 27 points, then 26 more points and planes, each with its own hash
// and a normalize, 98 more where the shell 2 away can count: the costliest function here.
#include "cellular-nearest3D.glsl"
#ifndef CELLULAR_3D_EDGE_GLSL
#define CELLULAR_3D_EDGE_GLSL

// Lowers edge to P's distance to the bisecting plane of a and the point of cube c, where a
// and the result of cellular3DDelta are P minus each point.
void cellular3DEdgeFold(inout float edge, vec3 a, vec3 Pi, vec3 Pc, vec3 c, float jitter) {
  vec3 b = cellular3DDelta(Pi, Pc, c, jitter);
  edge = min(edge, dot(0.5 * (a + b), normalize(b - a)));
}

float cellular3DEdge(vec3 P, float jitter) {
  vec3 c1;
  vec3 c2;
  float F1 = sqrt(cellular3DNearestCells(P, jitter, c1, c2).x);
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  vec3 a = cellular3DDelta(Pi, Pc, c1, jitter);
  float edge = 100.0; // above any distance to a bisector
  for (int i = -1; i <= 1; i++) {
    for (int j = -1; j <= 1; j++) {
      for (int k = -1; k <= 1; k++) {
        vec3 c = vec3(float(i), float(j), float(k));
        if (c != c1) cellular3DEdgeFold(edge, a, Pi, Pc, c, jitter);
      }
    }
  }
  // The shells 2 and 3 cubes away, each only where it can count (see the header). A run-time
  // trip count (CELLULAR_RING) skips a loop where no pixel of a group needs it; min is
  // exact, so the order of the folds is free.
  bool shell2 = F1 + 2.0 * edge > cellularOutsideBlock(Pc, 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(125, shell2); n++) {
    vec3 c = cellularBlockCell3D(n, 5) - 2.0;
    if (shell2 && max(abs(c.x), max(abs(c.y), abs(c.z))) == 2.0) cellular3DEdgeFold(edge, a, Pi, Pc, c, jitter);
  }
  bool shell3 = F1 + 2.0 * edge > 2.5 - (3.0 / 7.0) * jitter;
  for (int n = 0; n < CELLULAR_RING(343, shell3); n++) {
    vec3 c = cellularBlockCell3D(n, 7) - 3.0;
    if (shell3 && max(abs(c.x), max(abs(c.y), abs(c.z))) == 3.0) cellular3DEdgeFold(edge, a, Pi, Pc, c, jitter);
  }
  // Each bisector distance is >= 0 for the true nearest point; this takes off rounding's -1e-8 on a border.
  return max(edge, 0.0);
}

float cellular3DEdge(vec3 P) { return cellular3DEdge(P, 1.0); }

#endif
