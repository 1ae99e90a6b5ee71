// webgl-cellular: cellular2x2x2Exact, 3D cellular noise over a 2x2x2 search whose F1 is proven exact.
// Points and hash: Stefan Gustavson, "Cellular noise in GLSL" (2011), MIT. Block choice and
// bound: webgl-cellular. Written anew here.
// The twin of glsl/cellular2x2x2Exact.glsl, operation for operation, so its values are the same.
//
//   fn cellular2x2x2Exact(P: vec3f, jitter: f32) -> vec2f   jitter in [0, 1] (the GLSL default 42/107)
//
// Returns vec2f(F1, F2) over the 8 cubes whose centres surround P: cellular3D's feature points
// (offsets within jitter * (3/7, 3/7, 5/12) of each cube's centre), searched in the 2x2x2
// block picked by the octant of its cube that P lies in. Cost: 8 feature points, as
// cellular2x2x2.
// Accuracy: F1 is proven exact at every jitter; F2 is approximate. Up to 42/107 (about 0.39) the
// block alone holds F1; above, where F1 exceeds the bound of cellular-outside.wgsl, the 56
// cubes around the block are searched too (README, Accuracy: how often). Why the block
// holds F1 up to 42/107: let the offsets be bounded by rx, ry, rz per axis and put the block's
// centres at 0 and 1 on each axis. A cube outside the block lies beyond it on some axis,
// say x <= -1; compare it with the block cube at x = 0 nearest P on y and z. Its squared
// distance exceeds that cube's by at least 1 - 2rx along x and falls short by at most 2ry
// along y and 2rz along z (as in cellular2x2Exact). So the block holds F1 when
// rx + ry + rz <= 1/2: jitter * (3/7 + 3/7 + 5/12) <= 1/2, jitter <= 42/107. Tight, as in 2D.
// Precision: the hash repeats every 289 cells, and fract(P) keeps fewer bits as |P| grows.
#include "cellular-hash.wgsl"
#include "cellular-sort.wgsl"
#include "cellular-point3D.wgsl"
#include "cellular-outside.wgsl"

// Squared distances from Pc (P relative to its cube's centre) to the feature points of the
// layer of block cubes at z offset k; i, j are the lanes' x and y offsets, hxy their hash.
fn cellular2x2x2ExactLayer(Pc: vec3f, hxy: vec4f, i: vec4f, j: vec4f, Piz: f32, k: f32, jitter: f32) -> vec4f {
  let h = cellularPermutev4(hxy + Piz + k);
  let o = cellular3DOffsetsv4(h);
  let ox = o[0];
  let oy = o[1];
  let oz = o[2];
  let dx = Pc.x - i + jitter * ox;
  let dy = Pc.y - j + jitter * oy;
  let dz = Pc.z - k + jitter * oz;
  return dx * dx + dy * dy + dz * dz;
}

fn cellular2x2x2Exact(P: vec3f, jitter: f32) -> vec2f {
  let Pi = cellularMod289v3(floor(P));
  let Pc = fract(P) - 0.5;
  // The block starts one cube down on each axis where P is below its cube's centre.
  let first = step(vec3f(0.0), Pc) - 1.0;
  let i = first.x + vec4f(0.0, 1.0, 0.0, 1.0);
  let j = first.y + vec4f(0.0, 0.0, 1.0, 1.0);
  let hxy = cellularPermutev4(cellularPermutev4(Pi.x + i) + Pi.y + j);
  let near = cellular2x2x2ExactLayer(Pc, hxy, i, j, Pi.z, first.z, jitter);
  let far = cellular2x2x2ExactLayer(Pc, hxy, i, j, Pi.z, first.z + 1.0, jitter);
  var F = cellularLowestTwoPairv4(min(near, far), max(near, far));
  // Above 42/107, where a point of the shell around the block could be nearer than F1, search it.
  let ring = jitter > 42.0 / 107.0 && sqrt(F.x) > cellularOutsideQuadrant3D(Pc, 0.0, jitter);
  for (var n = 0; n < cellularRing(64, ring); n++) {
    let at = cellularBlockCell3D(n, 4) - 1.0; // -1..2: the block is 0..1
    if (ring && (min(min(at.x, at.y), at.z) < 0.0 || max(max(at.x, at.y), at.z) > 1.0)) {
      let d = cellular3DDelta(Pi, Pc, first + at, jitter);
      cellularKeepLowest(&F, d.x * d.x + d.y * d.y + d.z * d.z);
    }
  }
  return sqrt(F);
}
