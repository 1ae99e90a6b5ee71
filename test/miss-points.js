// Points where a search block misses the nearest feature point at jitter 1, kept for the
// regression tests (known-misses.test.js on the CPU, exact-rings.test.js on the GPU). The
// first came from an independent float64 brute force; the cellular3D ones from the period
// walk's random points in flagged cells (bench/period-walk.js); the others from random
// points near the block's faces (4 * 10^7 of them for cellular2DInt), where a block first misses.

/** cellular3D's points at jitter 1: [P, F1 of the 3x3x3 block, true F1], as float32. */
export const MISSES_3D = [
  // From the independent check: the true F1 comes from the cube at offset (-2, 0, 0).
  [[56.01984405517578, 66.118560791015625, 99.85386657714844], 1.1019075, 1.100376],
  [[329.0513916015625, 615.1688232421875, 1152.18505859375], 1.1699197, 1.125615],
  [[329.0498962402344, 751.1552124023438, 948.247802734375], 1.156861, 1.1228819],
  [[329.0052185058594, 717.0576171875, 999.2275390625], 1.1213899, 1.088218],
];

/** Integer-hash and 2x2 Exact points at jitter 1, with the F1 of the block alone and the true F1. */
export const MISSES_BEYOND_BLOCK = [
  ['cellular2DInt', { cell: [-841220263, 293161120], fraction: [0.993475616, 0.112638317] }, 1.1013139, 1.0838423],
  ['cellular2DInt', { cell: [1600736191, 1226296909], fraction: [0.9949181079864502, 0.9116992354393005] }, 1.1140413, 1.1071682],
  ['cellular2DInt', { cell: [-16841093, 1786484955], fraction: [0.13793140649795532, 0.9823700189590454] }, 1.1501225, 1.1252383],
  ['cellular2x2Exact', [191.63587951660156, 73.51160430908203], 0.7157934, 0.6523769],
  ['cellular2x2Exact', [35.52305221557617, 221.2254180908203], 0.7883964, 0.6548302],
  ['cellular2x2x2Exact', [226.40533447265625, 265.529541015625, 168.70774841308594], 0.725107, 0.6580731],
  ['cellular2x2x2Exact', [17.49102020263672, 215.648681640625, 131.39669799804688], 0.8247245, 0.6596246],
  ['cellular2x2ExactInt', { cell: [1943019360, 74979391], fraction: [0.7177401781082153, 0.5015764832496643] }, 0.6831778, 0.6147901],
  ['cellular2x2x2ExactInt', { cell: [-1150182735, 1587736172, 931287358], fraction: [0.394695907831192, 0.5216726064682007, 0.7838879227638245] }, 0.8672059, 0.7825902],
];
