// webgl-cellular: where cellular4D puts the feature point of one cell (WGSL): its hash, its
// offset and the squared distance from P, with cellular4D's operations, so the ring of cells
// two away is measured as the rows measure the block. The twin of glsl/cellular-point4D.glsl.
#include "cellular-hash.wgsl"
#include "cellular-point3D.wgsl"

// The hash cellular4D gives the cell at offset c from the cell Pi = mod289(floor(P)).
fn cellular4DHash(Pi: vec4f, c: vec4f) -> f32 {
  return cellularPermute(cellularPermute(cellularPermute(cellularPermute(Pi.x + c.x) + Pi.y + c.y) + Pi.z + c.z) + Pi.w + c.w);
}

// The feature point's offset from its cell centre, before jitter, for the hash h: x, y, z
// as in cellular3D, w from the hash permuted once more.
fn cellular4DOffset(h: f32) -> vec4f {
  return vec4f(cellular3DOffset(h), fract(cellularPermute(h) * (1.0 / 7.0)) - (3.0 / 7.0));
}

// The squared distance from P to the feature point of the cell at offset c.
fn cellular4DPointDistance(Pi: vec4f, Pc: vec4f, c: vec4f, jitter: f32) -> f32 {
  let d = Pc - c + jitter * cellular4DOffset(cellular4DHash(Pi, c));
  return d.x * d.x + d.y * d.y + d.z * d.z + d.w * d.w;
}
