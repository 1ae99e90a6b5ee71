// The plasma colour ramp: t in [0, 1] to an sRGB colour, dark to light.
// Colours: matplotlib's plasma (Stéfan van der Walt, Nathaniel Smith; CC0), read from its
// 256 entries at t = 0, 1/16, ..., 1 and linearly interpolated between them.
#include "program/ramp-stops.glsl"
#ifndef CELLULAR_RAMP_PLASMA_GLSL
#define CELLULAR_RAMP_PLASMA_GLSL

const vec3 cellularPlasmaStops[CELLULAR_RAMP_STOPS] = vec3[](
  vec3(0.0510, 0.0314, 0.5294),
  vec3(0.1922, 0.0196, 0.5922),
  vec3(0.2980, 0.0078, 0.6314),
  vec3(0.4000, 0.0000, 0.6549),
  vec3(0.4941, 0.0118, 0.6588),
  vec3(0.5843, 0.0667, 0.6314),
  vec3(0.6667, 0.1373, 0.5843),
  vec3(0.7373, 0.2078, 0.5294),
  vec3(0.8000, 0.2784, 0.4706),
  vec3(0.8549, 0.3529, 0.4157),
  vec3(0.9020, 0.4235, 0.3608),
  vec3(0.9412, 0.5020, 0.3059),
  vec3(0.9725, 0.5843, 0.2510),
  vec3(0.9922, 0.6745, 0.2000),
  vec3(0.9922, 0.7725, 0.1529),
  vec3(0.9725, 0.8745, 0.1451),
  vec3(0.9412, 0.9765, 0.1294)
);

vec3 cellularRampPlasma(float t) { return cellularRampStops(cellularPlasmaStops, t); }

#endif
