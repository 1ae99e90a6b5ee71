// webgl-cellular: the distance metric of the configurable functions, chosen at compile time.
//
// Define CELLULAR_METRIC before the first configurable snippet to pick one metric for the
// whole shader (4D adds |dw| to each): CELLULAR_EUCLIDEAN (the default), CELLULAR_MANHATTAN (|dx| + |dy| + |dz|)
// CELLULAR_CHEBYSHEV (max of |dx|, |dy|, |dz|) or CELLULAR_MINKOWSKI ((|dx|^p + |dy|^p +
// |dz|^p)^(1/p), p = CELLULAR_MINKOWSKI_EXPONENT, 3.0 unless defined: a float in [1, 64];
// 1 is Manhattan, 2 Euclidean, and it tends to Chebyshev as p grows). The plain functions
// ignore it. Euclidean distances are kept squared until the two smallest are known, so it
// costs two square roots per call, as in the plain functions; Manhattan and Chebyshev need
// none; Minkowski costs three (2D), four (3D) or five (4D) pow per point and one division per axis.
#ifndef CELLULAR_METRIC_GLSL
#define CELLULAR_METRIC_GLSL

#define CELLULAR_EUCLIDEAN 0
#define CELLULAR_MANHATTAN 1
#define CELLULAR_CHEBYSHEV 2
#define CELLULAR_MINKOWSKI 3
#ifndef CELLULAR_METRIC
#define CELLULAR_METRIC CELLULAR_EUCLIDEAN
#endif
#ifndef CELLULAR_MINKOWSKI_EXPONENT
#define CELLULAR_MINKOWSKI_EXPONENT 3.0
#endif

// The Minkowski distance of the lanes' (ax, ay, az), all >= 0: each relative to the largest,
// so that no power of a small distance underflows (the largest term is 1, the sum in [1, 3]).
// The floor keeps 0 / 0 out where P sits on a point; there all terms are 0 and so is the result.
vec3 cellularMinkowski(vec3 ax, vec3 ay, vec3 az) {
  vec3 m = max(max(max(ax, ay), az), vec3(1e-30));
  vec3 p = vec3(CELLULAR_MINKOWSKI_EXPONENT);
  return m * pow(pow(ax / m, p) + pow(ay / m, p) + pow(az / m, p), 1.0 / p);
}

vec3 cellularMinkowski(vec3 ax, vec3 ay, vec3 az, vec3 aw) {
  vec3 m = max(max(max(ax, ay), max(az, aw)), vec3(1e-30));
  vec3 p = vec3(CELLULAR_MINKOWSKI_EXPONENT);
  return m * pow(pow(ax / m, p) + pow(ay / m, p) + pow(az / m, p) + pow(aw / m, p), 1.0 / p);
}

vec3 cellularMinkowski(vec3 ax, vec3 ay) {
  vec3 m = max(max(ax, ay), vec3(1e-30));
  vec3 p = vec3(CELLULAR_MINKOWSKI_EXPONENT);
  return m * pow(pow(ax / m, p) + pow(ay / m, p), 1.0 / p);
}

// What the search compares per lane: the squared Euclidean distance, or the distance itself.
vec3 cellularMetric(vec3 dx, vec3 dy) {
#if CELLULAR_METRIC == CELLULAR_MANHATTAN
  return abs(dx) + abs(dy);
#elif CELLULAR_METRIC == CELLULAR_CHEBYSHEV
  return max(abs(dx), abs(dy));
#elif CELLULAR_METRIC == CELLULAR_MINKOWSKI
  return cellularMinkowski(abs(dx), abs(dy));
#else
  return dx * dx + dy * dy;
#endif
}

vec3 cellularMetric(vec3 dx, vec3 dy, vec3 dz) {
#if CELLULAR_METRIC == CELLULAR_MANHATTAN
  return abs(dx) + abs(dy) + abs(dz);
#elif CELLULAR_METRIC == CELLULAR_CHEBYSHEV
  return max(max(abs(dx), abs(dy)), abs(dz));
#elif CELLULAR_METRIC == CELLULAR_MINKOWSKI
  return cellularMinkowski(abs(dx), abs(dy), abs(dz));
#else
  return dx * dx + dy * dy + dz * dz;
#endif
}

vec3 cellularMetric(vec3 dx, vec3 dy, vec3 dz, vec3 dw) {
#if CELLULAR_METRIC == CELLULAR_MANHATTAN
  return abs(dx) + abs(dy) + abs(dz) + abs(dw);
#elif CELLULAR_METRIC == CELLULAR_CHEBYSHEV
  return max(max(abs(dx), abs(dy)), max(abs(dz), abs(dw)));
#elif CELLULAR_METRIC == CELLULAR_MINKOWSKI
  return cellularMinkowski(abs(dx), abs(dy), abs(dz), abs(dw));
#else
  return dx * dx + dy * dy + dz * dz + dw * dw;
#endif
}

// Turns the two smallest compared values into distances.
vec2 cellularMetricDistance(vec2 compared) {
#if CELLULAR_METRIC != CELLULAR_EUCLIDEAN
  return compared;
#else
  return sqrt(compared);
#endif
}

#endif
