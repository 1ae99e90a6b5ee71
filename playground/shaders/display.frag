// The playground's picture, from the value fields of noise A and B (R32F textures, one
// texel per pixel of this target): A alone, A left of u_split and B right of it, or A - B;
// then levelled ((value - u_low) * u_levelScale) and coloured by the library's colour stage
// (CELLULAR_COLOR, defined before this). With u_writeValue it writes the composed value and
// its tone instead, for the 16-bit and float exports.
uniform highp sampler2D u_fieldA;
uniform highp sampler2D u_fieldB;
uniform int u_mode;           // 0: A, 1: A | B, 2: A - B
uniform float u_split;        // the first pixel column of B, in the whole picture
uniform vec2 u_origin;        // this target's lower-left pixel in the whole picture
uniform float u_low;
uniform float u_levelScale;
uniform bool u_writeValue;

out vec4 cellularColor;

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  float value = texelFetch(u_fieldA, texel, 0).r;
  if (u_mode == 1 && gl_FragCoord.x + u_origin.x >= u_split) value = texelFetch(u_fieldB, texel, 0).r;
  if (u_mode == 2) value -= texelFetch(u_fieldB, texel, 0).r;
  float levelled = (value - u_low) * u_levelScale;
  cellularColor = u_writeValue ? vec4(value, cellularTone(levelled, CELLULAR_CONTRAST, CELLULAR_INVERT), 0.0, 1.0) : CELLULAR_COLOR(levelled);
}
