// Output mappings of a cellular function's result to the one value a view shows. Each
// mapping is overloaded for the result types it can read (src/variants.js, results); the
// overloads for a struct exist only when that struct's snippet is in the shader.
float cellularOutputF1(vec2 F) { return F.x; }
float cellularOutputF2(vec2 F) { return F.y; }
float cellularOutputF2MinusF1(vec2 F) { return F.y - F.x; }
float cellularOutputF1TimesF2(vec2 F) { return F.x * F.y; }

float cellularOutputValue(float value) { return value; }

// Lambert shading of the height field F1 lit from the upper left, through its gradient.
float cellularShade(vec2 gradF1) {
  vec3 normal = normalize(vec3(-0.5 * gradF1, 1.0));
  return max(dot(normal, normalize(vec3(-1.0, 1.0, 1.5))), 0.0);
}

#ifdef CELLULAR_2D_CELL_GLSL
float cellularOutputF1(cellularCell2D c) { return c.F.x; }
float cellularOutputF2(cellularCell2D c) { return c.F.y; }
float cellularOutputF2MinusF1(cellularCell2D c) { return c.F.y - c.F.x; }
float cellularOutputF1TimesF2(cellularCell2D c) { return c.F.x * c.F.y; }
float cellularOutputCellValue(cellularCell2D c) { return c.value.x; }
#endif

#ifdef CELLULAR_3D_CELL_GLSL
float cellularOutputF1(cellularCell3D c) { return c.F.x; }
float cellularOutputF2(cellularCell3D c) { return c.F.y; }
float cellularOutputF2MinusF1(cellularCell3D c) { return c.F.y - c.F.x; }
float cellularOutputF1TimesF2(cellularCell3D c) { return c.F.x * c.F.y; }
float cellularOutputCellValue(cellularCell3D c) { return c.value.x; }
#endif

#ifdef CELLULAR_2D_GRAD_GLSL
float cellularOutputF1(cellularGrad2D g) { return g.F.x; }
float cellularOutputF2(cellularGrad2D g) { return g.F.y; }
float cellularOutputF2MinusF1(cellularGrad2D g) { return g.F.y - g.F.x; }
float cellularOutputF1TimesF2(cellularGrad2D g) { return g.F.x * g.F.y; }
float cellularOutputShaded(cellularGrad2D g) { return cellularShade(g.gradF1); }
#endif

#ifdef CELLULAR_3D_GRAD_GLSL
float cellularOutputF1(cellularGrad3D g) { return g.F.x; }
float cellularOutputF2(cellularGrad3D g) { return g.F.y; }
float cellularOutputF2MinusF1(cellularGrad3D g) { return g.F.y - g.F.x; }
float cellularOutputF1TimesF2(cellularGrad3D g) { return g.F.x * g.F.y; }
// The view is a z slice, so the shading reads the in-plane part of the gradient.
float cellularOutputShaded(cellularGrad3D g) { return cellularShade(g.gradF1.xy); }
#endif
