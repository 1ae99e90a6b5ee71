// Uniforms of the configurable functions, of the integer-hash functions' seed, of smooth F1 and of the fractal
// sums. A program that does not use one leaves it out: an unused uniform costs nothing.
uniform vec3 u_period;
uniform float u_periodW; // the 4D functions' w period
uniform float u_seed;
uniform int u_intSeed;
uniform float u_smoothness;
uniform int u_octaves;
uniform float u_lacunarity;
uniform float u_gain;
