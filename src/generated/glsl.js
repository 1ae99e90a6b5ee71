// Generated from glsl/ by `npm run build:glsl`. Do not edit: edit glsl/ and rebuild.

/** @type {string} GLSL source of `cellular2D`, self-contained (helpers included, include-guarded). */
export const cellular2D = /* glsl */ `// webgl-cellular: cellular2D, 2D cellular (Worley) noise over a 3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular2D(vec2 P)                 jitter 1.0
//   vec2 cellular2D(vec2 P, float jitter)   jitter in [0, 1]: 0 is a square grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cell. F1 lies in [0, about 1.3], F2 in [F1, about 1.6].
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

vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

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

vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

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
// Accuracy: F1 is almost always right; F2 is wrong more often, less so at lower jitter.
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

vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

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

/** @type {string} GLSL source of `cellular3D`, self-contained (helpers included, include-guarded). */
export const cellular3D = /* glsl */ `// webgl-cellular: cellular3D, 3D cellular (Worley) noise over a 3x3x3 cell search.
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   vec2 cellular3D(vec3 P)                 jitter 1.0
//   vec2 cellular3D(vec3 P, float jitter)   jitter in [0, 1]: 0 is a cubic grid of points
//
// Returns vec2(F1, F2): the distances from P to the nearest and second-nearest feature
// point, one point per unit cube. F1 lies in [0, about 1.5], F2 in [F1, about 1.8].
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

vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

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

/** @type {Record<string, string>} Program templates used by the WebGL2 helpers (internal). */
export const programTemplates = {
  "fullscreen.vert": /* glsl */ `// One triangle that covers the viewport, made from gl_VertexID alone: no buffers.
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  gl_Position = vec4(corner * 4.0 - 1.0, 0.0, 1.0);
}
`,
  "outputs.glsl": /* glsl */ `// Output mappings of F = vec2(F1, F2) to the one value a view shows.
float cellularOutputF1(vec2 F) { return F.x; }
float cellularOutputF2(vec2 F) { return F.y; }
float cellularOutputF2MinusF1(vec2 F) { return F.y - F.x; }
float cellularOutputF1TimesF2(vec2 F) { return F.x * F.y; }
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
// fragment, and writes vec4(F1, F2, 0, 1). The points reach the function bit for bit, so
// the GPU and the CPU reference see the same float32 inputs. The JS helper defines
// CELLULAR_FUNCTION and, for a vec3 function, CELLULAR_3D.
uniform highp sampler2D u_points;
uniform float u_jitter;

out vec4 cellularColor;

void main() {
  vec4 point = texelFetch(u_points, ivec2(gl_FragCoord.xy), 0);
#ifdef CELLULAR_3D
  vec2 F = CELLULAR_FUNCTION(point.xyz, u_jitter);
#else
  vec2 F = CELLULAR_FUNCTION(point.xy, u_jitter);
#endif
  cellularColor = vec4(F, 0.0, 1.0);
}
`,
};
