// Evaluates one cellular function at points read from an RGBA32F texture, one texel per
// fragment, and writes four floats of its result: part u_part of the packing below, in
// the order of floats in src/variants.js (results). A vec2(F1, F2) is one part,
// vec4(F1, F2, 0, 1). The points reach the function bit for bit, so the GPU and the CPU
// reference see the same float32 inputs. The JS helper defines CELLULAR_FUNCTION and, for
// a vec3 function, CELLULAR_3D. With CELLULAR_CELLS the points are fractions, for the
// entry points that take (ivecN cell, vecN fraction), and two more RGBA32F textures hold
// each int cell as high * 65536 + low: both parts are integers below 2^24, so float32
// carries them exactly (not every implementation uploads an int texture from JS:
// headless-gl takes no Int32Array).
uniform highp sampler2D u_points;
#ifdef CELLULAR_CELLS
uniform highp sampler2D u_cellHigh;
uniform highp sampler2D u_cellLow;
#endif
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
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec4 point = texelFetch(u_points, texel, 0);
#ifdef CELLULAR_CELLS
  ivec4 cell = ivec4(texelFetch(u_cellHigh, texel, 0)) * 65536 + ivec4(texelFetch(u_cellLow, texel, 0));
#ifdef CELLULAR_3D
  cellularColor = cellularPart(CELLULAR_FUNCTION(cell.xyz, point.xyz, u_jitter), u_part);
#else
  cellularColor = cellularPart(CELLULAR_FUNCTION(cell.xy, point.xy, u_jitter), u_part);
#endif
#else
#ifdef CELLULAR_3D
  cellularColor = cellularPart(CELLULAR_FUNCTION(point.xyz, u_jitter), u_part);
#else
  cellularColor = cellularPart(CELLULAR_FUNCTION(point.xy, u_jitter), u_part);
#endif
#endif
}
