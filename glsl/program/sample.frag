// Evaluates one cellular function at points read from an RGBA32F texture, one texel per
// fragment, and writes vec4(F1, F2, 0, 1). The points reach the function bit for bit, so
// the GPU and the CPU reference see the same float32 inputs. The JS helper defines
// CELLULAR_FUNCTION and, for a vec3 function, CELLULAR_3D.
uniform highp sampler2D u_points;
uniform float u_jitter;

out vec4 cellularColor;

void main() {
  vec4 point = texelFetch(u_points, ivec2(gl_FragCoord.xy), 0);
#ifdef CELLULAR_3D
  vec2 F = CELLULAR_FUNCTION(point.xyz, u_jitter);
#else
  vec2 F = CELLULAR_FUNCTION(point.xy, u_jitter);
#endif
  cellularColor = vec4(F, 0.0, 1.0);
}
