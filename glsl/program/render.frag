// The fragment shader around one cellular function. The JS helper defines, before this:
//   CELLULAR_FUNCTION   the function's name
//   CELLULAR_3D         when it takes a vec3
//   CELLULAR_OUTPUT     the name of an output mapping from outputs.glsl
// P = gl_FragCoord.xy * u_scale + u_offset, and z = u_z for the 3D functions.
uniform float u_scale;
uniform vec2 u_offset;
uniform float u_jitter;
uniform float u_z;

out vec4 cellularColor;

void main() {
  vec2 xy = gl_FragCoord.xy * u_scale + u_offset;
#ifdef CELLULAR_3D
  vec2 F = CELLULAR_FUNCTION(vec3(xy, u_z), u_jitter);
#else
  vec2 F = CELLULAR_FUNCTION(xy, u_jitter);
#endif
  cellularColor = vec4(vec3(CELLULAR_OUTPUT(F)), 1.0);
}
