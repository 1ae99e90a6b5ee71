// webgl-cellular: cellular2DCell, cellular2D that also says which cells are nearest.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   cellular2DCellResult cellular2DCell(vec2 P)                 jitter 1.0
//   cellular2DCellResult cellular2DCell(vec2 P, float jitter)   jitter in [0, 1]
//
// Returns a cellular2DCellResult:
//   F        vec2(F1, F2), equal to cellular2D(P, jitter) bit for bit
//   nearest  the nearest feature point, in P's coordinates
//   second   the second-nearest feature point, in P's coordinates
//   value    x: a value in [0, 1) fixed per cell of the nearest point, y: of the second;
//            one of 289 levels, permute(h) / 289 for the cell's hash h (the hash its
//            point's offset also comes from). Colour cells flat, or index per-cell data.
// Cost: cellular2D plus a scan for the two cells by their distances, and two more hashes.
// Precision: the positions are floor(P) + a small offset, rounded once: exact to the
// float32 spacing at |P| (1/128 near 1e5).
#include "cellular-nearest2D.glsl"
#ifndef CELLULAR_2D_CELL_GLSL
#define CELLULAR_2D_CELL_GLSL

struct cellular2DCellResult {
  vec2 F;
  vec2 nearest;
  vec2 second;
  vec2 value;
};

cellular2DCellResult cellular2DCell(vec2 P, float jitter) {
  vec4 cells;
  vec2 dist = cellular2DNearestCells(P, jitter, cells);
  vec2 Pi = cellularMod289(floor(P));
  float h1 = cellular2DHash(Pi, cells.xy);
  float h2 = cellular2DHash(Pi, cells.zw);
  cellular2DCellResult cell;
  cell.F = sqrt(dist);
  cell.nearest = floor(P) + (cells.xy + 0.5 - jitter * cellular2DOffset(h1));
  cell.second = floor(P) + (cells.zw + 0.5 - jitter * cellular2DOffset(h2));
  cell.value = vec2(cellularPermute(h1), cellularPermute(h2)) * (1.0 / 289.0);
  return cell;
}

cellular2DCellResult cellular2DCell(vec2 P) { return cellular2DCell(P, 1.0); }

#endif
