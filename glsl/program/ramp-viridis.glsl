// The viridis colour ramp: t in [0, 1] to an sRGB colour, dark to light.
// Colours: matplotlib's viridis (Stéfan van der Walt, Nathaniel Smith; CC0), read from its
// 256 entries at t = 0, 1/16, ..., 1 and linearly interpolated between them.
#include "program/ramp-stops.glsl"
#ifndef CELLULAR_RAMP_VIRIDIS_GLSL
#define CELLULAR_RAMP_VIRIDIS_GLSL

const vec3 cellularViridisStops[CELLULAR_RAMP_STOPS] = vec3[](
  vec3(0.2667, 0.0039, 0.3294),
  vec3(0.2824, 0.0941, 0.4157),
  vec3(0.2784, 0.1765, 0.4824),
  vec3(0.2588, 0.2510, 0.5255),
  vec3(0.2314, 0.3216, 0.5451),
  vec3(0.2000, 0.3882, 0.5529),
  vec3(0.1725, 0.4471, 0.5569),
  vec3(0.1490, 0.5098, 0.5569),
  vec3(0.1294, 0.5686, 0.5490),
  vec3(0.1216, 0.6275, 0.5333),
  vec3(0.1569, 0.6824, 0.5020),
  vec3(0.2471, 0.7373, 0.4510),
  vec3(0.3686, 0.7882, 0.3843),
  vec3(0.5176, 0.8314, 0.2941),
  vec3(0.6784, 0.8627, 0.1882),
  vec3(0.8471, 0.8863, 0.0980),
  vec3(0.9922, 0.9059, 0.1451)
);

vec3 cellularRampViridis(float t) { return cellularRampStops(cellularViridisStops, t); }

#endif
