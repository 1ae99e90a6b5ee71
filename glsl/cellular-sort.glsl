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

// Folds one value d into the smallest pair F = (smallest, second-smallest).
void cellularKeepLowest(inout vec2 F, float d) {
  F.y = min(F.y, max(F.x, d));
  F.x = min(F.x, d);
}

#endif
