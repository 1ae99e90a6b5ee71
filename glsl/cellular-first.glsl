// webgl-cellular: which cell of a search gives a distance the min/max network found, so a
// search that must name its nearest cells keeps no cell per candidate while it searches.
//
// The network returns the smallest and second-smallest of the squared distances exactly (a
// min or max returns one of its operands), so each equals some candidate's distance bit for
// bit. The nearest cell is the first candidate, in the search's order, whose distance equals
// F1^2; the second is the first whose distance equals F2^2, or where F2 = F1 the second
// whose distance equals F1^2. That is what a fold with strict comparisons (if d < F1 ...
// else if d < F2) keeps: the first two of the candidates stably sorted by distance, ties
// going to the earlier.
#ifndef CELLULAR_FIRST_GLSL
#define CELLULAR_FIRST_GLSL

// Scanning a search's candidates from the last to the first: the index of the earliest whose
// distance is d among the three lanes of v (indices base to base + 2) and those after
// them (found: the answer among those, or none).
float cellularFirstLane(vec3 v, float d, float base, float found) {
  found = v.z == d ? base + 2.0 : found;
  found = v.y == d ? base + 1.0 : found;
  return v.x == d ? base : found;
}

// The same scan keeping the earliest two indices whose distance is d, in found.x and found.y.
vec2 cellularFirstTwoLanes(vec3 v, float d, float base, vec2 found) {
  found = v.z == d ? vec2(base + 2.0, found.x) : found;
  found = v.y == d ? vec2(base + 1.0, found.x) : found;
  return v.x == d ? vec2(base, found.x) : found;
}

// The second cell from the scans for F1^2 (first) and for F2^2 (the earliest two): the
// earliest at F2^2, or, where F2 ties F1, the one after the earliest.
float cellularSecondCell(vec2 dist, vec2 atSecond) {
  return dist.y == dist.x ? atSecond.y : atSecond.x;
}

#endif
