// Colour ramps for the renderer's colour stage: each the name of its GLSL function, which
// lives in glsl/program/ramp-NAME.glsl. Perceptual ramps go dark to light evenly.

/** @typedef {'grey' | 'viridis' | 'magma' | 'inferno' | 'plasma'} CellularRamp */

/** Every colour ramp, by name: the GLSL function that maps t in [0, 1] to an sRGB colour. */
export const ramps = Object.freeze({
  grey: 'cellularRampGrey',
  viridis: 'cellularRampViridis',
  magma: 'cellularRampMagma',
  inferno: 'cellularRampInferno',
  plasma: 'cellularRampPlasma',
});
