// A small seeded generator (mulberry32), so every run tests the same points.
export function random(seed) {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** n float32 points, `components` coordinates each, uniform in [centre - half, centre + half). */
export function randomPoints(seed, n, components, centre, half) {
  const next = random(seed);
  const points = new Float32Array(n * components);
  for (let i = 0; i < points.length; i++) points[i] = centre + (next() * 2 - 1) * half;
  return points;
}
