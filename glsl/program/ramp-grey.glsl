// The grey ramp: t in [0, 1] to the grey of that level, black to white.
#ifndef CELLULAR_RAMP_GREY_GLSL
#define CELLULAR_RAMP_GREY_GLSL

vec3 cellularRampGrey(float t) { return vec3(clamp(t, 0.0, 1.0)); }

#endif
