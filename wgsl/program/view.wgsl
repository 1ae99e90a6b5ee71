// The per-draw numbers of the WebGPU renderer and bake, one uniform buffer: the view, the
// colour stage's tone and the features' parameters. height is the target's height in
// pixels: WebGPU counts rows from the top, the library from the bottom (P = pixel centre
// x scale + offset, as in WebGL2). w is the 4D functions' fourth coordinate; intSeed the
// integer-hash functions' int32 seed (their Seeded forms), seed the configurable ones'. src/webgpu/render-sources.js writes the buffer (viewData)
// and, for a stand-alone module, replaces the binding line with a constant (viewWgsl).
struct CellularView {
  offset: vec2f,
  scale: f32,
  jitter: f32,
  z: f32,
  height: f32,
  contrast: f32,
  invert: u32,
  period: vec3f,
  seed: f32,
  octaves: i32,
  lacunarity: f32,
  gain: f32,
  smoothness: f32, // smooth F1's parameter
  w: f32,
  intSeed: i32,
  periodW: f32, // the 4D configurable function's w period
}
@group(0) @binding(0) var<uniform> cellularView: CellularView;
