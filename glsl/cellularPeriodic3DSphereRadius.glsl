// webgl-cellular: cellularPeriodic3DSphereRadius, cellular3DSphereRadius that tiles and takes a seed (Euclidean only).
// Feature points: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. The output:
// Blender's Voronoi Texture node. Written anew here.
//
//   float cellularPeriodic3DSphereRadius(vec3 P, vec3 period)
//   float cellularPeriodic3DSphereRadius(vec3 P, vec3 period, float seed, float jitter)
//
// period, seed and jitter as in cellularPeriodic3D: its points, its search, its shell.
// Metric: Euclidean only, as Blender's N-Sphere Radius: the proof bounds Euclidean distances,
// so this file refuses another CELLULAR_METRIC at compile time and the helpers refuse the
// option with a CellularError.
//
// Returns half the distance from P's nearest feature point a to the feature point nearest a,
// as cellular3DSphereRadius does for its points; it tiles with the period.
// Exact at every P and jitter, by cellular3DSphereRadius's argument: a is the true nearest
// point (cellularPeriodic3D's shell proves F1), and the argument about a's neighbour depends
// only on where points can lie about their cubes' centres, not on the hash.
// Cost: cellularPeriodic3D's search, then 26 more points, and 98 more where the bound asks.
#include "cellularPeriodic3DCell.glsl"
#ifndef CELLULAR_PERIODIC_3D_SPHERE_RADIUS_GLSL
#define CELLULAR_PERIODIC_3D_SPHERE_RADIUS_GLSL
#if CELLULAR_METRIC != CELLULAR_EUCLIDEAN
#error cellularPeriodic3DSphereRadius holds for the Euclidean metric only: leave CELLULAR_METRIC undefined or CELLULAR_EUCLIDEAN
#endif

// P minus the feature point of the cube at offset c, with the tiled, seeded hash.
vec3 cellularPeriodic3DDelta(vec3 Pi, vec3 Pc, vec3 c, vec3 period, float seed, float jitter) {
  return Pc - c + jitter * cellular3DOffset(cellularPeriodic3DHash(Pi, c, period, seed));
}

float cellularPeriodic3DSphereRadius(vec3 P, vec3 period, float seed, float jitter) {
  vec3 A;
  vec3 second;
  cellularPeriodic3DNearestCells(P, period, seed, jitter, A, second);
  vec3 Pi = floor(P);
  vec3 Pc = fract(P) - 0.5;
  vec3 a = cellularPeriodic3DDelta(Pi, Pc, A, period, seed, jitter);
  float d2 = 100.0; // above any squared distance to the neighbour
  for (int n = 0; n < 27; n++) {
    vec3 c = cellularBlockCell3D(n, 3) - 1.0;
    vec3 v = cellularPeriodic3DDelta(Pi, Pc, A + c, period, seed, jitter) - a;
    if (c != vec3(0.0)) d2 = min(d2, dot(v, v));
  }
  bool ring = sqrt(d2) > cellularOutsideBlock(jitter * cellular3DOffset(cellularPeriodic3DHash(Pi, A, period, seed)), 0.0, jitter);
  for (int n = 0; n < CELLULAR_RING(125, ring); n++) {
    vec3 c = cellularBlockCell3D(n, 5) - 2.0;
    vec3 v = cellularPeriodic3DDelta(Pi, Pc, A + c, period, seed, jitter) - a;
    if (ring && max(max(abs(c.x), abs(c.y)), abs(c.z)) == 2.0) d2 = min(d2, dot(v, v));
  }
  return 0.5 * sqrt(d2);
}

float cellularPeriodic3DSphereRadius(vec3 P, vec3 period) { return cellularPeriodic3DSphereRadius(P, period, 0.0, 1.0); }

#endif
