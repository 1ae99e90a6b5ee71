// webgl-cellular: which cell of a search gives a distance the min/max network found (WGSL),
// the twin of glsl/cellular-first.glsl. The network returns the smallest and
// second-smallest squared distances exactly (min and max return an operand), so each equals
// some candidate's bit for bit: the nearest cell is the first candidate, in the search's
// order, whose distance is F1^2; the second the first at F2^2, or where F2 = F1 the second
// at F1^2. That is what a fold with strict comparisons keeps.

// Scanning from the last candidate to the first: the index of the earliest whose distance is
// d among the lanes of v (indices base to base + 2) and those after them (found).
fn cellularFirstLane(v: vec3f, d: f32, base: f32, found: f32) -> f32 {
  var earliest = select(found, base + 2.0, v.z == d);
  earliest = select(earliest, base + 1.0, v.y == d);
  return select(earliest, base, v.x == d);
}

// The same scan keeping the earliest two indices whose distance is d.
fn cellularFirstTwoLanes(v: vec3f, d: f32, base: f32, found: vec2f) -> vec2f {
  var earliest = select(found, vec2f(base + 2.0, found.x), v.z == d);
  earliest = select(earliest, vec2f(base + 1.0, earliest.x), v.y == d);
  return select(earliest, vec2f(base, earliest.x), v.x == d);
}

// The second cell: the earliest at F2^2, or, where F2 ties F1, the one after the earliest.
fn cellularSecondCell(dist: vec2f, atSecond: vec2f) -> f32 {
  return select(atSecond.x, atSecond.y, dist.y == dist.x);
}
