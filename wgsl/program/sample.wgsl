// Evaluates one cellular function at points read from a storage buffer, one invocation a
// point, and writes the floats of its result (src/results.js's layout) to another: the
// points reach the function bit for bit, so the GPU and the CPU reference see the same f32
// inputs. The JS helper (src/webgpu/sampler.js) replaces CELLULAR_POINT (the point, or
// the cell and fraction, read at index n), CELLULAR_CALL (the function called on it, the
// metric and Minkowski exponent of a configurable function written in) and CELLULAR_STORE
// (one line per float of the result r). The points come in rows of rowLength invocations: a dispatch has at most
// 65535 workgroups a dimension.
struct CellularSampleParams {
  period: vec3f,
  jitter: f32,
  count: u32,
  seed: f32,
  rowLength: u32,
  smoothness: f32, // smooth F1's parameter
  intSeed: i32, // the integer-hash functions' int32 seed (their Seeded forms)
  periodW: f32, // the 4D functions' w period
}

@group(0) @binding(0) var<storage, read> cellularPoints: array<f32>;
@group(0) @binding(1) var<storage, read> cellularCells: array<i32>;
@group(0) @binding(2) var<storage, read_write> cellularOut: array<f32>;
@group(0) @binding(3) var<uniform> cellularParams: CellularSampleParams;

@compute @workgroup_size(64)
fn cellularSampleMain(@builtin(global_invocation_id) id: vec3u) {
  let n = id.x + id.y * cellularParams.rowLength;
  if (n >= cellularParams.count) { return; }
  let jitter = cellularParams.jitter;
  let period = cellularParams.period;
  let seed = cellularParams.seed;
  let intSeed = cellularParams.intSeed;
  CELLULAR_POINT
  let r = CELLULAR_CALL;
  CELLULAR_STORE
}
