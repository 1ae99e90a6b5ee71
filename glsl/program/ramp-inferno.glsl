// The inferno colour ramp: t in [0, 1] to an sRGB colour, dark to light.
// Colours: matplotlib's inferno (Stéfan van der Walt, Nathaniel Smith; CC0), read from its
// 256 entries at t = 0, 1/16, ..., 1 and linearly interpolated between them.
#include "program/ramp-stops.glsl"
#ifndef CELLULAR_RAMP_INFERNO_GLSL
#define CELLULAR_RAMP_INFERNO_GLSL

const vec3 cellularInfernoStops[CELLULAR_RAMP_STOPS] = vec3[](
  vec3(0.0000, 0.0000, 0.0157),
  vec3(0.0431, 0.0275, 0.1412),
  vec3(0.1294, 0.0471, 0.2902),
  vec3(0.2392, 0.0353, 0.3961),
  vec3(0.3412, 0.0627, 0.4314),
  vec3(0.4431, 0.0980, 0.4314),
  vec3(0.5412, 0.1333, 0.4157),
  vec3(0.6392, 0.1725, 0.3804),
  vec3(0.7373, 0.2157, 0.3294),
  vec3(0.8235, 0.2745, 0.2667),
  vec3(0.8941, 0.3529, 0.1922),
  vec3(0.9451, 0.4510, 0.1137),
  vec3(0.9765, 0.5569, 0.0353),
  vec3(0.9882, 0.6745, 0.0667),
  vec3(0.9765, 0.7961, 0.2078),
  vec3(0.9490, 0.9176, 0.4118),
  vec3(0.9882, 1.0000, 0.6431)
);

vec3 cellularRampInferno(float t) { return cellularRampStops(cellularInfernoStops, t); }

#endif
