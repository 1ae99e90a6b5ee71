// webgl-cellular: permutation-polynomial hash shared by the cellular functions.
// Algorithm: Ian McEwan and Stefan Gustavson (webgl-noise, MIT). Written anew here.
//
// The hash is the polynomial (34x + 10)x taken mod 289. Every value stays an integer
// below 2^24, so float32 evaluates it exactly on every GPU and on the CPU alike.
// Divisions are multiplications by the constant reciprocal, exactly as the reference.
#ifndef CELLULAR_HASH_GLSL
#define CELLULAR_HASH_GLSL

float cellularMod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 cellularMod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 cellularMod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 cellularMod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }

float cellularMod7(float x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 cellularMod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec4 cellularMod7(vec4 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }

float cellularPermute(float x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec3 cellularPermute(vec3 x) { return cellularMod289((34.0 * x + 10.0) * x); }
vec4 cellularPermute(vec4 x) { return cellularMod289((34.0 * x + 10.0) * x); }

#endif
