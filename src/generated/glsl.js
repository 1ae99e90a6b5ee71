// Generated from glsl/ by `npm run build:glsl`. Do not edit: edit glsl/ and rebuild.

/** @type {string} GLSL source of `cellular2D`, self-contained (helpers included, include-guarded). */
export const cellular2D = /* glsl */ `// webgl-cellular: cellular2D, 2D cellular (Worley) noise over a 3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular2D(vec2 P)                 jitter 1.0
//   vec2 cellular2D(vec2 P, float jitter)   jitter in [0, 1]: 0 is a square grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cell. F1 lies in [0, 1.32): the point of P's own cell is never
// farther. F2 rarely exceeds 1.4.
// Cost: 9 feature points; about half the speed of cellular2x2, three times cellular3D.
// Accuracy: F1 is exact (no feature point outside the 3x3 block can be nearer).
// F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2D_GLSL
#define CELLULAR_2D_GLSL

// Squared distances from Pf to the feature points of the column of cells at x offset i
// (i in -1, 0, 1; the lanes are the y offsets -1, 0, 1). hx is the column's x hash.
vec3 cellular2DColumn(vec2 Pf, float Piy, float hx, float i, float jitter) {
  vec3 h = cellularPermute(hx + Piy + vec3(-1.0, 0.0, 1.0));
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 dx = Pf.x - (i + 0.5) + jitter * ox;
  vec3 dy = Pf.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  return dx * dx + dy * dy;
}

vec2 cellular2D(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 left = cellular2DColumn(Pf, Pi.y, hx.x, -1.0, jitter);
  vec3 middle = cellular2DColumn(Pf, Pi.y, hx.y, 0.0, jitter);
  vec3 right = cellular2DColumn(Pf, Pi.y, hx.z, 1.0, jitter);
  vec3 lo = min(left, middle);
  vec3 hi = max(left, middle);
  cellularKeepTwo(lo, hi, right);
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular2D(vec2 P) { return cellular2D(P, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellular2DBruteForce`, self-contained (helpers included, include-guarded). */
export const cellular2DBruteForce = /* glsl */ `// webgl-cellular: cellular2DBruteForce, the true F1 and F2 of cellular2D's feature points.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT; the brute-force
// search is ours. Written anew here.
//
//   vec2 cellular2DBruteForce(vec2 P)                 jitter 1.0
//   vec2 cellular2DBruteForce(vec2 P, float jitter)   jitter in [0, 1]
//
// Returns vec2(F1, F2) over the same feature points as cellular2D, searching the 5x5
// cells around P: a reference for cellular2D's rare F2 misses, and the cost of exactness.
// Why 5x5 is enough: F2 is at most about 1.71 (P's own point and one neighbour's), and
// every point three cells away is more than 2.07 away. The search is plain on purpose.
// Cost: 25 feature points, unvectorised; several times slower than cellular2D.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
#ifndef CELLULAR_2D_BRUTE_FORCE_GLSL
#define CELLULAR_2D_BRUTE_FORCE_GLSL

vec2 cellular2DBruteForce(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  float f1 = 1e9;
  float f2 = 1e9;
  for (int i = -2; i <= 2; i++) {
    float x = float(i);
    float hx = cellularPermute(Pi.x + x);
    for (int j = -2; j <= 2; j++) {
      float y = float(j);
      float h = cellularPermute(hx + Pi.y + y);
      float ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
      float oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
      float dx = Pf.x - (x + 0.5) + jitter * ox;
      float dy = Pf.y - (y + 0.5) + jitter * oy;
      float d = dx * dx + dy * dy;
      f2 = min(f2, max(f1, d));
      f1 = min(f1, d);
    }
  }
  return sqrt(vec2(f1, f2));
}

vec2 cellular2DBruteForce(vec2 P) { return cellular2DBruteForce(P, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellular2DCell`, self-contained (helpers included, include-guarded). */
export const cellular2DCell = /* glsl */ `// webgl-cellular: cellular2DCell, cellular2D that also says which cells are nearest.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   cellularCell2D cellular2DCell(vec2 P)                 jitter 1.0
//   cellularCell2D cellular2DCell(vec2 P, float jitter)   jitter in [0, 1]
//
// Returns a cellularCell2D:
//   F        vec2(F1, F2), equal to cellular2D(P, jitter) bit for bit
//   nearest  the nearest feature point, in P's coordinates
//   second   the second-nearest feature point, in P's coordinates
//   value    x: a value in [0, 1) fixed per cell of the nearest point, y: of the second;
//            one of 289 levels, permute(h) / 289 for the cell's hash h (the hash its
//            point's offset also comes from). Colour cells flat, or index per-cell data.
// Cost: cellular2D plus a scalar pass that keeps two cell indices, and two more hashes.
// Precision: the positions are floor(P) + a small offset, rounded once: exact to the
// float32 spacing at |P| (1/128 near 1e5).
// webgl-cellular: which cells of cellular2D's 3x3 block hold the nearest and second-nearest
// feature points, and where a given cell's feature point lies. Shared by cellular2DCell,
// cellular2DEdge and cellular2DGrad.
//
// The squared distances come from cellular2D's own column helper, so the F1 and F2 found
// here are cellular2D's, bit for bit. Cells are offsets from P's cell, in [-1, 1]^2 here.
// webgl-cellular: cellular2D, 2D cellular (Worley) noise over a 3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular2D(vec2 P)                 jitter 1.0
//   vec2 cellular2D(vec2 P, float jitter)   jitter in [0, 1]: 0 is a square grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cell. F1 lies in [0, 1.32): the point of P's own cell is never
// farther. F2 rarely exceeds 1.4.
// Cost: 9 feature points; about half the speed of cellular2x2, three times cellular3D.
// Accuracy: F1 is exact (no feature point outside the 3x3 block can be nearer).
// F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2D_GLSL
#define CELLULAR_2D_GLSL

// Squared distances from Pf to the feature points of the column of cells at x offset i
// (i in -1, 0, 1; the lanes are the y offsets -1, 0, 1). hx is the column's x hash.
vec3 cellular2DColumn(vec2 Pf, float Piy, float hx, float i, float jitter) {
  vec3 h = cellularPermute(hx + Piy + vec3(-1.0, 0.0, 1.0));
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 dx = Pf.x - (i + 0.5) + jitter * ox;
  vec3 dy = Pf.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  return dx * dx + dy * dy;
}

vec2 cellular2D(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 left = cellular2DColumn(Pf, Pi.y, hx.x, -1.0, jitter);
  vec3 middle = cellular2DColumn(Pf, Pi.y, hx.y, 0.0, jitter);
  vec3 right = cellular2DColumn(Pf, Pi.y, hx.z, 1.0, jitter);
  vec3 lo = min(left, middle);
  vec3 hi = max(left, middle);
  cellularKeepTwo(lo, hi, right);
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular2D(vec2 P) { return cellular2D(P, 1.0); }

#endif
#ifndef CELLULAR_NEAREST_2D_GLSL
#define CELLULAR_NEAREST_2D_GLSL

// The hash cellular2D gives the cell at offset c from the cell Pi = mod289(floor(P)).
float cellular2DHash(vec2 Pi, vec2 c) {
  return cellularPermute(cellularPermute(Pi.x + c.x) + Pi.y + c.y);
}

// The feature point's offset from its cell centre, before jitter, for the hash h.
vec2 cellular2DOffset(float h) {
  return vec2(fract(h * (1.0 / 7.0)) - (3.0 / 7.0),
              cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0));
}

// P minus the feature point of the cell at offset c, with the operations of cellular2D.
vec2 cellular2DDelta(vec2 Pi, vec2 Pf, vec2 c, float jitter) {
  return Pf - (c + 0.5) + jitter * cellular2DOffset(cellular2DHash(Pi, c));
}

// Folds the squared distance d of cell c's point into the nearest two: dist holds their
// squared distances, cells.xy the nearest cell and cells.zw the second.
void cellularKeepNearest(inout vec2 dist, inout vec4 cells, float d, vec2 c) {
  if (d < dist.x) {
    dist = vec2(d, dist.x);
    cells = vec4(c, cells.xy);
  } else if (d < dist.y) {
    dist.y = d;
    cells.zw = c;
  }
}

void cellularKeepNearest(inout vec2 dist, inout vec4 cells, vec3 column, float i) {
  cellularKeepNearest(dist, cells, column.x, vec2(i, -1.0));
  cellularKeepNearest(dist, cells, column.y, vec2(i, 0.0));
  cellularKeepNearest(dist, cells, column.z, vec2(i, 1.0));
}

// F1^2 and F2^2 of cellular2D, and in cells the offsets of the cells that give them.
vec2 cellular2DNearestCells(vec2 P, float jitter, out vec4 cells) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec2 dist = vec2(100.0); // above any squared distance in the block (under 8)
  cells = vec4(0.0);
  cellularKeepNearest(dist, cells, cellular2DColumn(Pf, Pi.y, hx.x, -1.0, jitter), -1.0);
  cellularKeepNearest(dist, cells, cellular2DColumn(Pf, Pi.y, hx.y, 0.0, jitter), 0.0);
  cellularKeepNearest(dist, cells, cellular2DColumn(Pf, Pi.y, hx.z, 1.0, jitter), 1.0);
  return dist;
}

#endif
#ifndef CELLULAR_2D_CELL_GLSL
#define CELLULAR_2D_CELL_GLSL

struct cellularCell2D {
  vec2 F;
  vec2 nearest;
  vec2 second;
  vec2 value;
};

cellularCell2D cellular2DCell(vec2 P, float jitter) {
  vec4 cells;
  vec2 dist = cellular2DNearestCells(P, jitter, cells);
  vec2 Pi = cellularMod289(floor(P));
  float h1 = cellular2DHash(Pi, cells.xy);
  float h2 = cellular2DHash(Pi, cells.zw);
  cellularCell2D cell;
  cell.F = sqrt(dist);
  cell.nearest = floor(P) + (cells.xy + 0.5 - jitter * cellular2DOffset(h1));
  cell.second = floor(P) + (cells.zw + 0.5 - jitter * cellular2DOffset(h2));
  cell.value = vec2(cellularPermute(h1), cellularPermute(h2)) * (1.0 / 289.0);
  return cell;
}

cellularCell2D cellular2DCell(vec2 P) { return cellular2DCell(P, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellular2DEdge`, self-contained (helpers included, include-guarded). */
export const cellular2DEdge = /* glsl */ `// webgl-cellular: cellular2DEdge, the exact distance from P to the edge of its Voronoi cell.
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
// Exact for every P: b's bisector is at least (|b - P| - F1) / 2 from P, and a point 3
// cells away is at least 2.5 - 3/7 jitter from P, so once F1 + 2 edge is below that the
// 5x5 cells around P hold the answer. Otherwise (rare: test/edge.test.js prints how near
// its points come) the ring 3 cells away is searched too; 4 away (3.07 from P) never
// counts, as F1 + 2 edge <= 2R - F1 < 2.63 with R = 1.31 the farthest P is from its point.
// Cost: cellular2D's 9 points, then 24 more points and bisectors, each with its own hash
// and a normalize: several times cellular2D.
// webgl-cellular: which cells of cellular2D's 3x3 block hold the nearest and second-nearest
// feature points, and where a given cell's feature point lies. Shared by cellular2DCell,
// cellular2DEdge and cellular2DGrad.
//
// The squared distances come from cellular2D's own column helper, so the F1 and F2 found
// here are cellular2D's, bit for bit. Cells are offsets from P's cell, in [-1, 1]^2 here.
// webgl-cellular: cellular2D, 2D cellular (Worley) noise over a 3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular2D(vec2 P)                 jitter 1.0
//   vec2 cellular2D(vec2 P, float jitter)   jitter in [0, 1]: 0 is a square grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cell. F1 lies in [0, 1.32): the point of P's own cell is never
// farther. F2 rarely exceeds 1.4.
// Cost: 9 feature points; about half the speed of cellular2x2, three times cellular3D.
// Accuracy: F1 is exact (no feature point outside the 3x3 block can be nearer).
// F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2D_GLSL
#define CELLULAR_2D_GLSL

// Squared distances from Pf to the feature points of the column of cells at x offset i
// (i in -1, 0, 1; the lanes are the y offsets -1, 0, 1). hx is the column's x hash.
vec3 cellular2DColumn(vec2 Pf, float Piy, float hx, float i, float jitter) {
  vec3 h = cellularPermute(hx + Piy + vec3(-1.0, 0.0, 1.0));
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 dx = Pf.x - (i + 0.5) + jitter * ox;
  vec3 dy = Pf.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  return dx * dx + dy * dy;
}

vec2 cellular2D(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 left = cellular2DColumn(Pf, Pi.y, hx.x, -1.0, jitter);
  vec3 middle = cellular2DColumn(Pf, Pi.y, hx.y, 0.0, jitter);
  vec3 right = cellular2DColumn(Pf, Pi.y, hx.z, 1.0, jitter);
  vec3 lo = min(left, middle);
  vec3 hi = max(left, middle);
  cellularKeepTwo(lo, hi, right);
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular2D(vec2 P) { return cellular2D(P, 1.0); }

#endif
#ifndef CELLULAR_NEAREST_2D_GLSL
#define CELLULAR_NEAREST_2D_GLSL

// The hash cellular2D gives the cell at offset c from the cell Pi = mod289(floor(P)).
float cellular2DHash(vec2 Pi, vec2 c) {
  return cellularPermute(cellularPermute(Pi.x + c.x) + Pi.y + c.y);
}

// The feature point's offset from its cell centre, before jitter, for the hash h.
vec2 cellular2DOffset(float h) {
  return vec2(fract(h * (1.0 / 7.0)) - (3.0 / 7.0),
              cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0));
}

// P minus the feature point of the cell at offset c, with the operations of cellular2D.
vec2 cellular2DDelta(vec2 Pi, vec2 Pf, vec2 c, float jitter) {
  return Pf - (c + 0.5) + jitter * cellular2DOffset(cellular2DHash(Pi, c));
}

// Folds the squared distance d of cell c's point into the nearest two: dist holds their
// squared distances, cells.xy the nearest cell and cells.zw the second.
void cellularKeepNearest(inout vec2 dist, inout vec4 cells, float d, vec2 c) {
  if (d < dist.x) {
    dist = vec2(d, dist.x);
    cells = vec4(c, cells.xy);
  } else if (d < dist.y) {
    dist.y = d;
    cells.zw = c;
  }
}

void cellularKeepNearest(inout vec2 dist, inout vec4 cells, vec3 column, float i) {
  cellularKeepNearest(dist, cells, column.x, vec2(i, -1.0));
  cellularKeepNearest(dist, cells, column.y, vec2(i, 0.0));
  cellularKeepNearest(dist, cells, column.z, vec2(i, 1.0));
}

// F1^2 and F2^2 of cellular2D, and in cells the offsets of the cells that give them.
vec2 cellular2DNearestCells(vec2 P, float jitter, out vec4 cells) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec2 dist = vec2(100.0); // above any squared distance in the block (under 8)
  cells = vec4(0.0);
  cellularKeepNearest(dist, cells, cellular2DColumn(Pf, Pi.y, hx.x, -1.0, jitter), -1.0);
  cellularKeepNearest(dist, cells, cellular2DColumn(Pf, Pi.y, hx.y, 0.0, jitter), 0.0);
  cellularKeepNearest(dist, cells, cellular2DColumn(Pf, Pi.y, hx.z, 1.0, jitter), 1.0);
  return dist;
}

#endif
#ifndef CELLULAR_2D_EDGE_GLSL
#define CELLULAR_2D_EDGE_GLSL

// Lowers edge to P's distance to the bisector of a and the point of cell c, where a and the
// result of cellular2DDelta are P minus each point: dot(midpoint - P, unit vector a to b).
void cellular2DEdgeFold(inout float edge, vec2 a, vec2 Pi, vec2 Pf, vec2 c, float jitter) {
  vec2 b = cellular2DDelta(Pi, Pf, c, jitter);
  edge = min(edge, dot(0.5 * (a + b), normalize(b - a)));
}

float cellular2DEdge(vec2 P, float jitter) {
  vec4 cells;
  float F1 = sqrt(cellular2DNearestCells(P, jitter, cells).x);
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec2 a = cellular2DDelta(Pi, Pf, cells.xy, jitter);
  float edge = 100.0; // above any distance to a bisector
  for (int i = -2; i <= 2; i++) {
    for (int j = -2; j <= 2; j++) {
      vec2 c = vec2(float(i), float(j));
      if (c != cells.xy) cellular2DEdgeFold(edge, a, Pi, Pf, c, jitter);
    }
  }
  if (F1 + 2.0 * edge > 2.5 - (3.0 / 7.0) * jitter) {
    for (int i = -3; i <= 3; i++) {
      for (int j = -3; j <= 3; j++) {
        vec2 c = vec2(float(i), float(j));
        if (max(abs(c.x), abs(c.y)) == 3.0) cellular2DEdgeFold(edge, a, Pi, Pf, c, jitter);
      }
    }
  }
  return edge;
}

float cellular2DEdge(vec2 P) { return cellular2DEdge(P, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellular2DGrad`, self-contained (helpers included, include-guarded). */
export const cellular2DGrad = /* glsl */ `// webgl-cellular: cellular2DGrad, cellular2D with the analytic gradients of F1 and F2.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   cellularGrad2D cellular2DGrad(vec2 P)                 jitter 1.0
//   cellularGrad2D cellular2DGrad(vec2 P, float jitter)   jitter in [0, 1]
//
// Returns a cellularGrad2D:
//   F       vec2(F1, F2), equal to cellular2D(P, jitter) bit for bit
//   gradF1  the gradient of F1 at P: the unit vector from the nearest point towards P
//   gradF2  the gradient of F2 at P, likewise from the second-nearest point
// F is the distance to a fixed point within a cell, so its gradient is (P - point) / F,
// of length 1; it jumps across cell borders, where F is not differentiable. At a feature
// point itself (F = 0) it is not defined; this returns a zero vector there.
// Use: bump mapping and normals, e.g. normalize(vec3(-strength * gradF1, 1.0)).
// Cost: cellular2D plus a scalar pass that keeps two cell indices, and two more points.
// webgl-cellular: which cells of cellular2D's 3x3 block hold the nearest and second-nearest
// feature points, and where a given cell's feature point lies. Shared by cellular2DCell,
// cellular2DEdge and cellular2DGrad.
//
// The squared distances come from cellular2D's own column helper, so the F1 and F2 found
// here are cellular2D's, bit for bit. Cells are offsets from P's cell, in [-1, 1]^2 here.
// webgl-cellular: cellular2D, 2D cellular (Worley) noise over a 3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular2D(vec2 P)                 jitter 1.0
//   vec2 cellular2D(vec2 P, float jitter)   jitter in [0, 1]: 0 is a square grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cell. F1 lies in [0, 1.32): the point of P's own cell is never
// farther. F2 rarely exceeds 1.4.
// Cost: 9 feature points; about half the speed of cellular2x2, three times cellular3D.
// Accuracy: F1 is exact (no feature point outside the 3x3 block can be nearer).
// F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2D_GLSL
#define CELLULAR_2D_GLSL

// Squared distances from Pf to the feature points of the column of cells at x offset i
// (i in -1, 0, 1; the lanes are the y offsets -1, 0, 1). hx is the column's x hash.
vec3 cellular2DColumn(vec2 Pf, float Piy, float hx, float i, float jitter) {
  vec3 h = cellularPermute(hx + Piy + vec3(-1.0, 0.0, 1.0));
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 dx = Pf.x - (i + 0.5) + jitter * ox;
  vec3 dy = Pf.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  return dx * dx + dy * dy;
}

vec2 cellular2D(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 left = cellular2DColumn(Pf, Pi.y, hx.x, -1.0, jitter);
  vec3 middle = cellular2DColumn(Pf, Pi.y, hx.y, 0.0, jitter);
  vec3 right = cellular2DColumn(Pf, Pi.y, hx.z, 1.0, jitter);
  vec3 lo = min(left, middle);
  vec3 hi = max(left, middle);
  cellularKeepTwo(lo, hi, right);
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular2D(vec2 P) { return cellular2D(P, 1.0); }

#endif
#ifndef CELLULAR_NEAREST_2D_GLSL
#define CELLULAR_NEAREST_2D_GLSL

// The hash cellular2D gives the cell at offset c from the cell Pi = mod289(floor(P)).
float cellular2DHash(vec2 Pi, vec2 c) {
  return cellularPermute(cellularPermute(Pi.x + c.x) + Pi.y + c.y);
}

// The feature point's offset from its cell centre, before jitter, for the hash h.
vec2 cellular2DOffset(float h) {
  return vec2(fract(h * (1.0 / 7.0)) - (3.0 / 7.0),
              cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0));
}

// P minus the feature point of the cell at offset c, with the operations of cellular2D.
vec2 cellular2DDelta(vec2 Pi, vec2 Pf, vec2 c, float jitter) {
  return Pf - (c + 0.5) + jitter * cellular2DOffset(cellular2DHash(Pi, c));
}

// Folds the squared distance d of cell c's point into the nearest two: dist holds their
// squared distances, cells.xy the nearest cell and cells.zw the second.
void cellularKeepNearest(inout vec2 dist, inout vec4 cells, float d, vec2 c) {
  if (d < dist.x) {
    dist = vec2(d, dist.x);
    cells = vec4(c, cells.xy);
  } else if (d < dist.y) {
    dist.y = d;
    cells.zw = c;
  }
}

void cellularKeepNearest(inout vec2 dist, inout vec4 cells, vec3 column, float i) {
  cellularKeepNearest(dist, cells, column.x, vec2(i, -1.0));
  cellularKeepNearest(dist, cells, column.y, vec2(i, 0.0));
  cellularKeepNearest(dist, cells, column.z, vec2(i, 1.0));
}

// F1^2 and F2^2 of cellular2D, and in cells the offsets of the cells that give them.
vec2 cellular2DNearestCells(vec2 P, float jitter, out vec4 cells) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec2 dist = vec2(100.0); // above any squared distance in the block (under 8)
  cells = vec4(0.0);
  cellularKeepNearest(dist, cells, cellular2DColumn(Pf, Pi.y, hx.x, -1.0, jitter), -1.0);
  cellularKeepNearest(dist, cells, cellular2DColumn(Pf, Pi.y, hx.y, 0.0, jitter), 0.0);
  cellularKeepNearest(dist, cells, cellular2DColumn(Pf, Pi.y, hx.z, 1.0, jitter), 1.0);
  return dist;
}

#endif
#ifndef CELLULAR_2D_GRAD_GLSL
#define CELLULAR_2D_GRAD_GLSL

struct cellularGrad2D {
  vec2 F;
  vec2 gradF1;
  vec2 gradF2;
};

cellularGrad2D cellular2DGrad(vec2 P, float jitter) {
  vec4 cells;
  vec2 dist = cellular2DNearestCells(P, jitter, cells);
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  cellularGrad2D result;
  result.F = sqrt(dist);
  // The same deltas whose squared lengths are F1^2 and F2^2.
  vec2 d1 = cellular2DDelta(Pi, Pf, cells.xy, jitter);
  vec2 d2 = cellular2DDelta(Pi, Pf, cells.zw, jitter);
  result.gradF1 = result.F.x > 0.0 ? d1 / result.F.x : vec2(0.0);
  result.gradF2 = result.F.y > 0.0 ? d2 / result.F.y : vec2(0.0);
  return result;
}

cellularGrad2D cellular2DGrad(vec2 P) { return cellular2DGrad(P, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellular2DInt`, self-contained (helpers included, include-guarded). */
export const cellular2DInt = /* glsl */ `// webgl-cellular: cellular2DInt, cellular2D with a 32-bit integer hash (WebGL2 only: uint).
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT; hash: pcg3d (see
// cellular-pcg.glsl). Written anew here.
//
//   vec2 cellular2DInt(ivec2 cell, vec2 f)                 jitter 1.0
//   vec2 cellular2DInt(ivec2 cell, vec2 f, float jitter)   f in [0, 1): P = cell + f
//   vec2 cellular2DInt(vec2 P)  and  cellular2DInt(vec2 P, float jitter)
//
// Returns vec2(F1, F2) over a 3x3 cell search, as cellular2D: the feature points lie within
// jitter * 3/7 of their cell's centre, but at any of 2^24 positions per axis, not 7.
// Precision: the pattern does not repeat within +-2^31 cells. Given as cell and fraction,
// P keeps full float32 precision inside its cell at any cell index; the plain vec2 entry
// point has fract(P)'s precision, and needs |P| < 2^31.
// webgl-cellular: the 32-bit integer hash of the integer-hash family (WebGL2 only: uint).
// Hash: pcg3d, Mark Jarzynski and Marc Olano, "Hash Functions for GPU Rendering", JCGT 9(3),
// 2020. Written anew here.
//
// Why pcg3d: in that study it is the recommended hash from 3 inputs to 3 outputs, of high
// statistical quality for its cost (a few multiplies and one shift). It hashes the whole
// 32-bit cell index, so the pattern never repeats within +-2^31 cells. The lanes of the
// vectors are cells: x, y, z hold the cells' coordinates and come back as their hashes.
// Negative cells become uint by their two's-complement bits and sums wrap mod 2^32, as on
// every WebGL2 implementation and in the CPU reference (tested at cells down to -10^9).
#ifndef CELLULAR_PCG_GLSL
#define CELLULAR_PCG_GLSL

void cellularPcg3D(inout uvec3 x, inout uvec3 y, inout uvec3 z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  x += y * z;
  y += z * x;
  z += x * y;
}

void cellularPcg3D(inout uvec4 x, inout uvec4 y, inout uvec4 z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  x += y * z;
  y += z * x;
  z += x * y;
}

// The top 24 bits of a hash as a float in [0, 1): exact in float32.
vec3 cellularPcgUnit(uvec3 h) { return vec3(h >> 8u) * (1.0 / 16777216.0); }
vec4 cellularPcgUnit(uvec4 h) { return vec4(h >> 8u) * (1.0 / 16777216.0); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2D_INT_GLSL
#define CELLULAR_2D_INT_GLSL

// Squared distances from f to the feature points of the column of cells at x offset i
// (the lanes are the y offsets -1, 0, 1).
vec3 cellular2DIntColumn(ivec2 cell, vec2 f, int i, float jitter) {
  uvec3 x = uvec3(uint(cell.x + i));
  uvec3 y = uvec3(cell.y + ivec3(-1, 0, 1));
  uvec3 z = uvec3(0u);
  cellularPcg3D(x, y, z);
  vec3 ox = cellularPcgUnit(x) * (6.0 / 7.0) - (3.0 / 7.0);
  vec3 oy = cellularPcgUnit(y) * (6.0 / 7.0) - (3.0 / 7.0);
  vec3 dx = f.x - (float(i) + 0.5) + jitter * ox;
  vec3 dy = f.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  return dx * dx + dy * dy;
}

vec2 cellular2DInt(ivec2 cell, vec2 f, float jitter) {
  vec3 left = cellular2DIntColumn(cell, f, -1, jitter);
  vec3 middle = cellular2DIntColumn(cell, f, 0, jitter);
  vec3 right = cellular2DIntColumn(cell, f, 1, jitter);
  vec3 lo = min(left, middle);
  vec3 hi = max(left, middle);
  cellularKeepTwo(lo, hi, right);
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular2DInt(ivec2 cell, vec2 f) { return cellular2DInt(cell, f, 1.0); }
vec2 cellular2DInt(vec2 P, float jitter) { return cellular2DInt(ivec2(floor(P)), fract(P), jitter); }
vec2 cellular2DInt(vec2 P) { return cellular2DInt(P, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellular2x2`, self-contained (helpers included, include-guarded). */
export const cellular2x2 = /* glsl */ `// webgl-cellular: cellular2x2, fast 2D cellular (Worley) noise over a 2x2 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular2x2(vec2 P)                 jitter 0.8
//   vec2 cellular2x2(vec2 P, float jitter)   jitter in [0, 1]
//
// Returns vec2(F1, F2): distances from P to the nearest and second-nearest feature point
// among the 4 cells around P. F1 lies in [0, about 1.2].
// Cost: 4 feature points; about twice the speed of cellular2D.
// Accuracy: F1 is mostly right and its errors are small and local; F2 is often wrong and
// has sharp discontinuities. Lower jitter gives fewer errors. The points move away from
// the cell centres as jitter falls, so no jitter makes F1 exact.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2X2_GLSL
#define CELLULAR_2X2_GLSL

vec2 cellular2x2(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  // Lanes are the cells (0,0), (1,0), (0,1), (1,1).
  vec4 h = cellularPermute(Pi.x + vec4(0.0, 1.0, 0.0, 1.0));
  h = cellularPermute(h + Pi.y + vec4(0.0, 0.0, 1.0, 1.0));
  vec4 ox = cellularMod7(h) * (1.0 / 7.0) + (0.5 / 7.0);
  vec4 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) + (0.5 / 7.0);
  vec4 dx = Pf.x + vec4(-0.5, -1.5, -0.5, -1.5) + jitter * ox;
  vec4 dy = Pf.y + vec4(-0.5, -0.5, -1.5, -1.5) + jitter * oy;
  return sqrt(cellularLowestTwo(dx * dx + dy * dy));
}

vec2 cellular2x2(vec2 P) { return cellular2x2(P, 0.8); }

#endif
`;

/** @type {string} GLSL source of `cellular2x2Exact`, self-contained (helpers included, include-guarded). */
export const cellular2x2Exact = /* glsl */ `// webgl-cellular: cellular2x2Exact, 2D cellular noise over a 2x2 search whose F1 is exact.
// Points and hash: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Block choice and
// bound: webgl-cellular. Written anew here.
//
//   vec2 cellular2x2Exact(vec2 P)                 jitter 7/12, the largest with exact F1
//   vec2 cellular2x2Exact(vec2 P, float jitter)   jitter in [0, 1]
//
// Returns vec2(F1, F2) over the 4 cells whose centres surround P: cellular2D's feature points
// (within jitter * 3/7 of each cell's centre), searched in the 2x2 block picked by the quadrant
// of its cell that P lies in. Cost: 4 feature points, as cellular2x2.
// Accuracy: F1 equals cellular2D's F1 for every jitter <= 7/12; F2 is approximate. Above 7/12
// F1 can be wrong, rarely. Why: let r = jitter * 3/7 bound each point's offset per axis, and
// put the block's centres at 0 and 1 on each axis, so P is in [0, 1]^2. A cell outside the
// block lies beyond it on some axis, say x <= -1; compare it with the block cell at x = 0 in
// the row nearest P (|dy| = t <= 1/2). Its squared distance exceeds that block cell's by at
// least (1 + Px - r)^2 - (Px + r)^2 >= 1 - 2r along x, and falls short by at most
// (t + r)^2 - max(t - r, 0)^2 <= 2r along y. So nothing outside is nearer when 1 - 2r >= 2r,
// that is r <= 1/4 and jitter <= 7/12. The bound is tight: at P = (0, 1/2) with the points
// pushed apart, the outside point ties at r = 1/4.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2X2_EXACT_GLSL
#define CELLULAR_2X2_EXACT_GLSL

vec2 cellular2x2Exact(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  // The block starts one cell down on each axis where P is in its cell's lower half.
  vec2 first = step(0.5, Pf) - 1.0;
  // Lanes are the block's cells (0,0), (1,0), (0,1), (1,1), as offsets from P's cell.
  vec4 i = first.x + vec4(0.0, 1.0, 0.0, 1.0);
  vec4 j = first.y + vec4(0.0, 0.0, 1.0, 1.0);
  vec4 h = cellularPermute(cellularPermute(Pi.x + i) + Pi.y + j);
  vec4 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec4 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec4 dx = Pf.x - (i + 0.5) + jitter * ox;
  vec4 dy = Pf.y - (j + 0.5) + jitter * oy;
  return sqrt(cellularLowestTwo(dx * dx + dy * dy));
}

vec2 cellular2x2Exact(vec2 P) { return cellular2x2Exact(P, 7.0 / 12.0); }

#endif
`;

/** @type {string} GLSL source of `cellular2x2ExactInt`, self-contained (helpers included, include-guarded). */
export const cellular2x2ExactInt = /* glsl */ `// webgl-cellular: cellular2x2ExactInt, cellular2x2Exact with a 32-bit integer hash (WebGL2
// only: uint). Points: cellular2DInt's; block choice and bound: see cellular2x2Exact.glsl.
// Written anew here.
//
//   vec2 cellular2x2ExactInt(ivec2 cell, vec2 f)                 jitter 7/12
//   vec2 cellular2x2ExactInt(ivec2 cell, vec2 f, float jitter)   f in [0, 1): P = cell + f
//   vec2 cellular2x2ExactInt(vec2 P)  and  cellular2x2ExactInt(vec2 P, float jitter)
//
// Returns vec2(F1, F2) over the 4 cells whose centres surround P. F1 equals cellular2DInt's
// F1 for every jitter <= 7/12: its offsets lie within jitter * 3/7 of each cell's centre,
// so cellular2x2Exact's argument holds as it stands. F2 is approximate.
// Precision: as cellular2DInt, no repeat within +-2^31 cells.
// webgl-cellular: the 32-bit integer hash of the integer-hash family (WebGL2 only: uint).
// Hash: pcg3d, Mark Jarzynski and Marc Olano, "Hash Functions for GPU Rendering", JCGT 9(3),
// 2020. Written anew here.
//
// Why pcg3d: in that study it is the recommended hash from 3 inputs to 3 outputs, of high
// statistical quality for its cost (a few multiplies and one shift). It hashes the whole
// 32-bit cell index, so the pattern never repeats within +-2^31 cells. The lanes of the
// vectors are cells: x, y, z hold the cells' coordinates and come back as their hashes.
// Negative cells become uint by their two's-complement bits and sums wrap mod 2^32, as on
// every WebGL2 implementation and in the CPU reference (tested at cells down to -10^9).
#ifndef CELLULAR_PCG_GLSL
#define CELLULAR_PCG_GLSL

void cellularPcg3D(inout uvec3 x, inout uvec3 y, inout uvec3 z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  x += y * z;
  y += z * x;
  z += x * y;
}

void cellularPcg3D(inout uvec4 x, inout uvec4 y, inout uvec4 z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  x += y * z;
  y += z * x;
  z += x * y;
}

// The top 24 bits of a hash as a float in [0, 1): exact in float32.
vec3 cellularPcgUnit(uvec3 h) { return vec3(h >> 8u) * (1.0 / 16777216.0); }
vec4 cellularPcgUnit(uvec4 h) { return vec4(h >> 8u) * (1.0 / 16777216.0); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2X2_EXACT_INT_GLSL
#define CELLULAR_2X2_EXACT_INT_GLSL

vec2 cellular2x2ExactInt(ivec2 cell, vec2 f, float jitter) {
  // The block starts one cell down on each axis where P is in its cell's lower half.
  ivec2 first = ivec2(step(0.5, f)) - 1;
  ivec4 i = first.x + ivec4(0, 1, 0, 1);
  ivec4 j = first.y + ivec4(0, 0, 1, 1);
  uvec4 x = uvec4(cell.x + i);
  uvec4 y = uvec4(cell.y + j);
  uvec4 z = uvec4(0u);
  cellularPcg3D(x, y, z);
  vec4 ox = cellularPcgUnit(x) * (6.0 / 7.0) - (3.0 / 7.0);
  vec4 oy = cellularPcgUnit(y) * (6.0 / 7.0) - (3.0 / 7.0);
  vec4 dx = f.x - (vec4(i) + 0.5) + jitter * ox;
  vec4 dy = f.y - (vec4(j) + 0.5) + jitter * oy;
  return sqrt(cellularLowestTwo(dx * dx + dy * dy));
}

vec2 cellular2x2ExactInt(ivec2 cell, vec2 f) { return cellular2x2ExactInt(cell, f, 7.0 / 12.0); }
vec2 cellular2x2ExactInt(vec2 P, float jitter) { return cellular2x2ExactInt(ivec2(floor(P)), fract(P), jitter); }
vec2 cellular2x2ExactInt(vec2 P) { return cellular2x2ExactInt(P, 7.0 / 12.0); }

#endif
`;

/** @type {string} GLSL source of `cellular2x2Int`, self-contained (helpers included, include-guarded). */
export const cellular2x2Int = /* glsl */ `// webgl-cellular: cellular2x2Int, cellular2x2 with a 32-bit integer hash (WebGL2 only: uint).
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT; hash: pcg3d (see
// cellular-pcg.glsl). Written anew here.
//
//   vec2 cellular2x2Int(ivec2 cell, vec2 f)                 jitter 0.8
//   vec2 cellular2x2Int(ivec2 cell, vec2 f, float jitter)   f in [0, 1): P = cell + f
//   vec2 cellular2x2Int(vec2 P)  and  cellular2x2Int(vec2 P, float jitter)
//
// Returns vec2(F1, F2) over the 2x2 cells above and right of P's cell, with cellular2x2's
// layout: offsets from each cell's centre in [1/14, 13/14) * jitter, at 2^24 positions per
// axis. F1 mostly right, F2 often wrong, as cellular2x2.
// Precision: as cellular2DInt, no repeat within +-2^31 cells.
// webgl-cellular: the 32-bit integer hash of the integer-hash family (WebGL2 only: uint).
// Hash: pcg3d, Mark Jarzynski and Marc Olano, "Hash Functions for GPU Rendering", JCGT 9(3),
// 2020. Written anew here.
//
// Why pcg3d: in that study it is the recommended hash from 3 inputs to 3 outputs, of high
// statistical quality for its cost (a few multiplies and one shift). It hashes the whole
// 32-bit cell index, so the pattern never repeats within +-2^31 cells. The lanes of the
// vectors are cells: x, y, z hold the cells' coordinates and come back as their hashes.
// Negative cells become uint by their two's-complement bits and sums wrap mod 2^32, as on
// every WebGL2 implementation and in the CPU reference (tested at cells down to -10^9).
#ifndef CELLULAR_PCG_GLSL
#define CELLULAR_PCG_GLSL

void cellularPcg3D(inout uvec3 x, inout uvec3 y, inout uvec3 z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  x += y * z;
  y += z * x;
  z += x * y;
}

void cellularPcg3D(inout uvec4 x, inout uvec4 y, inout uvec4 z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  x += y * z;
  y += z * x;
  z += x * y;
}

// The top 24 bits of a hash as a float in [0, 1): exact in float32.
vec3 cellularPcgUnit(uvec3 h) { return vec3(h >> 8u) * (1.0 / 16777216.0); }
vec4 cellularPcgUnit(uvec4 h) { return vec4(h >> 8u) * (1.0 / 16777216.0); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2X2_INT_GLSL
#define CELLULAR_2X2_INT_GLSL

vec2 cellular2x2Int(ivec2 cell, vec2 f, float jitter) {
  // Lanes are the cells (0,0), (1,0), (0,1), (1,1).
  uvec4 x = uvec4(cell.x + ivec4(0, 1, 0, 1));
  uvec4 y = uvec4(cell.y + ivec4(0, 0, 1, 1));
  uvec4 z = uvec4(0u);
  cellularPcg3D(x, y, z);
  vec4 ox = cellularPcgUnit(x) * (6.0 / 7.0) + (0.5 / 7.0);
  vec4 oy = cellularPcgUnit(y) * (6.0 / 7.0) + (0.5 / 7.0);
  vec4 dx = f.x + vec4(-0.5, -1.5, -0.5, -1.5) + jitter * ox;
  vec4 dy = f.y + vec4(-0.5, -0.5, -1.5, -1.5) + jitter * oy;
  return sqrt(cellularLowestTwo(dx * dx + dy * dy));
}

vec2 cellular2x2Int(ivec2 cell, vec2 f) { return cellular2x2Int(cell, f, 0.8); }
vec2 cellular2x2Int(vec2 P, float jitter) { return cellular2x2Int(ivec2(floor(P)), fract(P), jitter); }
vec2 cellular2x2Int(vec2 P) { return cellular2x2Int(P, 0.8); }

#endif
`;

/** @type {string} GLSL source of `cellular2x2x2`, self-contained (helpers included, include-guarded). */
export const cellular2x2x2 = /* glsl */ `// webgl-cellular: cellular2x2x2, fast 3D cellular (Worley) noise over a 2x2x2 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular2x2x2(vec3 P)                 jitter 0.8
//   vec2 cellular2x2x2(vec3 P, float jitter)   jitter in [0, 1]
//
// Returns vec2(F1, F2): distances from P to the nearest and second-nearest feature point
// among the 8 cubes around P. F1 lies in [0, about 1.3].
// Cost: 8 feature points; about three times the speed of cellular3D, near cellular2D.
// Accuracy: F1 is almost always right, and exact for jitter <= 42/107: the points sit
// symmetrically about the 8 corners that surround P (the argument is in
// cellular2x2x2Exact.glsl). F2 is wrong more often, less so at lower jitter.
// Feature points sit around each cube's lower corner, not its centre.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2X2X2_GLSL
#define CELLULAR_2X2X2_GLSL

// Squared distances from Pf to the feature points of the layer of cubes at z offset k;
// the lanes are the cubes (0,0), (1,0), (0,1), (1,1). hxy is the layer's xy hash.
vec4 cellular2x2x2Layer(vec3 Pf, vec4 hxy, float Piz, float k, float jitter) {
  vec4 h = cellularPermute(hxy + Piz + k);
  vec4 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec4 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec4 oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
  vec4 dx = Pf.x - vec4(0.0, 1.0, 0.0, 1.0) + jitter * ox;
  vec4 dy = Pf.y - vec4(0.0, 0.0, 1.0, 1.0) + jitter * oy;
  vec4 dz = Pf.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular2x2x2(vec3 P, float jitter) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pf = fract(P);
  vec4 hxy = cellularPermute(Pi.x + vec4(0.0, 1.0, 0.0, 1.0));
  hxy = cellularPermute(hxy + Pi.y + vec4(0.0, 0.0, 1.0, 1.0));
  vec4 near = cellular2x2x2Layer(Pf, hxy, Pi.z, 0.0, jitter);
  vec4 far = cellular2x2x2Layer(Pf, hxy, Pi.z, 1.0, jitter);
  return sqrt(cellularLowestTwo(min(near, far), max(near, far)));
}

vec2 cellular2x2x2(vec3 P) { return cellular2x2x2(P, 0.8); }

#endif
`;

/** @type {string} GLSL source of `cellular2x2x2Exact`, self-contained (helpers included, include-guarded). */
export const cellular2x2x2Exact = /* glsl */ `// webgl-cellular: cellular2x2x2Exact, 3D cellular noise over a 2x2x2 search whose F1 is exact.
// Points and hash: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Block choice and
// bound: webgl-cellular. Written anew here.
//
//   vec2 cellular2x2x2Exact(vec3 P)                 jitter 42/107, the largest with exact F1
//   vec2 cellular2x2x2Exact(vec3 P, float jitter)   jitter in [0, 1]
//
// Returns vec2(F1, F2) over the 8 cubes whose centres surround P: cellular3D's feature points
// (offsets within jitter * (3/7, 3/7, 5/12) of each cube's centre), searched in the 2x2x2
// block picked by the octant of its cube that P lies in. Cost: 8 feature points, as
// cellular2x2x2.
// Accuracy: F1 equals cellular3D's F1 for every jitter <= 42/107 (about 0.39); F2 is
// approximate. Why: let the offsets be bounded by rx, ry, rz per axis and put the block's
// centres at 0 and 1 on each axis. A cube outside the block lies beyond it on some axis,
// say x <= -1; compare it with the block cube at x = 0 nearest P on y and z. Its squared
// distance exceeds that cube's by at least 1 - 2rx along x and falls short by at most 2ry
// along y and 2rz along z (as in cellular2x2Exact). So F1 is exact when
// rx + ry + rz <= 1/2: jitter * (3/7 + 3/7 + 5/12) <= 1/2, jitter <= 42/107. Tight, as in 2D.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2X2X2_EXACT_GLSL
#define CELLULAR_2X2X2_EXACT_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// layer of block cubes at z offset k; i, j are the lanes' x and y offsets, hxy their hash.
vec4 cellular2x2x2ExactLayer(vec3 Pc, vec4 hxy, vec4 i, vec4 j, float Piz, float k, float jitter) {
  vec4 h = cellularPermute(hxy + Piz + k);
  vec4 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec4 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec4 oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
  vec4 dx = Pc.x - i + jitter * ox;
  vec4 dy = Pc.y - j + jitter * oy;
  vec4 dz = Pc.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular2x2x2Exact(vec3 P, float jitter) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  // The block starts one cube down on each axis where P is below its cube's centre.
  vec3 first = step(0.0, Pc) - 1.0;
  vec4 i = first.x + vec4(0.0, 1.0, 0.0, 1.0);
  vec4 j = first.y + vec4(0.0, 0.0, 1.0, 1.0);
  vec4 hxy = cellularPermute(cellularPermute(Pi.x + i) + Pi.y + j);
  vec4 near = cellular2x2x2ExactLayer(Pc, hxy, i, j, Pi.z, first.z, jitter);
  vec4 far = cellular2x2x2ExactLayer(Pc, hxy, i, j, Pi.z, first.z + 1.0, jitter);
  return sqrt(cellularLowestTwo(min(near, far), max(near, far)));
}

vec2 cellular2x2x2Exact(vec3 P) { return cellular2x2x2Exact(P, 42.0 / 107.0); }

#endif
`;

/** @type {string} GLSL source of `cellular2x2x2ExactInt`, self-contained (helpers included, include-guarded). */
export const cellular2x2x2ExactInt = /* glsl */ `// webgl-cellular: cellular2x2x2ExactInt, cellular2x2x2Exact with a 32-bit integer hash
// (WebGL2 only: uint). Points: cellular3DInt's; block choice and bound: see
// cellular2x2x2Exact.glsl. Written anew here.
//
//   vec2 cellular2x2x2ExactInt(ivec3 cell, vec3 f)                 jitter 42/107
//   vec2 cellular2x2x2ExactInt(ivec3 cell, vec3 f, float jitter)   f in [0, 1): P = cell + f
//   vec2 cellular2x2x2ExactInt(vec3 P)  and  cellular2x2x2ExactInt(vec3 P, float jitter)
//
// Returns vec2(F1, F2) over the 8 cubes whose centres surround P. F1 equals cellular3DInt's
// F1 for every jitter <= 42/107: its offsets lie within jitter * (3/7, 3/7, 5/12) of each
// cube's centre, so cellular2x2x2Exact's argument holds as it stands. F2 is approximate.
// Precision: as cellular2DInt, no repeat within +-2^31 cells.
// webgl-cellular: the 32-bit integer hash of the integer-hash family (WebGL2 only: uint).
// Hash: pcg3d, Mark Jarzynski and Marc Olano, "Hash Functions for GPU Rendering", JCGT 9(3),
// 2020. Written anew here.
//
// Why pcg3d: in that study it is the recommended hash from 3 inputs to 3 outputs, of high
// statistical quality for its cost (a few multiplies and one shift). It hashes the whole
// 32-bit cell index, so the pattern never repeats within +-2^31 cells. The lanes of the
// vectors are cells: x, y, z hold the cells' coordinates and come back as their hashes.
// Negative cells become uint by their two's-complement bits and sums wrap mod 2^32, as on
// every WebGL2 implementation and in the CPU reference (tested at cells down to -10^9).
#ifndef CELLULAR_PCG_GLSL
#define CELLULAR_PCG_GLSL

void cellularPcg3D(inout uvec3 x, inout uvec3 y, inout uvec3 z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  x += y * z;
  y += z * x;
  z += x * y;
}

void cellularPcg3D(inout uvec4 x, inout uvec4 y, inout uvec4 z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  x += y * z;
  y += z * x;
  z += x * y;
}

// The top 24 bits of a hash as a float in [0, 1): exact in float32.
vec3 cellularPcgUnit(uvec3 h) { return vec3(h >> 8u) * (1.0 / 16777216.0); }
vec4 cellularPcgUnit(uvec4 h) { return vec4(h >> 8u) * (1.0 / 16777216.0); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2X2X2_EXACT_INT_GLSL
#define CELLULAR_2X2X2_EXACT_INT_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// layer of block cubes at z offset k; i, j are the lanes' x and y offsets.
vec4 cellular2x2x2ExactIntLayer(ivec3 cell, vec3 Pc, ivec4 i, ivec4 j, int k, float jitter) {
  uvec4 x = uvec4(cell.x + i);
  uvec4 y = uvec4(cell.y + j);
  uvec4 z = uvec4(uint(cell.z + k));
  cellularPcg3D(x, y, z);
  vec4 ox = cellularPcgUnit(x) * (6.0 / 7.0) - (3.0 / 7.0);
  vec4 oy = cellularPcgUnit(y) * (6.0 / 7.0) - (3.0 / 7.0);
  vec4 oz = cellularPcgUnit(z) * (5.0 / 6.0) - (5.0 / 12.0);
  vec4 dx = Pc.x - vec4(i) + jitter * ox;
  vec4 dy = Pc.y - vec4(j) + jitter * oy;
  vec4 dz = Pc.z - float(k) + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular2x2x2ExactInt(ivec3 cell, vec3 f, float jitter) {
  vec3 Pc = f - 0.5;
  // The block starts one cube down on each axis where P is below its cube's centre.
  ivec3 first = ivec3(step(0.0, Pc)) - 1;
  ivec4 i = first.x + ivec4(0, 1, 0, 1);
  ivec4 j = first.y + ivec4(0, 0, 1, 1);
  vec4 near = cellular2x2x2ExactIntLayer(cell, Pc, i, j, first.z, jitter);
  vec4 far = cellular2x2x2ExactIntLayer(cell, Pc, i, j, first.z + 1, jitter);
  return sqrt(cellularLowestTwo(min(near, far), max(near, far)));
}

vec2 cellular2x2x2ExactInt(ivec3 cell, vec3 f) { return cellular2x2x2ExactInt(cell, f, 42.0 / 107.0); }
vec2 cellular2x2x2ExactInt(vec3 P, float jitter) { return cellular2x2x2ExactInt(ivec3(floor(P)), fract(P), jitter); }
vec2 cellular2x2x2ExactInt(vec3 P) { return cellular2x2x2ExactInt(P, 42.0 / 107.0); }

#endif
`;

/** @type {string} GLSL source of `cellular2x2x2Int`, self-contained (helpers included, include-guarded). */
export const cellular2x2x2Int = /* glsl */ `// webgl-cellular: cellular2x2x2Int, cellular2x2x2 with a 32-bit integer hash (WebGL2 only:
// uint). Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT; hash: pcg3d
// (see cellular-pcg.glsl). Written anew here.
//
//   vec2 cellular2x2x2Int(ivec3 cell, vec3 f)                 jitter 0.8
//   vec2 cellular2x2x2Int(ivec3 cell, vec3 f, float jitter)   f in [0, 1): P = cell + f
//   vec2 cellular2x2x2Int(vec3 P)  and  cellular2x2x2Int(vec3 P, float jitter)
//
// Returns vec2(F1, F2) over the 8 cubes above P's cube's lower corner, with cellular2x2x2's
// layout: points around each cube's lower corner, offsets within jitter * (3/7, 3/7, 5/12).
// F1 almost always right, F2 wrong more often, as cellular2x2x2.
// Precision: as cellular2DInt, no repeat within +-2^31 cells.
// webgl-cellular: the 32-bit integer hash of the integer-hash family (WebGL2 only: uint).
// Hash: pcg3d, Mark Jarzynski and Marc Olano, "Hash Functions for GPU Rendering", JCGT 9(3),
// 2020. Written anew here.
//
// Why pcg3d: in that study it is the recommended hash from 3 inputs to 3 outputs, of high
// statistical quality for its cost (a few multiplies and one shift). It hashes the whole
// 32-bit cell index, so the pattern never repeats within +-2^31 cells. The lanes of the
// vectors are cells: x, y, z hold the cells' coordinates and come back as their hashes.
// Negative cells become uint by their two's-complement bits and sums wrap mod 2^32, as on
// every WebGL2 implementation and in the CPU reference (tested at cells down to -10^9).
#ifndef CELLULAR_PCG_GLSL
#define CELLULAR_PCG_GLSL

void cellularPcg3D(inout uvec3 x, inout uvec3 y, inout uvec3 z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  x += y * z;
  y += z * x;
  z += x * y;
}

void cellularPcg3D(inout uvec4 x, inout uvec4 y, inout uvec4 z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  x += y * z;
  y += z * x;
  z += x * y;
}

// The top 24 bits of a hash as a float in [0, 1): exact in float32.
vec3 cellularPcgUnit(uvec3 h) { return vec3(h >> 8u) * (1.0 / 16777216.0); }
vec4 cellularPcgUnit(uvec4 h) { return vec4(h >> 8u) * (1.0 / 16777216.0); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2X2X2_INT_GLSL
#define CELLULAR_2X2X2_INT_GLSL

// Squared distances from f to the feature points of the layer of cubes at z offset k; the
// lanes are the cubes (0,0), (1,0), (0,1), (1,1).
vec4 cellular2x2x2IntLayer(ivec3 cell, vec3 f, int k, float jitter) {
  uvec4 x = uvec4(cell.x + ivec4(0, 1, 0, 1));
  uvec4 y = uvec4(cell.y + ivec4(0, 0, 1, 1));
  uvec4 z = uvec4(uint(cell.z + k));
  cellularPcg3D(x, y, z);
  vec4 ox = cellularPcgUnit(x) * (6.0 / 7.0) - (3.0 / 7.0);
  vec4 oy = cellularPcgUnit(y) * (6.0 / 7.0) - (3.0 / 7.0);
  vec4 oz = cellularPcgUnit(z) * (5.0 / 6.0) - (5.0 / 12.0);
  vec4 dx = f.x - vec4(0.0, 1.0, 0.0, 1.0) + jitter * ox;
  vec4 dy = f.y - vec4(0.0, 0.0, 1.0, 1.0) + jitter * oy;
  vec4 dz = f.z - float(k) + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular2x2x2Int(ivec3 cell, vec3 f, float jitter) {
  vec4 near = cellular2x2x2IntLayer(cell, f, 0, jitter);
  vec4 far = cellular2x2x2IntLayer(cell, f, 1, jitter);
  return sqrt(cellularLowestTwo(min(near, far), max(near, far)));
}

vec2 cellular2x2x2Int(ivec3 cell, vec3 f) { return cellular2x2x2Int(cell, f, 0.8); }
vec2 cellular2x2x2Int(vec3 P, float jitter) { return cellular2x2x2Int(ivec3(floor(P)), fract(P), jitter); }
vec2 cellular2x2x2Int(vec3 P) { return cellular2x2x2Int(P, 0.8); }

#endif
`;

/** @type {string} GLSL source of `cellular3D`, self-contained (helpers included, include-guarded). */
export const cellular3D = /* glsl */ `// webgl-cellular: cellular3D, 3D cellular (Worley) noise over a 3x3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular3D(vec3 P)                 jitter 1.0
//   vec2 cellular3D(vec3 P, float jitter)   jitter in [0, 1]: 0 is a cubic grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cube. F1 lies in [0, 1.61): the point of P's own cube is never
// farther; in practice F1 and F2 both stay below about 1.3.
// Cost: 27 feature points; the slowest, about a third of cellular2D, a third of cellular2x2x2.
// Accuracy: F1 is exact (no feature point outside the 3x3x3 block can be nearer).
// F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_3D_GLSL
#define CELLULAR_3D_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k); the lanes are the x offsets. hxy is the row's hash.
vec3 cellular3DRow(vec3 Pc, vec3 hxy, float Piz, float j, float k, float jitter) {
  vec3 h = cellularPermute(hxy + Piz + k);
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - j + jitter * oy;
  vec3 dz = Pc.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular3D(vec3 P, float jitter) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 hxyBelow = cellularPermute(hx + Pi.y - 1.0);
  vec3 hxyLevel = cellularPermute(hx + Pi.y);
  vec3 hxyAbove = cellularPermute(hx + Pi.y + 1.0);
  vec3 d0 = cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, -1.0, jitter);
  vec3 d1 = cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, -1.0, jitter);
  vec3 lo = min(d0, d1);
  vec3 hi = max(d0, d1);
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, -1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 1.0, jitter));
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular3D(vec3 P) { return cellular3D(P, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellular3DBruteForce`, self-contained (helpers included, include-guarded). */
export const cellular3DBruteForce = /* glsl */ `// webgl-cellular: cellular3DBruteForce, the true F1 and F2 of cellular3D's feature points.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT; the brute-force
// search is ours. Written anew here.
//
//   vec2 cellular3DBruteForce(vec3 P)                 jitter 1.0
//   vec2 cellular3DBruteForce(vec3 P, float jitter)   jitter in [0, 1]
//
// Returns vec2(F1, F2) over the same feature points as cellular3D, searching the 5x5x5
// cubes around P: a reference for cellular3D's rare F2 misses, and the cost of exactness.
// Why 5x5x5 is enough: F2 is at most about 1.93 (P's own point and one neighbour's), and
// every point three cubes away is more than 2.07 away. The search is plain on purpose.
// Cost: 125 feature points, unvectorised; several times slower than cellular3D.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
#ifndef CELLULAR_3D_BRUTE_FORCE_GLSL
#define CELLULAR_3D_BRUTE_FORCE_GLSL

vec2 cellular3DBruteForce(vec3 P, float jitter) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  float f1 = 1e9;
  float f2 = 1e9;
  for (int i = -2; i <= 2; i++) {
    float x = float(i);
    float hx = cellularPermute(Pi.x + x);
    for (int j = -2; j <= 2; j++) {
      float y = float(j);
      float hxy = cellularPermute(hx + Pi.y + y);
      for (int k = -2; k <= 2; k++) {
        float z = float(k);
        float h = cellularPermute(hxy + Pi.z + z);
        float ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
        float oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
        float oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
        float dx = Pc.x - x + jitter * ox;
        float dy = Pc.y - y + jitter * oy;
        float dz = Pc.z - z + jitter * oz;
        float d = dx * dx + dy * dy + dz * dz;
        f2 = min(f2, max(f1, d));
        f1 = min(f1, d);
      }
    }
  }
  return sqrt(vec2(f1, f2));
}

vec2 cellular3DBruteForce(vec3 P) { return cellular3DBruteForce(P, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellular3DCell`, self-contained (helpers included, include-guarded). */
export const cellular3DCell = /* glsl */ `// webgl-cellular: cellular3DCell, cellular3D that also says which cubes are nearest.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   cellularCell3D cellular3DCell(vec3 P)                 jitter 1.0
//   cellularCell3D cellular3DCell(vec3 P, float jitter)   jitter in [0, 1]
//
// Returns a cellularCell3D:
//   F        vec2(F1, F2), equal to cellular3D(P, jitter) bit for bit
//   nearest  the nearest feature point, in P's coordinates
//   second   the second-nearest feature point, in P's coordinates
//   value    x: a value in [0, 1) fixed per cube of the nearest point, y: of the second;
//            one of 289 levels, permute(h) / 289 for the cube's hash h (the hash its
//            point's offset also comes from). Colour cells flat, or index per-cell data.
// Cost: cellular3D plus a scalar pass that keeps two cube indices, and two more hashes.
// Precision: the positions are floor(P) + a small offset, rounded once: exact to the
// float32 spacing at |P| (1/128 near 1e5).
// webgl-cellular: which cubes of cellular3D's 3x3x3 block hold the nearest and
// second-nearest feature points, and where a given cube's feature point lies. Shared by
// cellular3DCell, cellular3DEdge and cellular3DGrad.
//
// The squared distances come from cellular3D's own row helper, so the F1 and F2 found
// here are cellular3D's, bit for bit. Cells are offsets from P's cube, in [-1, 1]^3 here.
// webgl-cellular: cellular3D, 3D cellular (Worley) noise over a 3x3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular3D(vec3 P)                 jitter 1.0
//   vec2 cellular3D(vec3 P, float jitter)   jitter in [0, 1]: 0 is a cubic grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cube. F1 lies in [0, 1.61): the point of P's own cube is never
// farther; in practice F1 and F2 both stay below about 1.3.
// Cost: 27 feature points; the slowest, about a third of cellular2D, a third of cellular2x2x2.
// Accuracy: F1 is exact (no feature point outside the 3x3x3 block can be nearer).
// F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_3D_GLSL
#define CELLULAR_3D_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k); the lanes are the x offsets. hxy is the row's hash.
vec3 cellular3DRow(vec3 Pc, vec3 hxy, float Piz, float j, float k, float jitter) {
  vec3 h = cellularPermute(hxy + Piz + k);
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - j + jitter * oy;
  vec3 dz = Pc.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular3D(vec3 P, float jitter) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 hxyBelow = cellularPermute(hx + Pi.y - 1.0);
  vec3 hxyLevel = cellularPermute(hx + Pi.y);
  vec3 hxyAbove = cellularPermute(hx + Pi.y + 1.0);
  vec3 d0 = cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, -1.0, jitter);
  vec3 d1 = cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, -1.0, jitter);
  vec3 lo = min(d0, d1);
  vec3 hi = max(d0, d1);
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, -1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 1.0, jitter));
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular3D(vec3 P) { return cellular3D(P, 1.0); }

#endif
#ifndef CELLULAR_NEAREST_3D_GLSL
#define CELLULAR_NEAREST_3D_GLSL

// The hash cellular3D gives the cube at offset c from the cube Pi = mod289(floor(P)).
float cellular3DHash(vec3 Pi, vec3 c) {
  return cellularPermute(cellularPermute(cellularPermute(Pi.x + c.x) + Pi.y + c.y) + Pi.z + c.z);
}

// The feature point's offset from its cube centre, before jitter, for the hash h.
vec3 cellular3DOffset(float h) {
  return vec3(fract(h * (1.0 / 7.0)) - (3.0 / 7.0),
              cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0),
              floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0));
}

// P minus the feature point of the cube at offset c, with the operations of cellular3D.
vec3 cellular3DDelta(vec3 Pi, vec3 Pc, vec3 c, float jitter) {
  return Pc - c + jitter * cellular3DOffset(cellular3DHash(Pi, c));
}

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
  return dist;
}

#endif
#ifndef CELLULAR_3D_CELL_GLSL
#define CELLULAR_3D_CELL_GLSL

struct cellularCell3D {
  vec2 F;
  vec3 nearest;
  vec3 second;
  vec2 value;
};

cellularCell3D cellular3DCell(vec3 P, float jitter) {
  vec3 c1;
  vec3 c2;
  vec2 dist = cellular3DNearestCells(P, jitter, c1, c2);
  vec3 Pi = cellularMod289(floor(P));
  float h1 = cellular3DHash(Pi, c1);
  float h2 = cellular3DHash(Pi, c2);
  cellularCell3D cell;
  cell.F = sqrt(dist);
  cell.nearest = floor(P) + (c1 + 0.5 - jitter * cellular3DOffset(h1));
  cell.second = floor(P) + (c2 + 0.5 - jitter * cellular3DOffset(h2));
  cell.value = vec2(cellularPermute(h1), cellularPermute(h2)) * (1.0 / 289.0);
  return cell;
}

cellularCell3D cellular3DCell(vec3 P) { return cellular3DCell(P, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellular3DEdge`, self-contained (helpers included, include-guarded). */
export const cellular3DEdge = /* glsl */ `// webgl-cellular: cellular3DEdge, the exact distance from P to the face of its Voronoi cell.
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
// Exact for every P: b's plane is at least (|b - P| - F1) / 2 from P, and a point 3 cubes
// away is at least 2.5 - 3/7 jitter from P, so once F1 + 2 edge is below that the 5x5x5
// cubes around P hold the answer. Otherwise (rare: test/edge.test.js prints how near its
// points come) the shell 3 cubes away is searched too; 4 away (3.07 from P) never counts:
// F1 + 2 edge is at most 2R - F1 (R = 1.60, the farthest P is from its point) and at most
// 3 F1 + 2.21 (the point of a cube beside a's is within 2.21 of a), the lesser <= 2.96.
// Cost: cellular3D's 27 points, then 124 more points and planes, each with its own hash
// and a normalize: by far the costliest function here.
// webgl-cellular: which cubes of cellular3D's 3x3x3 block hold the nearest and
// second-nearest feature points, and where a given cube's feature point lies. Shared by
// cellular3DCell, cellular3DEdge and cellular3DGrad.
//
// The squared distances come from cellular3D's own row helper, so the F1 and F2 found
// here are cellular3D's, bit for bit. Cells are offsets from P's cube, in [-1, 1]^3 here.
// webgl-cellular: cellular3D, 3D cellular (Worley) noise over a 3x3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular3D(vec3 P)                 jitter 1.0
//   vec2 cellular3D(vec3 P, float jitter)   jitter in [0, 1]: 0 is a cubic grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cube. F1 lies in [0, 1.61): the point of P's own cube is never
// farther; in practice F1 and F2 both stay below about 1.3.
// Cost: 27 feature points; the slowest, about a third of cellular2D, a third of cellular2x2x2.
// Accuracy: F1 is exact (no feature point outside the 3x3x3 block can be nearer).
// F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_3D_GLSL
#define CELLULAR_3D_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k); the lanes are the x offsets. hxy is the row's hash.
vec3 cellular3DRow(vec3 Pc, vec3 hxy, float Piz, float j, float k, float jitter) {
  vec3 h = cellularPermute(hxy + Piz + k);
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - j + jitter * oy;
  vec3 dz = Pc.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular3D(vec3 P, float jitter) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 hxyBelow = cellularPermute(hx + Pi.y - 1.0);
  vec3 hxyLevel = cellularPermute(hx + Pi.y);
  vec3 hxyAbove = cellularPermute(hx + Pi.y + 1.0);
  vec3 d0 = cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, -1.0, jitter);
  vec3 d1 = cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, -1.0, jitter);
  vec3 lo = min(d0, d1);
  vec3 hi = max(d0, d1);
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, -1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 1.0, jitter));
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular3D(vec3 P) { return cellular3D(P, 1.0); }

#endif
#ifndef CELLULAR_NEAREST_3D_GLSL
#define CELLULAR_NEAREST_3D_GLSL

// The hash cellular3D gives the cube at offset c from the cube Pi = mod289(floor(P)).
float cellular3DHash(vec3 Pi, vec3 c) {
  return cellularPermute(cellularPermute(cellularPermute(Pi.x + c.x) + Pi.y + c.y) + Pi.z + c.z);
}

// The feature point's offset from its cube centre, before jitter, for the hash h.
vec3 cellular3DOffset(float h) {
  return vec3(fract(h * (1.0 / 7.0)) - (3.0 / 7.0),
              cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0),
              floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0));
}

// P minus the feature point of the cube at offset c, with the operations of cellular3D.
vec3 cellular3DDelta(vec3 Pi, vec3 Pc, vec3 c, float jitter) {
  return Pc - c + jitter * cellular3DOffset(cellular3DHash(Pi, c));
}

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
  return dist;
}

#endif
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
  for (int i = -2; i <= 2; i++) {
    for (int j = -2; j <= 2; j++) {
      for (int k = -2; k <= 2; k++) {
        vec3 c = vec3(float(i), float(j), float(k));
        if (c != c1) cellular3DEdgeFold(edge, a, Pi, Pc, c, jitter);
      }
    }
  }
  if (F1 + 2.0 * edge > 2.5 - (3.0 / 7.0) * jitter) {
    for (int i = -3; i <= 3; i++) {
      for (int j = -3; j <= 3; j++) {
        for (int k = -3; k <= 3; k++) {
          vec3 c = vec3(float(i), float(j), float(k));
          if (max(abs(c.x), max(abs(c.y), abs(c.z))) == 3.0) cellular3DEdgeFold(edge, a, Pi, Pc, c, jitter);
        }
      }
    }
  }
  return edge;
}

float cellular3DEdge(vec3 P) { return cellular3DEdge(P, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellular3DGrad`, self-contained (helpers included, include-guarded). */
export const cellular3DGrad = /* glsl */ `// webgl-cellular: cellular3DGrad, cellular3D with the analytic gradients of F1 and F2.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   cellularGrad3D cellular3DGrad(vec3 P)                 jitter 1.0
//   cellularGrad3D cellular3DGrad(vec3 P, float jitter)   jitter in [0, 1]
//
// Returns a cellularGrad3D:
//   F       vec2(F1, F2), equal to cellular3D(P, jitter) bit for bit
//   gradF1  the gradient of F1 at P: the unit vector from the nearest point towards P
//   gradF2  the gradient of F2 at P, likewise from the second-nearest point
// F is the distance to a fixed point within a cell, so its gradient is (P - point) / F,
// of length 1; it jumps across cell borders, where F is not differentiable. At a feature
// point itself (F = 0) it is not defined; this returns a zero vector there.
// Use: normals of displaced surfaces, e.g. n - strength * (gradF1 - dot(gradF1, n) * n).
// Cost: cellular3D plus a scalar pass that keeps two cube indices, and two more points.
// webgl-cellular: which cubes of cellular3D's 3x3x3 block hold the nearest and
// second-nearest feature points, and where a given cube's feature point lies. Shared by
// cellular3DCell, cellular3DEdge and cellular3DGrad.
//
// The squared distances come from cellular3D's own row helper, so the F1 and F2 found
// here are cellular3D's, bit for bit. Cells are offsets from P's cube, in [-1, 1]^3 here.
// webgl-cellular: cellular3D, 3D cellular (Worley) noise over a 3x3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular3D(vec3 P)                 jitter 1.0
//   vec2 cellular3D(vec3 P, float jitter)   jitter in [0, 1]: 0 is a cubic grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cube. F1 lies in [0, 1.61): the point of P's own cube is never
// farther; in practice F1 and F2 both stay below about 1.3.
// Cost: 27 feature points; the slowest, about a third of cellular2D, a third of cellular2x2x2.
// Accuracy: F1 is exact (no feature point outside the 3x3x3 block can be nearer).
// F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_3D_GLSL
#define CELLULAR_3D_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k); the lanes are the x offsets. hxy is the row's hash.
vec3 cellular3DRow(vec3 Pc, vec3 hxy, float Piz, float j, float k, float jitter) {
  vec3 h = cellularPermute(hxy + Piz + k);
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - j + jitter * oy;
  vec3 dz = Pc.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular3D(vec3 P, float jitter) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 hxyBelow = cellularPermute(hx + Pi.y - 1.0);
  vec3 hxyLevel = cellularPermute(hx + Pi.y);
  vec3 hxyAbove = cellularPermute(hx + Pi.y + 1.0);
  vec3 d0 = cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, -1.0, jitter);
  vec3 d1 = cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, -1.0, jitter);
  vec3 lo = min(d0, d1);
  vec3 hi = max(d0, d1);
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, -1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 1.0, jitter));
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular3D(vec3 P) { return cellular3D(P, 1.0); }

#endif
#ifndef CELLULAR_NEAREST_3D_GLSL
#define CELLULAR_NEAREST_3D_GLSL

// The hash cellular3D gives the cube at offset c from the cube Pi = mod289(floor(P)).
float cellular3DHash(vec3 Pi, vec3 c) {
  return cellularPermute(cellularPermute(cellularPermute(Pi.x + c.x) + Pi.y + c.y) + Pi.z + c.z);
}

// The feature point's offset from its cube centre, before jitter, for the hash h.
vec3 cellular3DOffset(float h) {
  return vec3(fract(h * (1.0 / 7.0)) - (3.0 / 7.0),
              cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0),
              floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0));
}

// P minus the feature point of the cube at offset c, with the operations of cellular3D.
vec3 cellular3DDelta(vec3 Pi, vec3 Pc, vec3 c, float jitter) {
  return Pc - c + jitter * cellular3DOffset(cellular3DHash(Pi, c));
}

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
  return dist;
}

#endif
#ifndef CELLULAR_3D_GRAD_GLSL
#define CELLULAR_3D_GRAD_GLSL

struct cellularGrad3D {
  vec2 F;
  vec3 gradF1;
  vec3 gradF2;
};

cellularGrad3D cellular3DGrad(vec3 P, float jitter) {
  vec3 c1;
  vec3 c2;
  vec2 dist = cellular3DNearestCells(P, jitter, c1, c2);
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  cellularGrad3D result;
  result.F = sqrt(dist);
  // The same deltas whose squared lengths are F1^2 and F2^2.
  vec3 d1 = cellular3DDelta(Pi, Pc, c1, jitter);
  vec3 d2 = cellular3DDelta(Pi, Pc, c2, jitter);
  result.gradF1 = result.F.x > 0.0 ? d1 / result.F.x : vec3(0.0);
  result.gradF2 = result.F.y > 0.0 ? d2 / result.F.y : vec3(0.0);
  return result;
}

cellularGrad3D cellular3DGrad(vec3 P) { return cellular3DGrad(P, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellular3DInt`, self-contained (helpers included, include-guarded). */
export const cellular3DInt = /* glsl */ `// webgl-cellular: cellular3DInt, cellular3D with a 32-bit integer hash (WebGL2 only: uint).
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT; hash: pcg3d (see
// cellular-pcg.glsl). Written anew here.
//
//   vec2 cellular3DInt(ivec3 cell, vec3 f)                 jitter 1.0
//   vec2 cellular3DInt(ivec3 cell, vec3 f, float jitter)   f in [0, 1): P = cell + f
//   vec2 cellular3DInt(vec3 P)  and  cellular3DInt(vec3 P, float jitter)
//
// Returns vec2(F1, F2) over a 3x3x3 cube search, as cellular3D: offsets from each cube's
// centre within jitter * (3/7, 3/7, 5/12), at 2^24 positions per axis.
// Precision: as cellular2DInt, no repeat within +-2^31 cells.
// webgl-cellular: the 32-bit integer hash of the integer-hash family (WebGL2 only: uint).
// Hash: pcg3d, Mark Jarzynski and Marc Olano, "Hash Functions for GPU Rendering", JCGT 9(3),
// 2020. Written anew here.
//
// Why pcg3d: in that study it is the recommended hash from 3 inputs to 3 outputs, of high
// statistical quality for its cost (a few multiplies and one shift). It hashes the whole
// 32-bit cell index, so the pattern never repeats within +-2^31 cells. The lanes of the
// vectors are cells: x, y, z hold the cells' coordinates and come back as their hashes.
// Negative cells become uint by their two's-complement bits and sums wrap mod 2^32, as on
// every WebGL2 implementation and in the CPU reference (tested at cells down to -10^9).
#ifndef CELLULAR_PCG_GLSL
#define CELLULAR_PCG_GLSL

void cellularPcg3D(inout uvec3 x, inout uvec3 y, inout uvec3 z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  x += y * z;
  y += z * x;
  z += x * y;
}

void cellularPcg3D(inout uvec4 x, inout uvec4 y, inout uvec4 z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z;
  y += z * x;
  z += x * y;
  x ^= x >> 16u;
  y ^= y >> 16u;
  z ^= z >> 16u;
  x += y * z;
  y += z * x;
  z += x * y;
}

// The top 24 bits of a hash as a float in [0, 1): exact in float32.
vec3 cellularPcgUnit(uvec3 h) { return vec3(h >> 8u) * (1.0 / 16777216.0); }
vec4 cellularPcgUnit(uvec4 h) { return vec4(h >> 8u) * (1.0 / 16777216.0); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_3D_INT_GLSL
#define CELLULAR_3D_INT_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k); the lanes are the x offsets.
vec3 cellular3DIntRow(ivec3 cell, vec3 Pc, int j, int k, float jitter) {
  uvec3 x = uvec3(cell.x + ivec3(-1, 0, 1));
  uvec3 y = uvec3(uint(cell.y + j));
  uvec3 z = uvec3(uint(cell.z + k));
  cellularPcg3D(x, y, z);
  vec3 ox = cellularPcgUnit(x) * (6.0 / 7.0) - (3.0 / 7.0);
  vec3 oy = cellularPcgUnit(y) * (6.0 / 7.0) - (3.0 / 7.0);
  vec3 oz = cellularPcgUnit(z) * (5.0 / 6.0) - (5.0 / 12.0);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - float(j) + jitter * oy;
  vec3 dz = Pc.z - float(k) + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular3DInt(ivec3 cell, vec3 f, float jitter) {
  vec3 Pc = f - 0.5;
  vec3 d0 = cellular3DIntRow(cell, Pc, -1, -1, jitter);
  vec3 d1 = cellular3DIntRow(cell, Pc, 0, -1, jitter);
  vec3 lo = min(d0, d1);
  vec3 hi = max(d0, d1);
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, 1, -1, jitter));
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, -1, 0, jitter));
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, 0, 0, jitter));
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, 1, 0, jitter));
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, -1, 1, jitter));
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, 0, 1, jitter));
  cellularKeepTwo(lo, hi, cellular3DIntRow(cell, Pc, 1, 1, jitter));
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular3DInt(ivec3 cell, vec3 f) { return cellular3DInt(cell, f, 1.0); }
vec2 cellular3DInt(vec3 P, float jitter) { return cellular3DInt(ivec3(floor(P)), fract(P), jitter); }
vec2 cellular3DInt(vec3 P) { return cellular3DInt(P, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellularFbm`, self-contained (helpers included, include-guarded). */
export const cellularFbm = /* glsl */ `// webgl-cellular: cellularFbm, a fractal (fBm) sum of octaves of any cellular function.
//
//   float cellularFbm(vec2 P, float jitter, int octaves, float lacunarity, float gain)
//   float cellularFbm(vec3 P, float jitter, int octaves, float lacunarity, float gain)
//
// Octave k is the basis value at P * lacunarity^k, weighted by gain^k; the sum is divided
// by the sum of the weights. The basis is CELLULAR_FRACTAL_2D / CELLULAR_FRACTAL_3D(P,
// jitter) (see cellular-fractal.glsl; F1 of cellular2D / cellular3D by default).
// octaves: 1 to CELLULAR_FRACTAL_MAX_OCTAVES (12; fewer than 1 sums one); lacunarity: about 2;
// gain: about 0.5. An integer lacunarity keeps a periodic basis periodic, same period.
// Returns a weighted mean of basis values, so it lies in the basis's own range ([0, about
// 1.3] for the default F1 of cellular2D) and does not drift as octaves are added.
// Cost: octaves times the basis.
// webgl-cellular: the octave loop shared by cellularFbm and cellularRidged.
//
// The basis is a macro so that any function and any mapping of its F1/F2 can be summed;
// define it before the first fractal snippet, once per shader:
//   #define CELLULAR_FRACTAL_2D(P, jitter) (cellular2D(P, jitter).y - cellular2D(P, jitter).x)
// Defaults: cellular2D(P, jitter).x for vec2 points and cellular3D(P, jitter).x for vec3.
// CELLULAR_FRACTAL_MAX_OCTAVES (default 12) bounds the loop, as GLSL ES 1.00 requires.
// webgl-cellular: cellular2D, 2D cellular (Worley) noise over a 3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular2D(vec2 P)                 jitter 1.0
//   vec2 cellular2D(vec2 P, float jitter)   jitter in [0, 1]: 0 is a square grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cell. F1 lies in [0, 1.32): the point of P's own cell is never
// farther. F2 rarely exceeds 1.4.
// Cost: 9 feature points; about half the speed of cellular2x2, three times cellular3D.
// Accuracy: F1 is exact (no feature point outside the 3x3 block can be nearer).
// F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2D_GLSL
#define CELLULAR_2D_GLSL

// Squared distances from Pf to the feature points of the column of cells at x offset i
// (i in -1, 0, 1; the lanes are the y offsets -1, 0, 1). hx is the column's x hash.
vec3 cellular2DColumn(vec2 Pf, float Piy, float hx, float i, float jitter) {
  vec3 h = cellularPermute(hx + Piy + vec3(-1.0, 0.0, 1.0));
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 dx = Pf.x - (i + 0.5) + jitter * ox;
  vec3 dy = Pf.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  return dx * dx + dy * dy;
}

vec2 cellular2D(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 left = cellular2DColumn(Pf, Pi.y, hx.x, -1.0, jitter);
  vec3 middle = cellular2DColumn(Pf, Pi.y, hx.y, 0.0, jitter);
  vec3 right = cellular2DColumn(Pf, Pi.y, hx.z, 1.0, jitter);
  vec3 lo = min(left, middle);
  vec3 hi = max(left, middle);
  cellularKeepTwo(lo, hi, right);
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular2D(vec2 P) { return cellular2D(P, 1.0); }

#endif
// webgl-cellular: cellular3D, 3D cellular (Worley) noise over a 3x3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular3D(vec3 P)                 jitter 1.0
//   vec2 cellular3D(vec3 P, float jitter)   jitter in [0, 1]: 0 is a cubic grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cube. F1 lies in [0, 1.61): the point of P's own cube is never
// farther; in practice F1 and F2 both stay below about 1.3.
// Cost: 27 feature points; the slowest, about a third of cellular2D, a third of cellular2x2x2.
// Accuracy: F1 is exact (no feature point outside the 3x3x3 block can be nearer).
// F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
#ifndef CELLULAR_3D_GLSL
#define CELLULAR_3D_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k); the lanes are the x offsets. hxy is the row's hash.
vec3 cellular3DRow(vec3 Pc, vec3 hxy, float Piz, float j, float k, float jitter) {
  vec3 h = cellularPermute(hxy + Piz + k);
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - j + jitter * oy;
  vec3 dz = Pc.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular3D(vec3 P, float jitter) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 hxyBelow = cellularPermute(hx + Pi.y - 1.0);
  vec3 hxyLevel = cellularPermute(hx + Pi.y);
  vec3 hxyAbove = cellularPermute(hx + Pi.y + 1.0);
  vec3 d0 = cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, -1.0, jitter);
  vec3 d1 = cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, -1.0, jitter);
  vec3 lo = min(d0, d1);
  vec3 hi = max(d0, d1);
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, -1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 1.0, jitter));
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular3D(vec3 P) { return cellular3D(P, 1.0); }

#endif
#ifndef CELLULAR_FRACTAL_GLSL
#define CELLULAR_FRACTAL_GLSL

#ifndef CELLULAR_FRACTAL_2D
#define CELLULAR_FRACTAL_2D(P, jitter) cellular2D(P, jitter).x
#endif
#ifndef CELLULAR_FRACTAL_3D
#define CELLULAR_FRACTAL_3D(P, jitter) cellular3D(P, jitter).x
#endif
#ifndef CELLULAR_FRACTAL_MAX_OCTAVES
#define CELLULAR_FRACTAL_MAX_OCTAVES 12
#endif

// A ridged octave folds the basis value v, clamped to [0, 1], into (1 - v)^2: 1 where v
// is 0 (at the feature points for F1, along the edges for F2 - F1), falling off smoothly.
float cellularFractalOctave(float value, bool ridged) {
  float r = 1.0 - clamp(value, 0.0, 1.0);
  return ridged ? r * r : value;
}

// The weighted mean of the octaves: octave k is the basis at P * lacunarity^k with weight
// gain^k. At least one octave is summed.
float cellularFractal(vec2 P, float jitter, int octaves, float lacunarity, float gain, bool ridged) {
  float sum = 0.0;
  float weight = 0.0;
  float amplitude = 1.0;
  vec2 Q = P;
  for (int k = 0; k < CELLULAR_FRACTAL_MAX_OCTAVES; k++) {
    sum += amplitude * cellularFractalOctave(CELLULAR_FRACTAL_2D(Q, jitter), ridged);
    weight += amplitude;
    if (k + 1 >= octaves) break;
    amplitude *= gain;
    Q *= lacunarity;
  }
  return sum / weight;
}

float cellularFractal(vec3 P, float jitter, int octaves, float lacunarity, float gain, bool ridged) {
  float sum = 0.0;
  float weight = 0.0;
  float amplitude = 1.0;
  vec3 Q = P;
  for (int k = 0; k < CELLULAR_FRACTAL_MAX_OCTAVES; k++) {
    sum += amplitude * cellularFractalOctave(CELLULAR_FRACTAL_3D(Q, jitter), ridged);
    weight += amplitude;
    if (k + 1 >= octaves) break;
    amplitude *= gain;
    Q *= lacunarity;
  }
  return sum / weight;
}

#endif
#ifndef CELLULAR_FBM_GLSL
#define CELLULAR_FBM_GLSL

float cellularFbm(vec2 P, float jitter, int octaves, float lacunarity, float gain) {
  return cellularFractal(P, jitter, octaves, lacunarity, gain, false);
}

float cellularFbm(vec3 P, float jitter, int octaves, float lacunarity, float gain) {
  return cellularFractal(P, jitter, octaves, lacunarity, gain, false);
}

#endif
`;

/** @type {string} GLSL source of `cellularPeriodic2D`, self-contained (helpers included, include-guarded). */
export const cellularPeriodic2D = /* glsl */ `// webgl-cellular: cellularPeriodic2D, cellular2D that tiles, takes a seed and a metric.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellularPeriodic2D(vec2 P, vec2 period)
//   vec2 cellularPeriodic2D(vec2 P, vec2 period, float seed, float jitter)
//
// period: integers in [1, 289] per axis; the pattern at P and at P + period is the same,
// so a period.x by period.y rectangle tiles with no seam. The wrap happens on the integer
// cell index, before hashing. 289, the plain hash's own repeat, is "untiled".
// seed: an integer in [0, 16], taken mod 17: 17 mutually uncorrelated patterns. It is
// hashed in right after the x index, so each column of cells moves by its own amount
// through the plain hash: the distribution is unchanged, and a seed is not a translation
// of the pattern (two seeds' tiles differ). Why 17: the polynomial is linear modulo 17
// (289 = 17^2), so seeds 17 apart would move every column by the same amount.
// jitter: in [0, 1], 1.0 by default.
// Metric: define CELLULAR_METRIC before this snippet (see cellular-metric.glsl);
// Euclidean by default.
//
// Returns vec2(F1, F2) under the metric, from a 3x3 cell search. Euclidean F1 lies in
// [0, about 1.3]; Manhattan distances are up to sqrt(2) times larger, Chebyshev smaller.
// Cost: cellular2D plus three permutations (the seed) and the wraps of P's indices
// (README: measured).
// Accuracy: Euclidean as cellular2D. Chebyshev F1 is exact: a point two cells away is more
// than 1 + 1/14 away on one axis, the point of P's own cell at most 13/14 on each.
// Manhattan F1 and every F2 can miss a point two cells away (README: how often).
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.glsl); fract(P) keeps
// fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
// webgl-cellular: the distance metric of the configurable functions, chosen at compile time.
//
// Define CELLULAR_METRIC before the first configurable snippet to pick one metric for the
// whole shader: CELLULAR_EUCLIDEAN (the default), CELLULAR_MANHATTAN (|dx| + |dy| + |dz|)
// or CELLULAR_CHEBYSHEV (max of |dx|, |dy|, |dz|). The plain functions ignore it.
// Euclidean distances are kept squared until the two smallest are known, so it costs two
// square roots per call, as in the plain functions; the other two need none.
#ifndef CELLULAR_METRIC_GLSL
#define CELLULAR_METRIC_GLSL

#define CELLULAR_EUCLIDEAN 0
#define CELLULAR_MANHATTAN 1
#define CELLULAR_CHEBYSHEV 2
#ifndef CELLULAR_METRIC
#define CELLULAR_METRIC CELLULAR_EUCLIDEAN
#endif

// What the search compares per lane: the squared Euclidean distance, or the distance itself.
vec3 cellularMetric(vec3 dx, vec3 dy) {
#if CELLULAR_METRIC == CELLULAR_MANHATTAN
  return abs(dx) + abs(dy);
#elif CELLULAR_METRIC == CELLULAR_CHEBYSHEV
  return max(abs(dx), abs(dy));
#else
  return dx * dx + dy * dy;
#endif
}

vec3 cellularMetric(vec3 dx, vec3 dy, vec3 dz) {
#if CELLULAR_METRIC == CELLULAR_MANHATTAN
  return abs(dx) + abs(dy) + abs(dz);
#elif CELLULAR_METRIC == CELLULAR_CHEBYSHEV
  return max(max(abs(dx), abs(dy)), abs(dz));
#else
  return dx * dx + dy * dy + dz * dz;
#endif
}

// Turns the two smallest compared values into distances.
vec2 cellularMetricDistance(vec2 compared) {
#if CELLULAR_METRIC == CELLULAR_MANHATTAN || CELLULAR_METRIC == CELLULAR_CHEBYSHEV
  return compared;
#else
  return sqrt(compared);
#endif
}

#endif
// webgl-cellular: integer cell indices wrapped into [0, period), for tiling and seeds.
//
// x and period are integers held in floats. floor((x + 0.5) / period) sits at least
// 0.5 / period away from an integer, so the quotient survives a reciprocal or a division
// that is a few ulps off (GPUs differ here), while |x| < 2^20: every GPU and the CPU
// reference then get the same index. Plain x - floor(x / period) * period can be off by a
// whole period when x is a multiple of it.
#ifndef CELLULAR_WRAP_GLSL
#define CELLULAR_WRAP_GLSL

float cellularWrap(float x, float period) { return x - floor((x + 0.5) * (1.0 / period)) * period; }
vec3 cellularWrap(vec3 x, float period) { return x - floor((x + 0.5) * (1.0 / period)) * period; }

#endif
#ifndef CELLULAR_PERIODIC_2D_GLSL
#define CELLULAR_PERIODIC_2D_GLSL

// Compared distances from Pf to the feature points of the column of cells at x offset i
// (lanes: the y offsets -1, 0, 1). hx is the column's seeded x hash, iy the wrapped y indices.
vec3 cellularPeriodic2DColumn(vec2 Pf, vec3 iy, float hx, float i, float jitter) {
  vec3 h = cellularPermute(hx + iy);
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 dx = Pf.x - (i + 0.5) + jitter * ox;
  vec3 dy = Pf.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  return cellularMetric(dx, dy);
}

vec2 cellularPeriodic2D(vec2 P, vec2 period, float seed, float jitter) {
  vec2 Pi = floor(P);
  vec2 Pf = fract(P);
  vec3 ix = cellularWrap(Pi.x + vec3(-1.0, 0.0, 1.0), period.x);
  vec3 hx = cellularPermute(cellularPermute(ix) + cellularWrap(seed, 17.0));
  vec3 iy = cellularWrap(Pi.y + vec3(-1.0, 0.0, 1.0), period.y);
  vec3 left = cellularPeriodic2DColumn(Pf, iy, hx.x, -1.0, jitter);
  vec3 middle = cellularPeriodic2DColumn(Pf, iy, hx.y, 0.0, jitter);
  vec3 right = cellularPeriodic2DColumn(Pf, iy, hx.z, 1.0, jitter);
  vec3 lo = min(left, middle);
  vec3 hi = max(left, middle);
  cellularKeepTwo(lo, hi, right);
  return cellularMetricDistance(cellularLowestTwo(lo, hi));
}

vec2 cellularPeriodic2D(vec2 P, vec2 period) { return cellularPeriodic2D(P, period, 0.0, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellularPeriodic3D`, self-contained (helpers included, include-guarded). */
export const cellularPeriodic3D = /* glsl */ `// webgl-cellular: cellularPeriodic3D, cellular3D that tiles, takes a seed and a metric.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellularPeriodic3D(vec3 P, vec3 period)
//   vec2 cellularPeriodic3D(vec3 P, vec3 period, float seed, float jitter)
//
// period: integers in [1, 289] per axis; the pattern at P and at P + period is the same,
// so a box of period.x by period.y by period.z tiles with no seam (a period in z loops an
// animation). The wrap happens on the integer cell index, before hashing; 289 is "untiled".
// seed: an integer in [0, 16], taken mod 17: 17 mutually uncorrelated patterns; each column
// of cubes moves by its own amount through the plain hash (see cellularPeriodic2D).
// jitter: in [0, 1], 1.0 by default.
// Metric: define CELLULAR_METRIC before this snippet (see cellular-metric.glsl);
// Euclidean by default.
//
// Returns vec2(F1, F2) under the metric, from a 3x3x3 cell search. Euclidean F1 lies in
// [0, about 1.5]; Manhattan distances are up to sqrt(3) times larger, Chebyshev smaller.
// Cost: cellular3D plus three permutations (the seed) and the wraps of P's indices.
// Accuracy: Euclidean as cellular3D. Chebyshev F1 is exact (as in cellularPeriodic2D).
// Manhattan F1 and every F2 can miss a point two cells away (README: how often).
// Precision: the wrap is exact while |P| < 2^20 (cellular-wrap.glsl); fract(P) keeps
// fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
// webgl-cellular: the distance metric of the configurable functions, chosen at compile time.
//
// Define CELLULAR_METRIC before the first configurable snippet to pick one metric for the
// whole shader: CELLULAR_EUCLIDEAN (the default), CELLULAR_MANHATTAN (|dx| + |dy| + |dz|)
// or CELLULAR_CHEBYSHEV (max of |dx|, |dy|, |dz|). The plain functions ignore it.
// Euclidean distances are kept squared until the two smallest are known, so it costs two
// square roots per call, as in the plain functions; the other two need none.
#ifndef CELLULAR_METRIC_GLSL
#define CELLULAR_METRIC_GLSL

#define CELLULAR_EUCLIDEAN 0
#define CELLULAR_MANHATTAN 1
#define CELLULAR_CHEBYSHEV 2
#ifndef CELLULAR_METRIC
#define CELLULAR_METRIC CELLULAR_EUCLIDEAN
#endif

// What the search compares per lane: the squared Euclidean distance, or the distance itself.
vec3 cellularMetric(vec3 dx, vec3 dy) {
#if CELLULAR_METRIC == CELLULAR_MANHATTAN
  return abs(dx) + abs(dy);
#elif CELLULAR_METRIC == CELLULAR_CHEBYSHEV
  return max(abs(dx), abs(dy));
#else
  return dx * dx + dy * dy;
#endif
}

vec3 cellularMetric(vec3 dx, vec3 dy, vec3 dz) {
#if CELLULAR_METRIC == CELLULAR_MANHATTAN
  return abs(dx) + abs(dy) + abs(dz);
#elif CELLULAR_METRIC == CELLULAR_CHEBYSHEV
  return max(max(abs(dx), abs(dy)), abs(dz));
#else
  return dx * dx + dy * dy + dz * dz;
#endif
}

// Turns the two smallest compared values into distances.
vec2 cellularMetricDistance(vec2 compared) {
#if CELLULAR_METRIC == CELLULAR_MANHATTAN || CELLULAR_METRIC == CELLULAR_CHEBYSHEV
  return compared;
#else
  return sqrt(compared);
#endif
}

#endif
// webgl-cellular: integer cell indices wrapped into [0, period), for tiling and seeds.
//
// x and period are integers held in floats. floor((x + 0.5) / period) sits at least
// 0.5 / period away from an integer, so the quotient survives a reciprocal or a division
// that is a few ulps off (GPUs differ here), while |x| < 2^20: every GPU and the CPU
// reference then get the same index. Plain x - floor(x / period) * period can be off by a
// whole period when x is a multiple of it.
#ifndef CELLULAR_WRAP_GLSL
#define CELLULAR_WRAP_GLSL

float cellularWrap(float x, float period) { return x - floor((x + 0.5) * (1.0 / period)) * period; }
vec3 cellularWrap(vec3 x, float period) { return x - floor((x + 0.5) * (1.0 / period)) * period; }

#endif
#ifndef CELLULAR_PERIODIC_3D_GLSL
#define CELLULAR_PERIODIC_3D_GLSL

// Compared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k); the lanes are the x offsets. hxy is the row's
// hash, iz the wrapped z index of layer k.
vec3 cellularPeriodic3DRow(vec3 Pc, vec3 hxy, float iz, float j, float k, float jitter) {
  vec3 h = cellularPermute(hxy + iz);
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - j + jitter * oy;
  vec3 dz = Pc.z - k + jitter * oz;
  return cellularMetric(dx, dy, dz);
}

vec2 cellularPeriodic3D(vec3 P, vec3 period, float seed, float jitter) {
  vec3 Pi = floor(P);
  vec3 Pc = fract(P) - 0.5;
  vec3 ix = cellularWrap(Pi.x + vec3(-1.0, 0.0, 1.0), period.x);
  vec3 hx = cellularPermute(cellularPermute(ix) + cellularWrap(seed, 17.0));
  vec3 iy = cellularWrap(Pi.y + vec3(-1.0, 0.0, 1.0), period.y);
  vec3 iz = cellularWrap(Pi.z + vec3(-1.0, 0.0, 1.0), period.z);
  vec3 hxyBelow = cellularPermute(hx + iy.x);
  vec3 hxyLevel = cellularPermute(hx + iy.y);
  vec3 hxyAbove = cellularPermute(hx + iy.z);
  vec3 d0 = cellularPeriodic3DRow(Pc, hxyBelow, iz.x, -1.0, -1.0, jitter);
  vec3 d1 = cellularPeriodic3DRow(Pc, hxyLevel, iz.x, 0.0, -1.0, jitter);
  vec3 lo = min(d0, d1);
  vec3 hi = max(d0, d1);
  cellularKeepTwo(lo, hi, cellularPeriodic3DRow(Pc, hxyAbove, iz.x, 1.0, -1.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic3DRow(Pc, hxyBelow, iz.y, -1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic3DRow(Pc, hxyLevel, iz.y, 0.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic3DRow(Pc, hxyAbove, iz.y, 1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic3DRow(Pc, hxyBelow, iz.z, -1.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic3DRow(Pc, hxyLevel, iz.z, 0.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellularPeriodic3DRow(Pc, hxyAbove, iz.z, 1.0, 1.0, jitter));
  return cellularMetricDistance(cellularLowestTwo(lo, hi));
}

vec2 cellularPeriodic3D(vec3 P, vec3 period) { return cellularPeriodic3D(P, period, 0.0, 1.0); }

#endif
`;

/** @type {string} GLSL source of `cellularRidged`, self-contained (helpers included, include-guarded). */
export const cellularRidged = /* glsl */ `// webgl-cellular: cellularRidged, a ridged fractal sum of octaves of any cellular function.
//
//   float cellularRidged(vec2 P, float jitter, int octaves, float lacunarity, float gain)
//   float cellularRidged(vec3 P, float jitter, int octaves, float lacunarity, float gain)
//
// Octave k folds the basis value v at P * lacunarity^k into (1 - clamp(v, 0, 1))^2 and
// weights it by gain^k; the sum is divided by the sum of the weights. With the basis F2 - F1
// the ridges are the cell edges; with F1, peaks at the feature points. The basis is
// CELLULAR_FRACTAL_2D / CELLULAR_FRACTAL_3D(P, jitter) (see cellular-fractal.glsl).
// octaves: 1 to CELLULAR_FRACTAL_MAX_OCTAVES (12; fewer than 1 sums one); lacunarity: about 2;
// gain: about 0.5. An integer lacunarity keeps a periodic basis periodic, same period.
// Returns a value in [0, 1]: 1 only where every octave sits on a ridge.
// Cost: octaves times the basis.
// webgl-cellular: the octave loop shared by cellularFbm and cellularRidged.
//
// The basis is a macro so that any function and any mapping of its F1/F2 can be summed;
// define it before the first fractal snippet, once per shader:
//   #define CELLULAR_FRACTAL_2D(P, jitter) (cellular2D(P, jitter).y - cellular2D(P, jitter).x)
// Defaults: cellular2D(P, jitter).x for vec2 points and cellular3D(P, jitter).x for vec3.
// CELLULAR_FRACTAL_MAX_OCTAVES (default 12) bounds the loop, as GLSL ES 1.00 requires.
// webgl-cellular: cellular2D, 2D cellular (Worley) noise over a 3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular2D(vec2 P)                 jitter 1.0
//   vec2 cellular2D(vec2 P, float jitter)   jitter in [0, 1]: 0 is a square grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cell. F1 lies in [0, 1.32): the point of P's own cell is never
// farther. F2 rarely exceeds 1.4.
// Cost: 9 feature points; about half the speed of cellular2x2, three times cellular3D.
// Accuracy: F1 is exact (no feature point outside the 3x3 block can be nearer).
// F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_2D_GLSL
#define CELLULAR_2D_GLSL

// Squared distances from Pf to the feature points of the column of cells at x offset i
// (i in -1, 0, 1; the lanes are the y offsets -1, 0, 1). hx is the column's x hash.
vec3 cellular2DColumn(vec2 Pf, float Piy, float hx, float i, float jitter) {
  vec3 h = cellularPermute(hx + Piy + vec3(-1.0, 0.0, 1.0));
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 dx = Pf.x - (i + 0.5) + jitter * ox;
  vec3 dy = Pf.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  return dx * dx + dy * dy;
}

vec2 cellular2D(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 left = cellular2DColumn(Pf, Pi.y, hx.x, -1.0, jitter);
  vec3 middle = cellular2DColumn(Pf, Pi.y, hx.y, 0.0, jitter);
  vec3 right = cellular2DColumn(Pf, Pi.y, hx.z, 1.0, jitter);
  vec3 lo = min(left, middle);
  vec3 hi = max(left, middle);
  cellularKeepTwo(lo, hi, right);
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular2D(vec2 P) { return cellular2D(P, 1.0); }

#endif
// webgl-cellular: cellular3D, 3D cellular (Worley) noise over a 3x3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular3D(vec3 P)                 jitter 1.0
//   vec2 cellular3D(vec3 P, float jitter)   jitter in [0, 1]: 0 is a cubic grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cube. F1 lies in [0, 1.61): the point of P's own cube is never
// farther; in practice F1 and F2 both stay below about 1.3.
// Cost: 27 feature points; the slowest, about a third of cellular2D, a third of cellular2x2x2.
// Accuracy: F1 is exact (no feature point outside the 3x3x3 block can be nearer).
// F2 can, rarely, miss a point two cells away at jitter near 1.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
#ifndef CELLULAR_3D_GLSL
#define CELLULAR_3D_GLSL

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// row of cubes at offsets (-1..1, j, k); the lanes are the x offsets. hxy is the row's hash.
vec3 cellular3DRow(vec3 Pc, vec3 hxy, float Piz, float j, float k, float jitter) {
  vec3 h = cellularPermute(hxy + Piz + k);
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
  vec3 dx = Pc.x - vec3(-1.0, 0.0, 1.0) + jitter * ox;
  vec3 dy = Pc.y - j + jitter * oy;
  vec3 dz = Pc.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellular3D(vec3 P, float jitter) {
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 hxyBelow = cellularPermute(hx + Pi.y - 1.0);
  vec3 hxyLevel = cellularPermute(hx + Pi.y);
  vec3 hxyAbove = cellularPermute(hx + Pi.y + 1.0);
  vec3 d0 = cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, -1.0, jitter);
  vec3 d1 = cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, -1.0, jitter);
  vec3 lo = min(d0, d1);
  vec3 hi = max(d0, d1);
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, -1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 0.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyBelow, Pi.z, -1.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyLevel, Pi.z, 0.0, 1.0, jitter));
  cellularKeepTwo(lo, hi, cellular3DRow(Pc, hxyAbove, Pi.z, 1.0, 1.0, jitter));
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellular3D(vec3 P) { return cellular3D(P, 1.0); }

#endif
#ifndef CELLULAR_FRACTAL_GLSL
#define CELLULAR_FRACTAL_GLSL

#ifndef CELLULAR_FRACTAL_2D
#define CELLULAR_FRACTAL_2D(P, jitter) cellular2D(P, jitter).x
#endif
#ifndef CELLULAR_FRACTAL_3D
#define CELLULAR_FRACTAL_3D(P, jitter) cellular3D(P, jitter).x
#endif
#ifndef CELLULAR_FRACTAL_MAX_OCTAVES
#define CELLULAR_FRACTAL_MAX_OCTAVES 12
#endif

// A ridged octave folds the basis value v, clamped to [0, 1], into (1 - v)^2: 1 where v
// is 0 (at the feature points for F1, along the edges for F2 - F1), falling off smoothly.
float cellularFractalOctave(float value, bool ridged) {
  float r = 1.0 - clamp(value, 0.0, 1.0);
  return ridged ? r * r : value;
}

// The weighted mean of the octaves: octave k is the basis at P * lacunarity^k with weight
// gain^k. At least one octave is summed.
float cellularFractal(vec2 P, float jitter, int octaves, float lacunarity, float gain, bool ridged) {
  float sum = 0.0;
  float weight = 0.0;
  float amplitude = 1.0;
  vec2 Q = P;
  for (int k = 0; k < CELLULAR_FRACTAL_MAX_OCTAVES; k++) {
    sum += amplitude * cellularFractalOctave(CELLULAR_FRACTAL_2D(Q, jitter), ridged);
    weight += amplitude;
    if (k + 1 >= octaves) break;
    amplitude *= gain;
    Q *= lacunarity;
  }
  return sum / weight;
}

float cellularFractal(vec3 P, float jitter, int octaves, float lacunarity, float gain, bool ridged) {
  float sum = 0.0;
  float weight = 0.0;
  float amplitude = 1.0;
  vec3 Q = P;
  for (int k = 0; k < CELLULAR_FRACTAL_MAX_OCTAVES; k++) {
    sum += amplitude * cellularFractalOctave(CELLULAR_FRACTAL_3D(Q, jitter), ridged);
    weight += amplitude;
    if (k + 1 >= octaves) break;
    amplitude *= gain;
    Q *= lacunarity;
  }
  return sum / weight;
}

#endif
#ifndef CELLULAR_RIDGED_GLSL
#define CELLULAR_RIDGED_GLSL

float cellularRidged(vec2 P, float jitter, int octaves, float lacunarity, float gain) {
  return cellularFractal(P, jitter, octaves, lacunarity, gain, true);
}

float cellularRidged(vec3 P, float jitter, int octaves, float lacunarity, float gain) {
  return cellularFractal(P, jitter, octaves, lacunarity, gain, true);
}

#endif
`;

/** @type {string} GLSL source of `cellularSlice2D`, self-contained (helpers included, include-guarded). */
export const cellularSlice2D = /* glsl */ `// webgl-cellular: cellularSlice2D, 2D cellular noise that looks like a slice of 3D noise.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): "with the addition of a z
// displacement for each feature point", a 2D search can mimic a planar slice of the 3D
// field without the cost of a 3D search. MIT. Written anew here.
//
//   vec2 cellularSlice2D(vec2 P)                 jitter 1.0
//   vec2 cellularSlice2D(vec2 P, float jitter)   jitter in [0, 1]
//
// Each feature point of cellular2D's 3x3 search also sits jitter * oz off the plane of P,
// oz in {+-1/12, +-3/12, +-5/12} taken from the cell's hash as cellular3D takes its z offset
// (so never in the plane). Returns vec2(F1, F2), 3D distances from P to the nearest and
// second-nearest of those points: no cell reaches F1 = 0 at its centre, and cells differ
// in how dark their centres are, as in a slice through cellular3D.
// F1 lies in [jitter / 12, about 1.2], F2 in [F1, about 1.5] (the largest over 400,000
// random points: 1.16 and 1.43).
// Cost: 9 feature points, cellular2D plus one multiply-add per point; against cellular3D's
// 27 (README: measured speed).
// Accuracy: F1 and F2 can miss a point two cells away, rarely (README: how often).
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
// webgl-cellular: the incomplete min/max network that keeps the two smallest values.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = min(hi, max(lo, d));
  lo = min(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = min(lo.x, lo.y);
  float b = max(lo.x, lo.y);
  float second = min(b, max(a, lo.z));
  return vec2(min(a, lo.z), min(second, min(min(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = min(d.xy, d.zw);
  vec2 hi = max(d.xy, d.zw);
  return vec2(min(lo.x, lo.y), min(max(lo.x, lo.y), min(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = min(hi.xy, hi.zw);
  return vec2(f.x, min(f.y, min(h.x, h.y)));
}

#endif
#ifndef CELLULAR_SLICE_2D_GLSL
#define CELLULAR_SLICE_2D_GLSL

// Squared 3D distances from (Pf, 0) to the feature points of the column of cells at x
// offset i (lanes: the y offsets -1, 0, 1). hx is the column's x hash.
vec3 cellularSlice2DColumn(vec2 Pf, float Piy, float hx, float i, float jitter) {
  vec3 h = cellularPermute(hx + Piy + vec3(-1.0, 0.0, 1.0));
  vec3 ox = fract(h * (1.0 / 7.0)) - (3.0 / 7.0);
  vec3 oy = cellularMod7(floor(h * (1.0 / 7.0))) * (1.0 / 7.0) - (3.0 / 7.0);
  vec3 oz = floor(h * (1.0 / 49.0)) * (1.0 / 6.0) - (5.0 / 12.0);
  vec3 dx = Pf.x - (i + 0.5) + jitter * ox;
  vec3 dy = Pf.y - vec3(-0.5, 0.5, 1.5) + jitter * oy;
  vec3 dz = jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

vec2 cellularSlice2D(vec2 P, float jitter) {
  vec2 Pi = cellularMod289(floor(P));
  vec2 Pf = fract(P);
  vec3 hx = cellularPermute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 left = cellularSlice2DColumn(Pf, Pi.y, hx.x, -1.0, jitter);
  vec3 middle = cellularSlice2DColumn(Pf, Pi.y, hx.y, 0.0, jitter);
  vec3 right = cellularSlice2DColumn(Pf, Pi.y, hx.z, 1.0, jitter);
  vec3 lo = min(left, middle);
  vec3 hi = max(left, middle);
  cellularKeepTwo(lo, hi, right);
  return sqrt(cellularLowestTwo(lo, hi));
}

vec2 cellularSlice2D(vec2 P) { return cellularSlice2D(P, 1.0); }

#endif
`;

/** @type {Record<string, string>} Program templates used by the WebGL2 helpers (internal). */
export const programTemplates = {
  "color.glsl": /* glsl */ `// The colour stage, CELLULAR_COLOR(value) for render.frag and snippet.frag: the tone, then a
// ramp. Before this come tone.glsl, one ramp-*.glsl and #defines of CELLULAR_RAMP (the ramp
// function's name), CELLULAR_CONTRAST and CELLULAR_INVERT (uniforms in the renderer,
// numbers in a snippet).
#define CELLULAR_COLOR(value) vec4(CELLULAR_RAMP(cellularTone(value, CELLULAR_CONTRAST, CELLULAR_INVERT)), 1.0)
`,
  "fullscreen.vert": /* glsl */ `// One triangle that covers the viewport, made from gl_VertexID alone: no buffers.
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  gl_Position = vec4(corner * 4.0 - 1.0, 0.0, 1.0);
}
`,
  "outputs.glsl": /* glsl */ `// Output mappings of a cellular function's result to the one value a view shows. Each
// mapping is overloaded for the result types it can read (src/variants.js, results); the
// overloads for a struct exist only when that struct's snippet is in the shader.
float cellularOutputF1(vec2 F) { return F.x; }
float cellularOutputF2(vec2 F) { return F.y; }
float cellularOutputF2MinusF1(vec2 F) { return F.y - F.x; }
float cellularOutputF1TimesF2(vec2 F) { return F.x * F.y; }

float cellularOutputValue(float value) { return value; }

// Lambert shading of the height field F1 lit from the upper left, through its gradient.
float cellularShade(vec2 gradF1) {
  vec3 normal = normalize(vec3(-0.5 * gradF1, 1.0));
  return max(dot(normal, normalize(vec3(-1.0, 1.0, 1.5))), 0.0);
}

#ifdef CELLULAR_2D_CELL_GLSL
float cellularOutputF1(cellularCell2D c) { return c.F.x; }
float cellularOutputF2(cellularCell2D c) { return c.F.y; }
float cellularOutputF2MinusF1(cellularCell2D c) { return c.F.y - c.F.x; }
float cellularOutputF1TimesF2(cellularCell2D c) { return c.F.x * c.F.y; }
float cellularOutputCellValue(cellularCell2D c) { return c.value.x; }
#endif

#ifdef CELLULAR_3D_CELL_GLSL
float cellularOutputF1(cellularCell3D c) { return c.F.x; }
float cellularOutputF2(cellularCell3D c) { return c.F.y; }
float cellularOutputF2MinusF1(cellularCell3D c) { return c.F.y - c.F.x; }
float cellularOutputF1TimesF2(cellularCell3D c) { return c.F.x * c.F.y; }
float cellularOutputCellValue(cellularCell3D c) { return c.value.x; }
#endif

#ifdef CELLULAR_2D_GRAD_GLSL
float cellularOutputF1(cellularGrad2D g) { return g.F.x; }
float cellularOutputF2(cellularGrad2D g) { return g.F.y; }
float cellularOutputF2MinusF1(cellularGrad2D g) { return g.F.y - g.F.x; }
float cellularOutputF1TimesF2(cellularGrad2D g) { return g.F.x * g.F.y; }
float cellularOutputShaded(cellularGrad2D g) { return cellularShade(g.gradF1); }
#endif

#ifdef CELLULAR_3D_GRAD_GLSL
float cellularOutputF1(cellularGrad3D g) { return g.F.x; }
float cellularOutputF2(cellularGrad3D g) { return g.F.y; }
float cellularOutputF2MinusF1(cellularGrad3D g) { return g.F.y - g.F.x; }
float cellularOutputF1TimesF2(cellularGrad3D g) { return g.F.x * g.F.y; }
// The view is a z slice, so the shading reads the in-plane part of the gradient.
float cellularOutputShaded(cellularGrad3D g) { return cellularShade(g.gradF1.xy); }
#endif
`,
  "parameters.glsl": /* glsl */ `// Uniforms of the configurable functions and of the fractal sums. A program that does not
// use one leaves it out: an unused uniform costs nothing.
uniform vec3 u_period;
uniform float u_seed;
uniform int u_octaves;
uniform float u_lacunarity;
uniform float u_gain;
`,
  "ramp-grey.glsl": /* glsl */ `// The grey ramp: t in [0, 1] to the grey of that level, black to white.
#ifndef CELLULAR_RAMP_GREY_GLSL
#define CELLULAR_RAMP_GREY_GLSL

vec3 cellularRampGrey(float t) { return vec3(clamp(t, 0.0, 1.0)); }

#endif
`,
  "ramp-inferno.glsl": /* glsl */ `// The inferno colour ramp: t in [0, 1] to an sRGB colour, dark to light.
// Colours: matplotlib's inferno (Stéfan van der Walt, Nathaniel Smith; CC0), read from its
// 256 entries at t = 0, 1/16, ..., 1 and linearly interpolated between them.
// Piecewise-linear colour ramps: 17 evenly spaced stops, t = 0, 1/16, ..., 1.
#ifndef CELLULAR_RAMP_STOPS_GLSL
#define CELLULAR_RAMP_STOPS_GLSL
#define CELLULAR_RAMP_STOPS 17

// The colour at t, clamped to [0, 1], between the two stops around it.
vec3 cellularRampStops(vec3 stops[CELLULAR_RAMP_STOPS], float t) {
  float x = clamp(t, 0.0, 1.0) * float(CELLULAR_RAMP_STOPS - 1);
  int i = min(int(x), CELLULAR_RAMP_STOPS - 2);
  return mix(stops[i], stops[i + 1], x - float(i));
}

#endif
#ifndef CELLULAR_RAMP_INFERNO_GLSL
#define CELLULAR_RAMP_INFERNO_GLSL

const vec3 cellularInfernoStops[CELLULAR_RAMP_STOPS] = vec3[](
  vec3(0.0000, 0.0000, 0.0157),
  vec3(0.0431, 0.0275, 0.1412),
  vec3(0.1294, 0.0471, 0.2902),
  vec3(0.2392, 0.0353, 0.3961),
  vec3(0.3412, 0.0627, 0.4314),
  vec3(0.4431, 0.0980, 0.4314),
  vec3(0.5412, 0.1333, 0.4157),
  vec3(0.6392, 0.1725, 0.3804),
  vec3(0.7373, 0.2157, 0.3294),
  vec3(0.8235, 0.2745, 0.2667),
  vec3(0.8941, 0.3529, 0.1922),
  vec3(0.9451, 0.4510, 0.1137),
  vec3(0.9765, 0.5569, 0.0353),
  vec3(0.9882, 0.6745, 0.0667),
  vec3(0.9765, 0.7961, 0.2078),
  vec3(0.9490, 0.9176, 0.4118),
  vec3(0.9882, 1.0000, 0.6431)
);

vec3 cellularRampInferno(float t) { return cellularRampStops(cellularInfernoStops, t); }

#endif
`,
  "ramp-magma.glsl": /* glsl */ `// The magma colour ramp: t in [0, 1] to an sRGB colour, dark to light.
// Colours: matplotlib's magma (Stéfan van der Walt, Nathaniel Smith; CC0), read from its
// 256 entries at t = 0, 1/16, ..., 1 and linearly interpolated between them.
// Piecewise-linear colour ramps: 17 evenly spaced stops, t = 0, 1/16, ..., 1.
#ifndef CELLULAR_RAMP_STOPS_GLSL
#define CELLULAR_RAMP_STOPS_GLSL
#define CELLULAR_RAMP_STOPS 17

// The colour at t, clamped to [0, 1], between the two stops around it.
vec3 cellularRampStops(vec3 stops[CELLULAR_RAMP_STOPS], float t) {
  float x = clamp(t, 0.0, 1.0) * float(CELLULAR_RAMP_STOPS - 1);
  int i = min(int(x), CELLULAR_RAMP_STOPS - 2);
  return mix(stops[i], stops[i + 1], x - float(i));
}

#endif
#ifndef CELLULAR_RAMP_MAGMA_GLSL
#define CELLULAR_RAMP_MAGMA_GLSL

const vec3 cellularMagmaStops[CELLULAR_RAMP_STOPS] = vec3[](
  vec3(0.0000, 0.0000, 0.0157),
  vec3(0.0392, 0.0314, 0.1333),
  vec3(0.1137, 0.0667, 0.2784),
  vec3(0.2118, 0.0627, 0.4196),
  vec3(0.3176, 0.0706, 0.4863),
  vec3(0.4157, 0.1098, 0.5059),
  vec3(0.5137, 0.1490, 0.5059),
  vec3(0.6118, 0.1804, 0.4980),
  vec3(0.7176, 0.2157, 0.4745),
  vec3(0.8157, 0.2549, 0.4353),
  vec3(0.9059, 0.3216, 0.3882),
  vec3(0.9608, 0.4196, 0.3608),
  vec3(0.9882, 0.5373, 0.3804),
  vec3(0.9961, 0.6549, 0.4471),
  vec3(0.9961, 0.7686, 0.5333),
  vec3(0.9922, 0.8863, 0.6392),
  vec3(0.9882, 0.9922, 0.7490)
);

vec3 cellularRampMagma(float t) { return cellularRampStops(cellularMagmaStops, t); }

#endif
`,
  "ramp-plasma.glsl": /* glsl */ `// The plasma colour ramp: t in [0, 1] to an sRGB colour, dark to light.
// Colours: matplotlib's plasma (Stéfan van der Walt, Nathaniel Smith; CC0), read from its
// 256 entries at t = 0, 1/16, ..., 1 and linearly interpolated between them.
// Piecewise-linear colour ramps: 17 evenly spaced stops, t = 0, 1/16, ..., 1.
#ifndef CELLULAR_RAMP_STOPS_GLSL
#define CELLULAR_RAMP_STOPS_GLSL
#define CELLULAR_RAMP_STOPS 17

// The colour at t, clamped to [0, 1], between the two stops around it.
vec3 cellularRampStops(vec3 stops[CELLULAR_RAMP_STOPS], float t) {
  float x = clamp(t, 0.0, 1.0) * float(CELLULAR_RAMP_STOPS - 1);
  int i = min(int(x), CELLULAR_RAMP_STOPS - 2);
  return mix(stops[i], stops[i + 1], x - float(i));
}

#endif
#ifndef CELLULAR_RAMP_PLASMA_GLSL
#define CELLULAR_RAMP_PLASMA_GLSL

const vec3 cellularPlasmaStops[CELLULAR_RAMP_STOPS] = vec3[](
  vec3(0.0510, 0.0314, 0.5294),
  vec3(0.1922, 0.0196, 0.5922),
  vec3(0.2980, 0.0078, 0.6314),
  vec3(0.4000, 0.0000, 0.6549),
  vec3(0.4941, 0.0118, 0.6588),
  vec3(0.5843, 0.0667, 0.6314),
  vec3(0.6667, 0.1373, 0.5843),
  vec3(0.7373, 0.2078, 0.5294),
  vec3(0.8000, 0.2784, 0.4706),
  vec3(0.8549, 0.3529, 0.4157),
  vec3(0.9020, 0.4235, 0.3608),
  vec3(0.9412, 0.5020, 0.3059),
  vec3(0.9725, 0.5843, 0.2510),
  vec3(0.9922, 0.6745, 0.2000),
  vec3(0.9922, 0.7725, 0.1529),
  vec3(0.9725, 0.8745, 0.1451),
  vec3(0.9412, 0.9765, 0.1294)
);

vec3 cellularRampPlasma(float t) { return cellularRampStops(cellularPlasmaStops, t); }

#endif
`,
  "ramp-stops.glsl": /* glsl */ `// Piecewise-linear colour ramps: 17 evenly spaced stops, t = 0, 1/16, ..., 1.
#ifndef CELLULAR_RAMP_STOPS_GLSL
#define CELLULAR_RAMP_STOPS_GLSL
#define CELLULAR_RAMP_STOPS 17

// The colour at t, clamped to [0, 1], between the two stops around it.
vec3 cellularRampStops(vec3 stops[CELLULAR_RAMP_STOPS], float t) {
  float x = clamp(t, 0.0, 1.0) * float(CELLULAR_RAMP_STOPS - 1);
  int i = min(int(x), CELLULAR_RAMP_STOPS - 2);
  return mix(stops[i], stops[i + 1], x - float(i));
}

#endif
`,
  "ramp-viridis.glsl": /* glsl */ `// The viridis colour ramp: t in [0, 1] to an sRGB colour, dark to light.
// Colours: matplotlib's viridis (Stéfan van der Walt, Nathaniel Smith; CC0), read from its
// 256 entries at t = 0, 1/16, ..., 1 and linearly interpolated between them.
// Piecewise-linear colour ramps: 17 evenly spaced stops, t = 0, 1/16, ..., 1.
#ifndef CELLULAR_RAMP_STOPS_GLSL
#define CELLULAR_RAMP_STOPS_GLSL
#define CELLULAR_RAMP_STOPS 17

// The colour at t, clamped to [0, 1], between the two stops around it.
vec3 cellularRampStops(vec3 stops[CELLULAR_RAMP_STOPS], float t) {
  float x = clamp(t, 0.0, 1.0) * float(CELLULAR_RAMP_STOPS - 1);
  int i = min(int(x), CELLULAR_RAMP_STOPS - 2);
  return mix(stops[i], stops[i + 1], x - float(i));
}

#endif
#ifndef CELLULAR_RAMP_VIRIDIS_GLSL
#define CELLULAR_RAMP_VIRIDIS_GLSL

const vec3 cellularViridisStops[CELLULAR_RAMP_STOPS] = vec3[](
  vec3(0.2667, 0.0039, 0.3294),
  vec3(0.2824, 0.0941, 0.4157),
  vec3(0.2784, 0.1765, 0.4824),
  vec3(0.2588, 0.2510, 0.5255),
  vec3(0.2314, 0.3216, 0.5451),
  vec3(0.2000, 0.3882, 0.5529),
  vec3(0.1725, 0.4471, 0.5569),
  vec3(0.1490, 0.5098, 0.5569),
  vec3(0.1294, 0.5686, 0.5490),
  vec3(0.1216, 0.6275, 0.5333),
  vec3(0.1569, 0.6824, 0.5020),
  vec3(0.2471, 0.7373, 0.4510),
  vec3(0.3686, 0.7882, 0.3843),
  vec3(0.5176, 0.8314, 0.2941),
  vec3(0.6784, 0.8627, 0.1882),
  vec3(0.8471, 0.8863, 0.0980),
  vec3(0.9922, 0.9059, 0.1451)
);

vec3 cellularRampViridis(float t) { return cellularRampStops(cellularViridisStops, t); }

#endif
`,
  "render.frag": /* glsl */ `// The fragment shader around one cellular function. The JS helper defines, before this:
//   CELLULAR_VALUE(P, jitter)  the value to show at P, e.g. cellularOutputF1(cellular2D(P, jitter))
//   CELLULAR_3D                when the function takes a vec3
//   CELLULAR_COLOR(value)      optional: the colour of a value; grey by default
// P = gl_FragCoord.xy * u_scale + u_offset, and z = u_z for the 3D functions.
uniform float u_scale;
uniform vec2 u_offset;
uniform float u_jitter;
uniform float u_z;

out vec4 cellularColor;

#ifndef CELLULAR_COLOR
#define CELLULAR_COLOR(value) vec4(vec3(value), 1.0)
#endif

void main() {
  vec2 xy = gl_FragCoord.xy * u_scale + u_offset;
#ifdef CELLULAR_3D
  vec3 P = vec3(xy, u_z);
#else
  vec2 P = xy;
#endif
  cellularColor = CELLULAR_COLOR(CELLULAR_VALUE(P, u_jitter));
}
`,
  "sample.frag": /* glsl */ `// Evaluates one cellular function at points read from an RGBA32F texture, one texel per
// fragment, and writes four floats of its result: part u_part of the packing below, in
// the order of floats in src/variants.js (results). A vec2(F1, F2) is one part,
// vec4(F1, F2, 0, 1). The points reach the function bit for bit, so the GPU and the CPU
// reference see the same float32 inputs. The JS helper defines CELLULAR_FUNCTION and, for
// a vec3 function, CELLULAR_3D. With CELLULAR_CELLS the points are fractions, for the
// entry points that take (ivecN cell, vecN fraction), and two more RGBA32F textures hold
// each int cell as high * 65536 + low: both parts are integers below 2^24, so float32
// carries them exactly (not every implementation uploads an int texture from JS:
// headless-gl takes no Int32Array).
uniform highp sampler2D u_points;
#ifdef CELLULAR_CELLS
uniform highp sampler2D u_cellHigh;
uniform highp sampler2D u_cellLow;
#endif
uniform float u_jitter;
uniform int u_part;

out vec4 cellularColor;

vec4 cellularPart(float value, int part) { return vec4(value, 0.0, 0.0, 1.0); }
vec4 cellularPart(vec2 F, int part) { return vec4(F, 0.0, 1.0); }

#ifdef CELLULAR_2D_CELL_GLSL
vec4 cellularPart(cellularCell2D c, int part) {
  return part == 0 ? vec4(c.F, c.nearest) : vec4(c.second, c.value);
}
#endif

#ifdef CELLULAR_3D_CELL_GLSL
vec4 cellularPart(cellularCell3D c, int part) {
  if (part == 0) return vec4(c.F, c.nearest.xy);
  if (part == 1) return vec4(c.nearest.z, c.second);
  return vec4(c.value, 0.0, 1.0);
}
#endif

#ifdef CELLULAR_2D_GRAD_GLSL
vec4 cellularPart(cellularGrad2D g, int part) {
  return part == 0 ? vec4(g.F, g.gradF1) : vec4(g.gradF2, 0.0, 1.0);
}
#endif

#ifdef CELLULAR_3D_GRAD_GLSL
vec4 cellularPart(cellularGrad3D g, int part) {
  return part == 0 ? vec4(g.F, g.gradF1.xy) : vec4(g.gradF1.z, g.gradF2);
}
#endif

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec4 point = texelFetch(u_points, texel, 0);
#ifdef CELLULAR_CELLS
  ivec4 cell = ivec4(texelFetch(u_cellHigh, texel, 0)) * 65536 + ivec4(texelFetch(u_cellLow, texel, 0));
#ifdef CELLULAR_3D
  cellularColor = cellularPart(CELLULAR_FUNCTION(cell.xyz, point.xyz, u_jitter), u_part);
#else
  cellularColor = cellularPart(CELLULAR_FUNCTION(cell.xy, point.xy, u_jitter), u_part);
#endif
#else
#ifdef CELLULAR_3D
  cellularColor = cellularPart(CELLULAR_FUNCTION(point.xyz, u_jitter), u_part);
#else
  cellularColor = cellularPart(CELLULAR_FUNCTION(point.xy, u_jitter), u_part);
#endif
#endif
}
`,
  "snippet.frag": /* glsl */ `// A stand-alone fragment shader for one view, its numbers written in: what the playground
// copies. Before this come the function, the output mappings, the colour stage, and
// #defines of CELLULAR_VALUE(P, jitter), CELLULAR_3D for a vec3 function, and the view:
// CELLULAR_SCALE (noise units per pixel), CELLULAR_OFFSET (a vec2), CELLULAR_JITTER, CELLULAR_Z.
out vec4 cellularColor;

void main() {
  vec2 xy = gl_FragCoord.xy * CELLULAR_SCALE + CELLULAR_OFFSET;
#ifdef CELLULAR_3D
  vec3 P = vec3(xy, CELLULAR_Z);
#else
  vec2 P = xy;
#endif
  cellularColor = CELLULAR_COLOR(CELLULAR_VALUE(P, CELLULAR_JITTER));
}
`,
  "tone-uniforms.glsl": /* glsl */ `// The tone's numbers as uniforms, for the renderer's colour stage.
uniform float u_contrast;
uniform bool u_invert;
#define CELLULAR_CONTRAST u_contrast
#define CELLULAR_INVERT u_invert
`,
  "tone.glsl": /* glsl */ `// The tone between a value and its colour: contrast about mid-grey, clamped to [0, 1],
// then turned over if asked.
#ifndef CELLULAR_TONE_GLSL
#define CELLULAR_TONE_GLSL

float cellularTone(float value, float contrast, bool invert) {
  float t = clamp((value - 0.5) * contrast + 0.5, 0.0, 1.0);
  return invert ? 1.0 - t : t;
}

#endif
`,
};
