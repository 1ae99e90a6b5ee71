// The tone's numbers as uniforms, for the renderer's colour stage.
uniform float u_contrast;
uniform bool u_invert;
#define CELLULAR_CONTRAST u_contrast
#define CELLULAR_INVERT u_invert
