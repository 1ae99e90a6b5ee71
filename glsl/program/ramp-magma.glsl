// The magma colour ramp: t in [0, 1] to an sRGB colour, dark to light.
// Colours: matplotlib's magma (Stéfan van der Walt, Nathaniel Smith; CC0), read from its
// 256 entries at t = 0, 1/16, ..., 1 and linearly interpolated between them.
#include "program/ramp-stops.glsl"
#ifndef CELLULAR_RAMP_MAGMA_GLSL
#define CELLULAR_RAMP_MAGMA_GLSL

const vec3 cellularMagmaStops[CELLULAR_RAMP_STOPS] = vec3[](
  vec3(0.0000, 0.0000, 0.0157),
  vec3(0.0392, 0.0314, 0.1333),
  vec3(0.1137, 0.0667, 0.2784),
  vec3(0.2118, 0.0627, 0.4196),
  vec3(0.3176, 0.0706, 0.4863),
  vec3(0.4157, 0.1098, 0.5059),
  vec3(0.5137, 0.1490, 0.5059),
  vec3(0.6118, 0.1804, 0.4980),
  vec3(0.7176, 0.2157, 0.4745),
  vec3(0.8157, 0.2549, 0.4353),
  vec3(0.9059, 0.3216, 0.3882),
  vec3(0.9608, 0.4196, 0.3608),
  vec3(0.9882, 0.5373, 0.3804),
  vec3(0.9961, 0.6549, 0.4471),
  vec3(0.9961, 0.7686, 0.5333),
  vec3(0.9922, 0.8863, 0.6392),
  vec3(0.9882, 0.9922, 0.7490)
);

vec3 cellularRampMagma(float t) { return cellularRampStops(cellularMagmaStops, t); }

#endif
