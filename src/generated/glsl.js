// Generated from glsl/ by `npm run build:glsl`. Do not edit: edit glsl/ and rebuild.

/** GLSL source of `cellular2D`, self-contained (helpers included, include-guarded). */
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

/** GLSL source of `cellular2x2`, self-contained (helpers included, include-guarded). */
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

/** GLSL source of `cellular2x2x2`, self-contained (helpers included, include-guarded). */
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

/** GLSL source of `cellular3D`, self-contained (helpers included, include-guarded). */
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

/** Program templates used by the WebGL2 helpers (internal). */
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
  "outputs.glsl": /* glsl */ `// Output mappings of F = vec2(F1, F2) to the one value a view shows.
float cellularOutputF1(vec2 F) { return F.x; }
float cellularOutputF2(vec2 F) { return F.y; }
float cellularOutputF2MinusF1(vec2 F) { return F.y - F.x; }
float cellularOutputF1TimesF2(vec2 F) { return F.x * F.y; }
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
