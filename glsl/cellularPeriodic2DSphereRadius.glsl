// webgl-cellular: cellularPeriodic2DSphereRadius, cellular2DSphereRadius that tiles and takes a seed (Euclidean only).
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. The output:
// Blender's Voronoi Texture node. Written anew here.
//
//   float cellularPeriodic2DSphereRadius(vec2 P, vec2 period)
//   float cellularPeriodic2DSphereRadius(vec2 P, vec2 period, float seed, float jitter)
//
// period, seed and jitter as in cellularPeriodic2D: its points, its search, its ring.
// Metric: Euclidean only, as Blender's N-Sphere Radius: the proof below bounds Euclidean
// distances, so this file refuses another CELLULAR_METRIC at compile time and the helpers
// refuse the option with a CellularError.
//
// Returns half the distance from P's nearest feature point a to the feature point nearest a,
// as cellular2DSphereRadius does for its points; it tiles with the period.
// Exact at every P and jitter, by cellular2DSphereRadius's argument: a is the true nearest
// point (cellularPeriodic2D's ring proves F1), and the argument about a's neighbour depends
// only on where points can lie about their cells' centres, not on the hash, so it holds for
// the tiled, seeded hash too (3x3 cells around a's cell, the ring two away where the bound asks).
// Cost: cellularPeriodic2D's search, then 8 more points, and 16 more where the bound asks.
#include "cellularPeriodic2DCell.glsl"
#ifndef CELLULAR_PERIODIC_2D_SPHERE_RADIUS_GLSL
#define CELLULAR_PERIODIC_2D_SPHERE_RADIUS_GLSL
#if CELLULAR_METRIC != CELLULAR_EUCLIDEAN
#error cellularPeriodic2DSphereRadius holds for the Euclidean metric only: leave CELLULAR_METRIC undefined or CELLULAR_EUCLIDEAN
#endif

// P minus the feature point of the cell at offset c, with the tiled, seeded hash.
vec2 cellularPeriodic2DDelta(vec2 Pi, vec2 Pf, vec2 c, vec2 period, float seed, float jitter) {
  return Pf - (c + 0.5) + jitter * cellular2DOffset(cellularPeriodic2DHash(Pi, c, period, seed));
}

float cellularPeriodic2DSphereRadius(vec2 P, vec2 period, float seed, float jitter) {
  vec4 cells;
  cellularPeriodic2DNearestCells(P, period, seed, jitter, cells);
  vec2 Pi = floor(P);
  vec2 Pf = fract(P);
  vec2 A = cells.xy;
  vec2 a = cellularPeriodic2DDelta(Pi, Pf, A, period, seed, jitter);
  float d2 = 100.0; // above any squared distance to the neighbour
  for (int n = 0; n < 9; n++) {
    vec2 c = cellularBlockCell2D(n, 3) - 1.0;
    vec2 v = cellularPeriodic2DDelta(Pi, Pf, A + c, period, seed, jitter) - a;
    if (c != vec2(0.0)) d2 = min(d2, dot(v, v));
  }
  // a, relative to its cell's centre, is where the bound's "P" sits.
  bool ring = sqrt(d2) > cellularOutsideBlock(jitter * cellular2DOffset(cellularPeriodic2DHash(Pi, A, period, seed)), 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(25, ring); n++) {
    vec2 c = cellularBlockCell2D(n, 5) - 2.0;
    vec2 v = cellularPeriodic2DDelta(Pi, Pf, A + c, period, seed, jitter) - a;
    if (ring && max(abs(c.x), abs(c.y)) == 2.0) d2 = min(d2, dot(v, v));
  }
  return 0.5 * sqrt(d2);
}

float cellularPeriodic2DSphereRadius(vec2 P, vec2 period) { return cellularPeriodic2DSphereRadius(P, period, 0.0, 1.0); }

#endif
