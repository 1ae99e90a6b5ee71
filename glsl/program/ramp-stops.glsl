// Piecewise-linear colour ramps: 17 evenly spaced stops, t = 0, 1/16, ..., 1.
#ifndef CELLULAR_RAMP_STOPS_GLSL
#define CELLULAR_RAMP_STOPS_GLSL
#define CELLULAR_RAMP_STOPS 17

// The colour at t, clamped to [0, 1], between the two stops around it.
vec3 cellularRampStops(vec3 stops[CELLULAR_RAMP_STOPS], float t) {
  float x = clamp(t, 0.0, 1.0) * float(CELLULAR_RAMP_STOPS - 1);
  int i = min(int(x), CELLULAR_RAMP_STOPS - 2);
  return mix(stops[i], stops[i + 1], x - float(i));
}

#endif
