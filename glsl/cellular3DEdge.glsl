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
// b's plane is at least (|b - P| - F1) / 2 from P, so cubes whose points are all at least r
// from P can lower the edge only where F1 + 2 edge > r. The 3x3x3 block around P is
// searched always, from the first pass's own deltas. The shell 2 cubes away is searched face
// by face (6 slabs of 5x5 cubes, its edges twice), nearest face first, as far as the last
// face whose bound F1 + 2 edge exceeds: a face's points are all at least its bound of
// cellular-outside.glsl (cellularOutsideBelow/Above, along its axis alone) from P. That
// bound gives up 1/1024, far more than the rounding of F1, edge and a plane distance (below
// 1e-5 each), so where the test fails each of the face's plane distances is above edge in
// float32 too, and min would have left edge as it was, bit for bit; edge is tested after
// the block and only falls after, so this holds for the final edge. A point 3 cubes away is
// at least 2.5 - 3/7 jitter from P, so once F1 + 2 edge is below that the 5x5x5 cubes
// around P hold the answer. Otherwise (rare: test/edge.test.js prints how near its points
// come) the shell 3 cubes away is searched too; 4 away (3.07 from P) never counts:
// F1 + 2 edge is at most 2R - F1 (R = 1.60, the farthest P is from its point) and at most
// 3 F1 + 2.21 (the point of a cube beside a's is within 2.21 of a), the lesser <= 2.96.
// That test is made after the 3x3x3 block, where the CPU reference makes it after the
// 5x5x5 (either edge is at least the final one): this searches the shell 3 away wherever
// the CPU does, and where it alone does, each of that shell's plane distances is at least
// the CPU's edge less rounding, so the two agree to rounding.
// Cost: cellular3D's 27 points and 26 planes from them, each with a normalize; then one pass
// of a loop's body (a SIMD renderer runs it once even where no pixel of a group enters it),
// and 25 more points and planes a face of the shell 2 away where a face can count: the
// costliest function here.
#include "cellular-nearest3D.glsl"
#ifndef CELLULAR_3D_EDGE_GLSL
#define CELLULAR_3D_EDGE_GLSL

// P's distance to the bisecting plane of a and b, each P minus its point.
float cellular3DBisector(vec3 a, vec3 b) {
  return dot(0.5 * (a + b), normalize(b - a));
}

// Lowers edge to P's distance to the bisecting plane of a and the point of cube c.
void cellular3DEdgeFold(inout float edge, vec3 a, vec3 Pi, vec3 Pc, vec3 c, float jitter) {
  edge = min(edge, cellular3DBisector(a, cellular3DDelta(Pi, Pc, c, jitter)));
}

// Lowers edge to P's distance to the bisecting planes of a and each point of a row of the
// block (P minus the points: dx, dy, dz; block indices base to base + 2) but the one at first.
void cellular3DEdgeRow(inout float edge, vec3 a, vec3 dx, vec3 dy, vec3 dz, float base, float first) {
  edge = base == first ? edge : min(edge, cellular3DBisector(a, vec3(dx.x, dy.x, dz.x)));
  edge = base + 1.0 == first ? edge : min(edge, cellular3DBisector(a, vec3(dx.y, dy.y, dz.y)));
  edge = base + 2.0 == first ? edge : min(edge, cellular3DBisector(a, vec3(dx.z, dy.z, dz.z)));
}

// The faces of the shell 2 cubes around P's cube, nearest P first: face f < 3 is the nearer
// face of the axis of rank f (the axis P leans farthest along first), face 5 - f the
// farther. Each face is a 5x5 slab, so the six hold the shell, edges twice (min does not
// mind). A face's points are at least its bound from P along its axis. Returns how many
// cubes, face after face in that order, hold every face whose points can count; axis and
// sign say for each face the axis (0, 1, 2) and the side (-1, 1).
int cellular3DShell2Faces(vec3 Pc, float reach, float jitter, out vec3 nearAxis, out vec3 nearSign) {
  vec3 below = cellularOutsideBelow(Pc, jitter);
  vec3 above = cellularOutsideAbove(Pc, jitter);
  vec3 nearBound = min(below, above);
  vec3 farBound = max(below, above);
  // Ranks by nearBound, ties to the earlier axis: a permutation of 0, 1, 2.
  vec3 rank = vec3(float(nearBound.y < nearBound.x) + float(nearBound.z < nearBound.x),
                   float(nearBound.x <= nearBound.y) + float(nearBound.z < nearBound.y),
                   float(nearBound.x <= nearBound.z) + float(nearBound.y <= nearBound.z));
  vec3 side = vec3(Pc.x > 0.0 ? 1.0 : -1.0, Pc.y > 0.0 ? 1.0 : -1.0, Pc.z > 0.0 ? 1.0 : -1.0);
  vec3 bound = vec3(0.0); // the nearer faces' bounds, by rank
  vec3 far = vec3(0.0);   // the farther faces' bounds, by rank
  for (int f = 0; f < 3; f++) {
    float q = float(f);
    nearAxis[f] = rank.x == q ? 0.0 : rank.y == q ? 1.0 : 2.0;
    nearSign[f] = rank.x == q ? side.x : rank.y == q ? side.y : side.z;
    bound[f] = rank.x == q ? nearBound.x : rank.y == q ? nearBound.y : nearBound.z;
    far[f] = rank.x == q ? farBound.x : rank.y == q ? farBound.y : farBound.z;
  }
  // Up to the last face needed (faces 3, 4, 5 are the farther of ranks 2, 1, 0), so every
  // needed face is in, sorted or not.
  return reach > far.x ? 150 : reach > far.y ? 125 : reach > far.z ? 100
       : reach > bound.z ? 75 : reach > bound.y ? 50 : reach > bound.x ? 25 : 0;
}

// The cube offset of index t (< 25) of the face 2 cubes from P's cube along axis, on side sign.
vec3 cellular3DFaceCube(float axis, float sign, float t) {
  float u = floor((t + 0.5) * 0.2);
  vec2 uv = vec2(u, t - 5.0 * u) - 2.0;
  float w = 2.0 * sign;
  return axis == 0.0 ? vec3(w, uv) : axis == 1.0 ? vec3(uv.x, w, uv.y) : vec3(uv, w);
}

float cellular3DEdge(vec3 P, float jitter) {
  vec3 dx[9];
  vec3 dy[9];
  vec3 dz[9];
  cellular3DBlockDeltas(P, jitter, dx, dy, dz);
  vec3 rows[9];
  cellular3DBlockDistances(dx, dy, dz, rows);
  vec3 c1;
  vec3 c2;
  float F1 = sqrt(cellular3DNearestOfBlock(P, jitter, rows, c1, c2).x);
  vec3 Pi = cellularMod289(floor(P));
  vec3 Pc = fract(P) - 0.5;
  vec3 a = cellular3DDelta(Pi, Pc, c1, jitter);
  // The block's points, from the first pass's deltas (cellular3DDelta's operations, so the
  // same values); a's own cube, where it is in the block (0 / 0 there), is passed over.
  vec3 at = c1 + 1.0;
  float first = max(max(abs(c1.x), abs(c1.y)), abs(c1.z)) <= 1.0 ? 9.0 * at.z + 3.0 * at.y + at.x : -1.0;
  float edge = 100.0; // above any distance to a bisector
  // Written out row by row: a loop of this size stays a loop, indexing the arrays in memory.
  cellular3DEdgeRow(edge, a, dx[0], dy[0], dz[0], 0.0, first);
  cellular3DEdgeRow(edge, a, dx[1], dy[1], dz[1], 3.0, first);
  cellular3DEdgeRow(edge, a, dx[2], dy[2], dz[2], 6.0, first);
  cellular3DEdgeRow(edge, a, dx[3], dy[3], dz[3], 9.0, first);
  cellular3DEdgeRow(edge, a, dx[4], dy[4], dz[4], 12.0, first);
  cellular3DEdgeRow(edge, a, dx[5], dy[5], dz[5], 15.0, first);
  cellular3DEdgeRow(edge, a, dx[6], dy[6], dz[6], 18.0, first);
  cellular3DEdgeRow(edge, a, dx[7], dy[7], dz[7], 21.0, first);
  cellular3DEdgeRow(edge, a, dx[8], dy[8], dz[8], 24.0, first);
  // The shells 2 and 3 cubes away, each only where it can count (see the header), in one
  // loop: on a SIMD renderer a loop costs one masked pass of its body even where no pixel of
  // a group enters it. Its run-time trip count takes the shell 2 away face by face, nearest
  // first, as far as the last face that can count, and all of it and the shell 3 away
  // (its 7x7x7 block, less the 5x5x5 inside) where that can count.
  vec3 faceAxis;
  vec3 faceSign;
  int count = cellular3DShell2Faces(Pc, F1 + 2.0 * edge, jitter, faceAxis, faceSign);
  bool shell3 = F1 + 2.0 * edge > 2.5 - (3.0 / 7.0) * jitter;
  count = shell3 ? 150 + 343 : count;
  for (int n = 0; n < CELLULAR_TRIPS(493, count); n++) {
    float m = float(n);
    float f = floor((m + 0.5) * (1.0 / 25.0));
    float q = f < 3.0 ? f : 5.0 - f;
    float axis = q == 0.0 ? faceAxis.x : q == 1.0 ? faceAxis.y : faceAxis.z;
    float sign = q == 0.0 ? faceSign.x : q == 1.0 ? faceSign.y : faceSign.z;
    vec3 c = n < 150 ? cellular3DFaceCube(axis, f < 3.0 ? sign : -sign, m - 25.0 * f) : cellularBlockCell3D(n - 150, 7) - 3.0;
    if (n < count && (n < 150 || max(abs(c.x), max(abs(c.y), abs(c.z))) == 3.0)) cellular3DEdgeFold(edge, a, Pi, Pc, c, jitter);
  }
  // Each bisector distance is >= 0 for the true nearest point; this takes off rounding's -1e-8 on a border.
  return max(edge, 0.0);
}

float cellular3DEdge(vec3 P) { return cellular3DEdge(P, 1.0); }

#endif
