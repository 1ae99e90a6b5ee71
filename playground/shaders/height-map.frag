// The height map's surface: the colour of its levelled value (the library's colour stage,
// CELLULAR_COLOR, defined before this), lit by one light from the upper left and a little
// ambient light so that slopes facing away stay readable.
in float v_levelled;
in vec3 v_normal;

out vec4 cellularColor;

void main() {
  float lambert = max(dot(normalize(v_normal), normalize(vec3(-0.5, 0.8, 0.4))), 0.0);
  cellularColor = vec4(CELLULAR_COLOR(v_levelled).rgb * (0.3 + 0.7 * lambert), 1.0);
}
