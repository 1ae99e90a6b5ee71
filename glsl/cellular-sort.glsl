// webgl-cellular: the incomplete min/max network that keeps the two smallest distances.
// Idea: Stefan Gustavson, "Cellular noise in GLSL" (2011): min and max instead of
// compare-and-swap, and no full sort. Written anew here.
//
// Each lane of a (lo, hi) pair holds the smallest and second-smallest value seen in
// that lane. Folding in a vector costs three min/max; values that can no longer be F1
// or F2 are dropped instead of sorted. Only the last step works across lanes.
#include "cellular-nearer.glsl"
#ifndef CELLULAR_SORT_GLSL
#define CELLULAR_SORT_GLSL

// Folds d into the per-lane smallest pair (lo, hi).
void cellularKeepTwo(inout vec3 lo, inout vec3 hi, vec3 d) {
  hi = cellularNearer(hi, cellularFarther(lo, d));
  lo = cellularNearer(lo, d);
}

// The smallest and second-smallest of the three lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec3 lo, vec3 hi) {
  float a = cellularNearer(lo.x, lo.y);
  float b = cellularFarther(lo.x, lo.y);
  float second = cellularNearer(b, cellularFarther(a, lo.z));
  return vec2(cellularNearer(a, lo.z), cellularNearer(second, cellularNearer(cellularNearer(hi.x, hi.y), hi.z)));
}

// The smallest and second-smallest of the four lanes of d.
vec2 cellularLowestTwo(vec4 d) {
  vec2 lo = cellularNearer(d.xy, d.zw);
  vec2 hi = cellularFarther(d.xy, d.zw);
  return vec2(cellularNearer(lo.x, lo.y), cellularNearer(cellularFarther(lo.x, lo.y), cellularNearer(hi.x, hi.y)));
}

// The smallest and second-smallest of the four lanes of lo, and of every lane of hi.
vec2 cellularLowestTwo(vec4 lo, vec4 hi) {
  vec2 f = cellularLowestTwo(lo);
  vec2 h = cellularNearer(hi.xy, hi.zw);
  return vec2(f.x, cellularNearer(f.y, cellularNearer(h.x, h.y)));
}

// Folds one value d into the smallest pair F = (smallest, second-smallest).
void cellularKeepLowest(inout vec2 F, float d) {
  F.y = cellularNearer(F.y, cellularFarther(F.x, d));
  F.x = cellularNearer(F.x, d);
}

#endif
