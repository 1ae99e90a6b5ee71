// The height map: one vertex per texel of noise A's value field (u_grid texels), two
// triangles per grid square, made from gl_VertexID alone. Each vertex is raised by its
// levelled value times u_relief; its normal comes from the heights beside it.
uniform highp sampler2D u_field;
uniform ivec2 u_grid;
uniform mat4 u_matrix;     // ground and height to clip space
uniform vec2 u_halfSize;   // the ground's half width and half depth
uniform float u_relief;    // the height of a levelled value of 1
uniform float u_low;
uniform float u_levelScale;

out float v_levelled;
out vec3 v_normal;

float cellularLevelledAt(ivec2 texel) {
  texel = clamp(texel, ivec2(0), u_grid - 1);
  return (texelFetch(u_field, texel, 0).r - u_low) * u_levelScale;
}

void main() {
  int square = gl_VertexID / 6;
  int corner = gl_VertexID - square * 6;
  // The square's two triangles: corners (0, 0) (1, 0) (0, 1), then (0, 1) (1, 0) (1, 1).
  ivec2 corners[6] = ivec2[](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(0, 1), ivec2(1, 0), ivec2(1, 1));
  ivec2 texel = ivec2(square % (u_grid.x - 1), square / (u_grid.x - 1)) + corners[corner];
  vec2 spacing = 2.0 * u_halfSize / vec2(u_grid - 1);
  vec2 ground = vec2(texel) * spacing - u_halfSize;
  float levelled = cellularLevelledAt(texel);
  // Slopes along the picture's x and y; the picture's y runs away from the viewer (-z).
  float slopeX = (cellularLevelledAt(texel + ivec2(1, 0)) - cellularLevelledAt(texel - ivec2(1, 0))) * u_relief / (2.0 * spacing.x);
  float slopeY = (cellularLevelledAt(texel + ivec2(0, 1)) - cellularLevelledAt(texel - ivec2(0, 1))) * u_relief / (2.0 * spacing.y);
  v_normal = vec3(-slopeX, 1.0, slopeY);
  v_levelled = levelled;
  gl_Position = u_matrix * vec4(ground.x, levelled * u_relief, -ground.y, 1.0);
}
