// The playground's domain warp: a stage between a view's value and its colour, inserted
// after CELLULAR_VALUE(P, jitter) and CELLULAR_WARP (noise units) are defined. The value
// at P becomes the value at P + CELLULAR_WARP * (v(P + a), v(P + b)): the view's own value,
// read at two places far from P, moves P, so no second noise is needed and a fractal sum
// warps itself. A 3D view moves in x and y only (z stays its slice). Costs three values per pixel.
#ifdef CELLULAR_3D
float cellularUnwarped(vec3 P, float jitter) { return CELLULAR_VALUE(P, jitter); }
float cellularWarped(vec3 P, float jitter) {
  vec2 shift = CELLULAR_WARP * vec2(cellularUnwarped(P + vec3(13.7, 4.1, 0.0), jitter), cellularUnwarped(P + vec3(2.9, 17.3, 0.0), jitter));
  return cellularUnwarped(P + vec3(shift, 0.0), jitter);
}
#else
float cellularUnwarped(vec2 P, float jitter) { return CELLULAR_VALUE(P, jitter); }
float cellularWarped(vec2 P, float jitter) {
  vec2 shift = CELLULAR_WARP * vec2(cellularUnwarped(P + vec2(13.7, 4.1), jitter), cellularUnwarped(P + vec2(2.9, 17.3), jitter));
  return cellularUnwarped(P + shift, jitter);
}
#endif
#undef CELLULAR_VALUE
#define CELLULAR_VALUE(P, jitter) cellularWarped(P, jitter)
