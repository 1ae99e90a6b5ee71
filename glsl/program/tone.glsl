// The tone between a value and its colour: contrast about mid-grey, clamped to [0, 1],
// then turned over if asked.
#ifndef CELLULAR_TONE_GLSL
#define CELLULAR_TONE_GLSL

float cellularTone(float value, float contrast, bool invert) {
  float t = clamp((value - 0.5) * contrast + 0.5, 0.0, 1.0);
  return invert ? 1.0 - t : t;
}

#endif
