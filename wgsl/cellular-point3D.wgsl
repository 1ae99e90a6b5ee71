// webgl-cellular: where cellular3D puts the feature point of one cube (WGSL): its hash, its
// offset and P minus the point, with cellular3D's operations, so a distance computed from
// these is the one cellular3D computes, bit for bit. The twin of glsl/cellular-point3D.glsl.
#include "cellular-hash.wgsl"

// The hash cellular3D gives the cube at offset c from the cube Pi = mod289(floor(P)).
fn cellular3DHash(Pi: vec3f, c: vec3f) -> f32 {
  return cellularPermute(cellularPermute(cellularPermute(Pi.x + c.x) + Pi.y + c.y) + Pi.z + c.z);
}

// The feature points' offsets from their cube centres, before jitter, for the hashes h, lane
// by lane, as the columns x, y, z: the GLSL twin's operations, floor(h / 49) taken as
// floor(floor(h / 7) / 7) (the same values for every hash: the proof is in
// glsl/cellular-point3D.glsl).
fn cellular3DOffsetsv3(h: vec3f) -> mat3x3f {
  let hk = h * (1.0 / 7.0);
  let q = floor(hk);
  let layer = floor(q * (1.0 / 7.0));
  return mat3x3f(fract(hk) - (3.0 / 7.0), (q - layer * 7.0) * (1.0 / 7.0) - (3.0 / 7.0), layer * (1.0 / 6.0) - (5.0 / 12.0));
}

fn cellular3DOffsetsv4(h: vec4f) -> mat3x4f {
  let hk = h * (1.0 / 7.0);
  let q = floor(hk);
  let layer = floor(q * (1.0 / 7.0));
  return mat3x4f(fract(hk) - (3.0 / 7.0), (q - layer * 7.0) * (1.0 / 7.0) - (3.0 / 7.0), layer * (1.0 / 6.0) - (5.0 / 12.0));
}

// The same for one hash.
fn cellular3DOffset(h: f32) -> vec3f {
  let hk = h * (1.0 / 7.0);
  let q = floor(hk);
  let layer = floor(q * (1.0 / 7.0));
  return vec3f(fract(hk) - (3.0 / 7.0), (q - layer * 7.0) * (1.0 / 7.0) - (3.0 / 7.0), layer * (1.0 / 6.0) - (5.0 / 12.0));
}

// P minus the feature point of the cube at offset c, with the operations of cellular3D.
fn cellular3DDelta(Pi: vec3f, Pc: vec3f, c: vec3f, jitter: f32) -> vec3f {
  return Pc - c + jitter * cellular3DOffset(cellular3DHash(Pi, c));
}
