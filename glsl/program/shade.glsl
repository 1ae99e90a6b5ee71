// Lambert shading of the height field F1 lit from the upper left, through its gradient:
// the "shaded" output mapping (src/results.js writes the mappings themselves).
float cellularShade(vec2 gradF1) {
  vec3 normal = normalize(vec3(-0.5 * gradF1, 1.0));
  return max(dot(normal, normalize(vec3(-1.0, 1.0, 1.5))), 0.0);
}
