// Output mappings of F = vec2(F1, F2) to the one value a view shows.
float cellularOutputF1(vec2 F) { return F.x; }
float cellularOutputF2(vec2 F) { return F.y; }
float cellularOutputF2MinusF1(vec2 F) { return F.y - F.x; }
float cellularOutputF1TimesF2(vec2 F) { return F.x * F.y; }
