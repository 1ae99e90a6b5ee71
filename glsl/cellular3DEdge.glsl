// webgl-cellular: cellular3DEdge, the exact distance from P to the face of its Voronoi cell.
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
// Cost: cellular3D's 27 points, then 124 more points and bisectors around a's cube, each
// with its own hash and a normalize: by far the costliest function here.
// Accuracy: the plane that gives the edge comes from a Voronoi neighbour of a. Every such
// neighbour seen lies within 2 cubes of a's cube in each axis, so the 5x5x5 block holds
// it; this is sampled (random points against a 7x7x7 brute force), not proven.
#include "cellular-nearest3D.glsl"
#ifndef CELLULAR_3D_EDGE_GLSL
#define CELLULAR_3D_EDGE_GLSL

float cellular3DEdge(vec3 P, float jitter) {
  vec3 c1;
  vec3 c2;
  cellular3DNearestCells(P, jitter, c1, c2);
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  vec3 a = cellular3DDelta(Pi, Pc, c1, jitter);
  float edge = 100.0; // above any distance to a bisector in the block
  for (int i = -2; i <= 2; i++) {
    for (int j = -2; j <= 2; j++) {
      for (int k = -2; k <= 2; k++) {
        if (i == 0 && j == 0 && k == 0) continue;
        vec3 b = cellular3DDelta(Pi, Pc, c1 + vec3(float(i), float(j), float(k)), jitter);
        // With a and b as P minus each point: dot(midpoint - P, unit vector from a to b).
        edge = min(edge, dot(0.5 * (a + b), normalize(b - a)));
      }
    }
  }
  return edge;
}

float cellular3DEdge(vec3 P) { return cellular3DEdge(P, 1.0); }

#endif
