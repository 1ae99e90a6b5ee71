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
