// webgl-cellular: how near P any feature point outside a search block can be, so that a
// search can tell, from its F1, whether a point outside could be nearer, and add a ring of
// cells only then. Used by the functions proven exact in F1 at every jitter.
//
// Every feature point lies within jitter * 3/7 of its cell's anchor on each axis (5/12 on z,
// less). A point is at least as far from P, in every metric here, as along any one axis.
// The bounds give up 1/1024 of a cell, far more than the float32 rounding of them and of the
// distances they are compared with (a few parts in 10^7), so "F1 <= bound" in float32
// proves that no point outside is nearer. Pc is fract(P) - 0.5, P relative to its cell's centre.
#ifndef CELLULAR_OUTSIDE_GLSL
#define CELLULAR_OUTSIDE_GLSL

// A loop over a ring runs CELLULAR_RING(count, taken) times: not at all where the ring is
// not taken. With a run-time trip count, a GPU, or a SIMD software renderer that runs both
// sides of a branch under a mask, skips the loop for a whole group of pixels at the cost of
// one test. GLSL ES 1.00 allows only constant trip counts: there each pass tests "taken".
#if __VERSION__ >= 300
#define CELLULAR_RING(count, taken) ((taken) ? (count) : 0)
#else
#define CELLULAR_RING(count, taken) (count)
#endif

// A loop over at most "most" cells that needs the first "count" of them runs
// CELLULAR_TRIPS(most, count) times, and its body tests n < count: GLSL ES 1.00 runs all.
#if __VERSION__ >= 300
#define CELLULAR_TRIPS(most, count) (count)
#else
#define CELLULAR_TRIPS(most, count) (most)
#endif

// The offset, 0 to side - 1 per axis, of the n-th cell of a side^2 (side^3) block, in the
// order of the searches' nested loops and of the CPU reference: x, then y in 2D; z, then y,
// then x in 3D.
vec2 cellularBlockCell2D(int n, int side) {
  int x = n / side;
  return vec2(float(x), float(n - side * x));
}

vec3 cellularBlockCell3D(int n, int side) {
  int row = n / side;
  int z = row / side;
  return vec3(float(n - side * row), float(row - side * z), float(z));
}

// 4D: w, then z, then y, then x.
vec4 cellularBlockCell4D(int n, int side) {
  int row = n / side;
  int layer = row / side;
  int w = layer / side;
  return vec4(float(n - side * row), float(row - side * layer), float(layer - side * w), float(w));
}

// The 3x3 (3x3x3) block around P's cell, grown by "rings" rings: the anchors outside it are
// at least 2 + rings - |Pc| away on every axis, so on the axis P leans farthest on, that.
float cellularOutsideBlock(vec2 Pc, float rings, float jitter) {
  return (rings + (2.0 - 1.0 / 1024.0)) - jitter * (3.0 / 7.0) - max(abs(Pc.x), abs(Pc.y));
}

float cellularOutsideBlock(vec3 Pc, float rings, float jitter) {
  return (rings + (2.0 - 1.0 / 1024.0)) - jitter * (3.0 / 7.0) - max(max(abs(Pc.x), abs(Pc.y)), abs(Pc.z));
}

float cellularOutsideBlock(vec4 Pc, float rings, float jitter) {
  vec4 a = abs(Pc);
  return (rings + (2.0 - 1.0 / 1024.0)) - jitter * (3.0 / 7.0) - max(max(a.x, a.y), max(a.z, a.w));
}

// The same bound side by side: the anchors beyond the block's face on the low side of an
// axis are at least 2 + Pc away on that axis, those beyond the high side 2 - Pc. The least
// of these is cellularOutsideBlock's bound with no rings.
vec2 cellularOutsideBelow(vec2 Pc, float jitter) { return ((2.0 - 1.0 / 1024.0) - jitter * (3.0 / 7.0)) + Pc; }
vec2 cellularOutsideAbove(vec2 Pc, float jitter) { return ((2.0 - 1.0 / 1024.0) - jitter * (3.0 / 7.0)) - Pc; }
vec3 cellularOutsideBelow(vec3 Pc, float jitter) { return ((2.0 - 1.0 / 1024.0) - jitter * (3.0 / 7.0)) + Pc; }
vec3 cellularOutsideAbove(vec3 Pc, float jitter) { return ((2.0 - 1.0 / 1024.0) - jitter * (3.0 / 7.0)) - Pc; }

// The 2x2 (2x2x2) block picked by P's quadrant (octant), grown by "rings" rings: on each
// axis P lies between the block's two anchors, |Pc| from the nearer, so the anchors outside
// are at least 1 + rings + |Pc| away; on the axis P leans least on, that.
float cellularOutsideQuadrant(vec2 Pc, float rings, float jitter) {
  return (rings + (1.0 - 1.0 / 1024.0)) - jitter * (3.0 / 7.0) + min(abs(Pc.x), abs(Pc.y));
}

float cellularOutsideQuadrant(vec3 Pc, float rings, float jitter) {
  return (rings + (1.0 - 1.0 / 1024.0)) - jitter * (3.0 / 7.0) + min(min(abs(Pc.x), abs(Pc.y)), abs(Pc.z));
}

#endif
