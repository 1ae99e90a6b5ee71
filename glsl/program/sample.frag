// Evaluates one cellular function at points read from an RGBA32F texture, one texel per
// fragment, and writes four floats of its result: part u_part of the packing below, in
// the order of floats in src/variants.js (results). A vec2(F1, F2) is one part,
// vec4(F1, F2, 0, 1). The points reach the function bit for bit, so the GPU and the CPU
// reference see the same float32 inputs. The JS helper defines CELLULAR_FUNCTION and, for
// a vec3 function, CELLULAR_3D.
uniform highp sampler2D u_points;
uniform float u_jitter;
uniform int u_part;

out vec4 cellularColor;

vec4 cellularPart(float value, int part) { return vec4(value, 0.0, 0.0, 1.0); }
vec4 cellularPart(vec2 F, int part) { return vec4(F, 0.0, 1.0); }

#ifdef CELLULAR_2D_CELL_GLSL
vec4 cellularPart(cellularCell2D c, int part) {
  return part == 0 ? vec4(c.F, c.nearest) : vec4(c.second, c.value);
}
#endif

#ifdef CELLULAR_3D_CELL_GLSL
vec4 cellularPart(cellularCell3D c, int part) {
  if (part == 0) return vec4(c.F, c.nearest.xy);
  if (part == 1) return vec4(c.nearest.z, c.second);
  return vec4(c.value, 0.0, 1.0);
}
#endif

#ifdef CELLULAR_2D_GRAD_GLSL
vec4 cellularPart(cellularGrad2D g, int part) {
  return part == 0 ? vec4(g.F, g.gradF1) : vec4(g.gradF2, 0.0, 1.0);
}
#endif

#ifdef CELLULAR_3D_GRAD_GLSL
vec4 cellularPart(cellularGrad3D g, int part) {
  return part == 0 ? vec4(g.F, g.gradF1.xy) : vec4(g.gradF1.z, g.gradF2);
}
#endif

void main() {
  vec4 point = texelFetch(u_points, ivec2(gl_FragCoord.xy), 0);
#ifdef CELLULAR_3D
  cellularColor = cellularPart(CELLULAR_FUNCTION(point.xyz, u_jitter), u_part);
#else
  cellularColor = cellularPart(CELLULAR_FUNCTION(point.xy, u_jitter), u_part);
#endif
}
