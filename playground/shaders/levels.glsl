// The playground's levels, for a copied snippet: the value moved and scaled so that
// CELLULAR_LEVEL_LOW shows as the ramp's first colour and LOW + 1 / CELLULAR_LEVEL_SCALE as
// its last, before the tone. Inserted after CELLULAR_VALUE(P, jitter) and the two defines.
#ifdef CELLULAR_3D
float cellularUnlevelled(vec3 P, float jitter) { return CELLULAR_VALUE(P, jitter); }
#else
float cellularUnlevelled(vec2 P, float jitter) { return CELLULAR_VALUE(P, jitter); }
#endif
#undef CELLULAR_VALUE
#define CELLULAR_VALUE(P, jitter) ((cellularUnlevelled(P, jitter) - CELLULAR_LEVEL_LOW) * CELLULAR_LEVEL_SCALE)
