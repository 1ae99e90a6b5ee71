// webgl-cellular: integer cell indices wrapped into [0, period), for tiling and seeds.
//
// x and period are integers held in floats. floor((x + 0.5) / period) sits at least
// 0.5 / period away from an integer, so the quotient survives a reciprocal or a division
// that is a few ulps off (GPUs differ here), while |x| < 2^20: every GPU and the CPU
// reference then get the same index. Plain x - floor(x / period) * period can be off by a
// whole period when x is a multiple of it.
#ifndef CELLULAR_WRAP_GLSL
#define CELLULAR_WRAP_GLSL

float cellularWrap(float x, float period) { return x - floor((x + 0.5) * (1.0 / period)) * period; }
vec3 cellularWrap(vec3 x, float period) { return x - floor((x + 0.5) * (1.0 / period)) * period; }

#endif
