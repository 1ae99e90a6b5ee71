// webgl-cellular: cellular3DCell, cellular3D that also says which cubes are nearest.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   cellular3DCellResult cellular3DCell(vec3 P)                 jitter 1.0
//   cellular3DCellResult cellular3DCell(vec3 P, float jitter)   jitter in [0, 1]
//
// Returns a cellular3DCellResult:
//   F        vec2(F1, F2), F1 proven exact at every jitter: equal to cellular3D(P, jitter)
//           bit for bit, except where F1 exceeds the bound of cellular-outside.glsl (rare:
//           README, Accuracy) and the shell of cubes two away is searched too; there
//           the nearest point can be one that cellular3D misses
//   nearest  the nearest feature point, in P's coordinates
//   second   the second-nearest feature point, in P's coordinates
//   value    x: a value in [0, 1) fixed per cube of the nearest point, y: of the second;
//            one of 289 levels, permute(h) / 289 for the cube's hash h (the hash its
//            point's offset also comes from). Colour cells flat, or index per-cell data.
// Cost: cellular3D plus a scan for the two cubes by their distances, and two more hashes.
// Precision: the positions are floor(P) + a small offset, rounded once: exact to the
// float32 spacing at |P| (1/128 near 1e5).
#include "cellular-nearest3D.glsl"
#ifndef CELLULAR_3D_CELL_GLSL
#define CELLULAR_3D_CELL_GLSL

struct cellular3DCellResult {
  vec2 F;
  vec3 nearest;
  vec3 second;
  vec2 value;
};

cellular3DCellResult cellular3DCell(vec3 P, float jitter) {
  vec3 c1;
  vec3 c2;
  vec2 dist = cellular3DNearestCells(P, jitter, c1, c2);
  vec3 Pi = cellularMod289(floor(P));
  float h1 = cellular3DHash(Pi, c1);
  float h2 = cellular3DHash(Pi, c2);
  cellular3DCellResult cell;
  cell.F = sqrt(dist);
  cell.nearest = floor(P) + (c1 + 0.5 - jitter * cellular3DOffset(h1));
  cell.second = floor(P) + (c2 + 0.5 - jitter * cellular3DOffset(h2));
  cell.value = vec2(cellularPermute(h1), cellularPermute(h2)) * (1.0 / 289.0);
  return cell;
}

cellular3DCellResult cellular3DCell(vec3 P) { return cellular3DCell(P, 1.0); }

#endif
