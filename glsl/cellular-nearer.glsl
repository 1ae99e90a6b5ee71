// webgl-cellular: the lesser and the greater of two distances, for the sorting networks.
//
// A distance is never negative: a sum of squares or of absolute values, their maximum, or
// a Minkowski root of them (cellular-metric.glsl: a positive factor times a power of a sum
// of powers) is +0 or more, never -0 (x * x and |x| are +0 at x = -0, +0 + +0 is +0, and a
// power of +0 is +0). The bits of floats of sign 0, read as integers, order as the floats
// do (IEEE 754 puts the exponent above the mantissa for this), so the integer min and max
// of the bits pick the very floats that float min and max pick: the same values, bit for
// bit. The reason is speed: llvmpipe (Mesa's software renderer) builds a float min or max
// from the x86 min, a NaN test and a select (so that a NaN yields the other operand), an
// integer one from one instruction; a GPU runs either as one. In K mode cellular3D runs
// 1.12x faster on llvmpipe. GLSL ES 1.00 has no bit casts: there these are float min and max.
#ifndef CELLULAR_NEARER_GLSL
#define CELLULAR_NEARER_GLSL

#if __VERSION__ >= 300
#define CELLULAR_NEARER(a, b) intBitsToFloat(min(floatBitsToInt(a), floatBitsToInt(b)))
#define CELLULAR_FARTHER(a, b) intBitsToFloat(max(floatBitsToInt(a), floatBitsToInt(b)))
#else
#define CELLULAR_NEARER(a, b) min(a, b)
#define CELLULAR_FARTHER(a, b) max(a, b)
#endif

float cellularNearer(float a, float b) { return CELLULAR_NEARER(a, b); }
vec2 cellularNearer(vec2 a, vec2 b) { return CELLULAR_NEARER(a, b); }
vec3 cellularNearer(vec3 a, vec3 b) { return CELLULAR_NEARER(a, b); }
vec4 cellularNearer(vec4 a, vec4 b) { return CELLULAR_NEARER(a, b); }
float cellularFarther(float a, float b) { return CELLULAR_FARTHER(a, b); }
vec2 cellularFarther(vec2 a, vec2 b) { return CELLULAR_FARTHER(a, b); }
vec3 cellularFarther(vec3 a, vec3 b) { return CELLULAR_FARTHER(a, b); }
vec4 cellularFarther(vec4 a, vec4 b) { return CELLULAR_FARTHER(a, b); }

#endif
