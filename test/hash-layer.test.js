// The proof behind glsl/cellular-point3D.glsl's cellular3DOffsets: the GPU takes a cube's layer
// floor(h / 49) as floor(floor(h * (1/7)) * (1/7)), reusing the floor(h * (1/7)) that the y
// offset needs, where the reference code and the CPU take floor(h * (1/49)). Checked
// exhaustively in float32: the two agree for every integer h in -48..12582953, and every
// hash is in -1..288, because every hash here is cellularPermute of an integer x with
// |x| <= 702 (a hash, plus a cube index in -1..289 while |P| <= 2^24, an offset of at most 4
// and a seed below 17), whose polynomial (34x + 10)x is then an exact integer in 0..2^24. So
// the layer, and every value built from it, is the reference's bit for bit.
import { describe, expect, it } from 'vitest';
import { f32, K, K_49, mod289, permute } from '../src/cpu/float32.js';

const referenceLayer = (h) => Math.floor(f32(h * K_49));
const sharedLayer = (h) => Math.floor(f32(Math.floor(f32(h * K)) * K));

describe('the layer of a 3D hash, floor(h / 49)', () => {
  it('is the same from floor(h / 7) for every integer h in -48..12582953, and no further', () => {
    const differing = [];
    for (let h = -48; h <= 12582953; h++) if (sharedLayer(h) !== referenceLayer(h)) differing.push(h);
    expect(differing).toEqual([]);
    // Both ends are tight: the range is a finding, not a guess.
    expect(sharedLayer(-49)).not.toBe(referenceLayer(-49));
    expect(sharedLayer(12582954)).not.toBe(referenceLayer(12582954));
  });

  it('needs no more: every hash of an integer |x| <= 702 is an integer in -1..288', () => {
    const polynomial = (x) => f32(f32(f32(34 * x) + 10) * x);
    for (const x of [-702, 702]) expect(polynomial(x)).toBeLessThan(2 ** 24);
    expect(polynomial(703)).toBeGreaterThan(2 ** 24);
    // (34x + 10)x is an integer >= 0 for every integer x, exact below 2^24: mod 289 of each.
    let low = Infinity;
    let high = -Infinity;
    for (let t = 0; t < 2 ** 24; t++) {
      const h = mod289(t);
      if (h < low) low = h;
      if (h > high) high = h;
    }
    expect([low, high]).toEqual([-1, 288]);
    for (let x = -702; x <= 702; x++) expect(Number.isInteger(permute(x))).toBe(true);
  }, 120_000);

  it('and the cube index mod289(floor(P)) is an integer in -1..289 while |P| <= 2^24', () => {
    let low = Infinity;
    let high = -Infinity;
    for (let x = -(2 ** 24); x <= 2 ** 24; x++) {
      const i = mod289(x);
      if (i < low) low = i;
      if (i > high) high = i;
    }
    expect([low, high]).toEqual([-1, 289]);
  }, 120_000);
});
