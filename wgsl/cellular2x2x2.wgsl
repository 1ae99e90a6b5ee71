// webgl-cellular: cellular2x2x2, fast 3D cellular (Worley) noise over a 2x2x2 cell search (WGSL).
// Algorithm: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Written anew here.
//
//   fn cellular2x2x2(P: vec3f, jitter: f32) -> vec2f   jitter in [0, 1] (the GLSL default 0.8)
//
// Returns vec2f(F1, F2): distances from P to the nearest and second-nearest feature point
// among the 8 cubes around P. F1 lies in [0, about 1.3].
// Cost: 8 feature points; about three times the speed of cellular3D, near cellular2D.
// Accuracy: the twin of glsl/cellular2x2x2.glsl, operation for operation. F1 is almost
// always right, proven exact for jitter <= 42/107 (the argument is in
// glsl/cellular2x2x2Exact.glsl), and exact up to 0.415 by an exhaustive walk over the hash's
// period (README, Accuracy). F2 is wrong more often, less so at lower jitter.
// Feature points sit around each cube's lower corner, not its centre.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
#include "cellular-hash.wgsl"
#include "cellular-point3D.wgsl"
#include "cellular-sort.wgsl"

// Squared distances from Pf to the feature points of the layer of cubes at z offset k,
// whose hashes are h; the lanes are the cubes (0,0), (1,0), (0,1), (1,1).
fn cellular2x2x2Layer(Pf: vec3f, h: vec4f, k: f32, jitter: f32) -> vec4f {
  let o = cellular3DOffsetsv4(h);
  let ox = o[0];
  let oy = o[1];
  let oz = o[2];
  let dx = Pf.x - vec4f(0.0, 1.0, 0.0, 1.0) + jitter * ox;
  let dy = Pf.y - vec4f(0.0, 0.0, 1.0, 1.0) + jitter * oy;
  let dz = Pf.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

fn cellular2x2x2(P: vec3f, jitter: f32) -> vec2f {
  let Pi = cellularMod289v3(floor(P));
  let Pf = fract(P);
  var hxy = cellularPermutev4(Pi.x + vec4f(0.0, 1.0, 0.0, 1.0));
  hxy = cellularPermutev4(hxy + Pi.y + vec4f(0.0, 0.0, 1.0, 1.0));
  // Both layers' hashes before any distance, as in the GLSL twin (same values).
  let hNear = cellularPermutev4(hxy + Pi.z + 0.0);
  let hFar = cellularPermutev4(hxy + Pi.z + 1.0);
  let near = cellular2x2x2Layer(Pf, hNear, 0.0, jitter);
  let far = cellular2x2x2Layer(Pf, hFar, 1.0, jitter);
  return sqrt(cellularLowestTwoPairv4(min(near, far), max(near, far)));
}
