// webgl-cellular: the distance metric of the configurable functions (WGSL). The twin of
// glsl/cellular-metric.glsl; WGSL has no preprocessor, so the metric is an argument of the
// functions, one of the constants below, and Minkowski's exponent p (GLSL's
// CELLULAR_MINKOWSKI_EXPONENT) the argument after it: a float in [1, 64], read only under
// CELLULAR_MINKOWSKI (1 is Manhattan, 2 Euclidean, and it tends to Chebyshev as p grows).
// Pass constants: a compiler then drops the other branches, as the GLSL macro does.
// Euclidean distances are kept squared until the two smallest are known, so it costs two
// square roots per call, as in the plain functions; Manhattan and Chebyshev need none;
// Minkowski costs three (2D), four (3D) or five (4D) pow per point and one division per axis.

const CELLULAR_EUCLIDEAN: u32 = 0u;
const CELLULAR_MANHATTAN: u32 = 1u; // |dx| + |dy| + |dz|
const CELLULAR_CHEBYSHEV: u32 = 2u; // max of |dx|, |dy|, |dz|
const CELLULAR_MINKOWSKI: u32 = 3u; // (|dx|^p + |dy|^p + |dz|^p)^(1/p)

// The Minkowski distance of the lanes' (ax, ay, az), all >= 0: each relative to the largest,
// so that no power of a small distance underflows (the largest term is 1, the sum in [1, 3]).
// The floor keeps 0 / 0 out where P sits on a point; there all terms are 0 and so is the result.
fn cellularMinkowski3D(ax: vec3f, ay: vec3f, az: vec3f, exponent: f32) -> vec3f {
  let m = max(max(max(ax, ay), az), vec3f(1e-30));
  let p = vec3f(exponent);
  return m * pow(pow(ax / m, p) + pow(ay / m, p) + pow(az / m, p), 1.0 / p);
}

fn cellularMinkowski4D(ax: vec3f, ay: vec3f, az: vec3f, aw: vec3f, exponent: f32) -> vec3f {
  let m = max(max(max(ax, ay), max(az, aw)), vec3f(1e-30));
  let p = vec3f(exponent);
  return m * pow(pow(ax / m, p) + pow(ay / m, p) + pow(az / m, p) + pow(aw / m, p), 1.0 / p);
}

fn cellularMinkowski2D(ax: vec3f, ay: vec3f, exponent: f32) -> vec3f {
  let m = max(max(ax, ay), vec3f(1e-30));
  let p = vec3f(exponent);
  return m * pow(pow(ax / m, p) + pow(ay / m, p), 1.0 / p);
}

// What the search compares per lane: the squared Euclidean distance, or the distance itself.
fn cellularMetric2D(dx: vec3f, dy: vec3f, metric: u32, exponent: f32) -> vec3f {
  if (metric == CELLULAR_MANHATTAN) { return abs(dx) + abs(dy); }
  if (metric == CELLULAR_CHEBYSHEV) { return max(abs(dx), abs(dy)); }
  if (metric == CELLULAR_MINKOWSKI) { return cellularMinkowski2D(abs(dx), abs(dy), exponent); }
  return dx * dx + dy * dy;
}

fn cellularMetric3D(dx: vec3f, dy: vec3f, dz: vec3f, metric: u32, exponent: f32) -> vec3f {
  if (metric == CELLULAR_MANHATTAN) { return abs(dx) + abs(dy) + abs(dz); }
  if (metric == CELLULAR_CHEBYSHEV) { return max(max(abs(dx), abs(dy)), abs(dz)); }
  if (metric == CELLULAR_MINKOWSKI) { return cellularMinkowski3D(abs(dx), abs(dy), abs(dz), exponent); }
  return dx * dx + dy * dy + dz * dz;
}

fn cellularMetric4D(dx: vec3f, dy: vec3f, dz: vec3f, dw: vec3f, metric: u32, exponent: f32) -> vec3f {
  if (metric == CELLULAR_MANHATTAN) { return abs(dx) + abs(dy) + abs(dz) + abs(dw); }
  if (metric == CELLULAR_CHEBYSHEV) { return max(max(abs(dx), abs(dy)), max(abs(dz), abs(dw))); }
  if (metric == CELLULAR_MINKOWSKI) { return cellularMinkowski4D(abs(dx), abs(dy), abs(dz), abs(dw), exponent); }
  return dx * dx + dy * dy + dz * dz + dw * dw;
}

// Turns the two smallest compared values into distances.
fn cellularMetricDistance(compared: vec2f, metric: u32) -> vec2f {
  if (metric == CELLULAR_EUCLIDEAN) { return sqrt(compared); }
  return compared;
}
