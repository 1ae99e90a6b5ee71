// The colour stage, CELLULAR_COLOR(value) for render.frag and snippet.frag: the tone, then a
// ramp. Before this come tone.glsl, one ramp-*.glsl and #defines of CELLULAR_RAMP (the ramp
// function's name), CELLULAR_CONTRAST and CELLULAR_INVERT (uniforms in the renderer,
// numbers in a snippet).
#define CELLULAR_COLOR(value) vec4(CELLULAR_RAMP(cellularTone(value, CELLULAR_CONTRAST, CELLULAR_INVERT)), 1.0)
